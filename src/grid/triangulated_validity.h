// The validity of a quad mesh as a host triangulates it (docs/metrics.md,
// "Validity"): a host splits each quad along one diagonal or the other
// (Rhino, an STL writer, a game engine), so a non-planar quad stands for
// both splits. Every pair of faces, adjacent ones included, is tested on all
// four triangles of each (abc, acd and abd, bcd) by the exact test of
// geometry/exact_triangles.h: no triangulation a host picks intersects
// itself when this finds nothing. The seat grid and the weighted fitting's
// surface use the same test.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "core/progress.h"

namespace seat {

struct TriangulatedIntersections {
  uint32_t faces = 0;             // faces in at least one intersecting pair
  uint32_t face_pairs = 0;        // pairs of faces some of whose triangles meet
  uint32_t triangle_pairs = 0;    // pairs of triangles that meet, over both splits
  std::vector<uint8_t> involved;  // per quad: 1 when in an intersecting pair
};

// progress (optional): a cancel point per face of the sweep (docs/cancel.md).
TriangulatedIntersections find_triangulated_intersections(
    const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<uint32_t, 4>>& quads,
    const Progress* progress = nullptr);

// How far a quad is from planar: the distance between the lines of its two
// diagonals over the mean diagonal length (0 for a planar quad).
double quad_planarity(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                      const Eigen::Vector3d& d);

}  // namespace seat
