// Self-intersections of a quad surface as a host may triangulate it
// (docs/subdivide.md, "Never a broken surface"): each quad's four triangles
// (both diagonals) against every other quad's, neighbours included, so a
// surface that passes holds for either split of every quad. Two triangles
// that share a vertex intersect when they meet anywhere else; two that share
// an edge, when they fold onto each other. Touching counts.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace seat {

struct SurfaceIntersections {
  uint64_t quad_pairs = 0;      // pairs of distinct quads that meet improperly
  uint64_t folded_quads = 0;    // quads whose own two triangles (either split) fold
  std::vector<uint32_t> quads;  // every quad involved, ascending
};

// tolerance: distances (metres) below it count as zero, so rounding errs on
// the side of an intersection. A zero-area triangle meets nothing.
SurfaceIntersections find_surface_intersections(const std::vector<Eigen::Vector3d>& vertices,
                                                const std::vector<std::array<uint32_t, 4>>& quads,
                                                double tolerance);

// Triangles (v, a, b) and (v, c, d) that share only v: do they meet elsewhere?
bool triangles_meet_beyond_vertex(const Eigen::Vector3d& v, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                  const Eigen::Vector3d& d, double tolerance);

// Triangles (u, w, a) and (u, w, b) that share the edge u w: folded flat onto
// each other (coplanar, a and b on the same side of u w)?
bool triangles_fold(const Eigen::Vector3d& u, const Eigen::Vector3d& w, const Eigen::Vector3d& a,
                    const Eigen::Vector3d& b, double tolerance);

}  // namespace seat
