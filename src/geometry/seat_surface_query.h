// The seat surface as the penetration and elastic-bed metrics see it
// (docs/metrics.md, "The seat's solid"): each quad split into two triangles
// along its corner 0-2 diagonal (a grid face's v(r, c)-v(r + 1, c + 1)), with
// closest-point queries and the inside test of the solid under the surface.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "geometry/triangle_geometry.h"

namespace seat {

constexpr uint32_t kNoTriangle = std::numeric_limits<uint32_t>::max();

struct SurfaceHit {
  uint32_t triangle = kNoTriangle;  // kNoTriangle: nothing within the bound
  double squared_distance = std::numeric_limits<double>::infinity();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  TriangleFeature feature = TriangleFeature::kFace;
  bool found() const { return triangle != kNoTriangle; }
};

// Queries scan the triangles against a bounding sphere and plane each: a
// seat grid has a few hundred triangles, and its big slanted ring faces
// would defeat a box tree (their boxes hold most of the body). A finer
// surface (the subdivided seat, thousands of small triangles) is searched
// through a box tree over them instead (docs/subdivide.md, "Cost"); the
// answers are the same. What keeps the cost linear in the body is
// BodyProximity, which asks once per cell of the body, not once per vertex.
// A quad surface as the queries take it: geometry knows meshes, not the
// stages that make them (grid/grid_surface.h turns a seat grid into one).
struct QuadSurface {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<uint32_t, 4>> quads;  // each towards the body by the right-hand rule
  std::vector<uint32_t> boundary;              // the boundary loop; empty for none
  bool closed = false;  // with the floor polygon (its boundary loop) it bounds a solid
  double floor_z = 0;   // the floor's height when there is no boundary loop
};

class SeatSurface {
 public:
  explicit SeatSurface(QuadSurface surface);

  // Closed: a grid with a ground ring, so with the floor polygon (its
  // boundary loop, which the ring puts on one plane) it bounds a solid.
  // Open: the fitted grid only, or a sheet.
  bool closed() const { return closed_; }
  // No triangle with an area: nothing to measure against.
  bool empty() const { return bounds_.empty(); }
  // Some triangle has zero area (so takes no part in distances).
  bool has_degenerate_triangles() const { return degenerate_; }
  // The floor polygon's plane: the lowest boundary vertex (closed grids).
  double floor_z() const { return floor_z_; }
  // Below the floor polygon (closed grids): in the ground the seat stands
  // on, which the solid's inside test counts as outside the seat.
  bool in_ground(const Eigen::Vector3d& p) const {
    return closed_ && p.z() < floor_z_ && below_floor_polygon(p);
  }
  // Unit, towards the body (the quad's right-hand-rule side).
  const Eigen::Vector3d& normal(uint32_t triangle) const { return normals_[triangle]; }
  // Searched through a box tree (a fine surface): its triangles are small.
  bool fine() const { return !tree_.empty(); }
  // A triangle's corners, as grid vertex indices, and a grid vertex.
  const std::array<uint32_t, 3>& corners(uint32_t triangle) const { return triangles_[triangle]; }
  const Eigen::Vector3d& vertex(uint32_t v) const { return vertices_[v]; }

  // The closest point within sqrt(bound_sq). Ties go to the lowest triangle
  // index; hint (a triangle likely to be close) only speeds the scan up.
  // lower_bound_sq: the squared distance of a hit, or for a miss a lower
  // bound on it (>= bound_sq).
  SurfaceHit closest(const Eigen::Vector3d& p, double bound_sq, uint32_t hint = kNoTriangle,
                     double* lower_bound_sq = nullptr) const;
  // The closest point of one triangle.
  SurfaceHit closest_on(const Eigen::Vector3d& p, uint32_t triangle) const;

  // A triangle and a lower bound on its distance from some centre point.
  struct Nearby {
    uint32_t triangle;
    double distance;
  };
  // Appends (at least) the triangles within min(limit, nearest + spread) of
  // p, by ascending bound (ties by index), nearest being p's distance to the
  // surface. Only the nearest candidates get an exact distance; the others
  // keep their plane-and-box bound, which is all the walk in closest_among
  // needs. Returns nearest when it is at most limit (and its triangle in
  // *nearest_triangle), else a lower bound on it (> limit). hint: a triangle
  // likely to be nearest, measured first so fewer others need measuring.
  double triangles_near(const Eigen::Vector3d& p, double limit, double spread, uint32_t hint,
                        std::vector<Nearby>& out, uint32_t* nearest_triangle) const;
  // closest() among a list that triangles_near(centre, ...) made, for a
  // point `offset` from that centre: d(x, T) >= T's distance - offset, so
  // the nearest-first walk stops early. nearest_sq: a lower bound on the
  // squared distance to every listed triangle (exact for a hit).
  // hint: a triangle likely to be closest (a neighbour's), tried first.
  SurfaceHit closest_among(const Eigen::Vector3d& p, const Nearby* first, const Nearby* last,
                           double offset, double bound_sq, double* nearest_sq,
                           uint32_t hint = kNoTriangle) const;

  // Whether p lies inside the seat as the penetration sees it; hit is p's
  // closest seat point or not found. Open: behind the hit's pseudo-normal,
  // and outside when the hit is on the open rim or there is none. Closed:
  // inside the solid (the same pseudo-normal test where it is exact: the hit
  // is off the rim and the floor plane is farther than it, so it is the
  // closest point of the solid's whole boundary; else the parity of the
  // upward ray's crossings), or in the ground under the floor polygon and
  // behind the hit's pseudo-normal: a body that reaches under a seat whose
  // floor polygon stands above it is cut by the face over it, the way a host
  // that measures behind the faces sees it (docs/metrics.md, "Penetration").
  bool inside(const Eigen::Vector3d& p, const SurfaceHit& hit) const;
  // inside() for a point with no closest point found within a bound (closed
  // surfaces; open ones: false): the ray parity, and under the floor polygon
  // an unbounded closest-point query. hint: a triangle likely to be close.
  bool inside_unbounded(const Eigen::Vector3d& p, uint32_t hint = kNoTriangle) const;
  // The ray parity alone (closed surfaces): inside the solid.
  bool inside_by_ray(const Eigen::Vector3d& p) const;

 private:
  struct Bound {  // a non-degenerate triangle's plane and box
    Eigen::Vector3d normal;
    double offset;
    Eigen::Vector3d lo, hi;
    uint32_t triangle;
  };

  // -1 behind the hit's pseudo-normal, +1 in front, 0 on the rim or no hit.
  int side_of(const Eigen::Vector3d& p, const SurfaceHit& hit) const;
  void consider(const Eigen::Vector3d& p, uint32_t t, SurfaceHit& best, double& rejected) const;
  // Squared lower bound on p's distance to b's triangle: its plane, its box.
  static inline double bound_sq_of(const Bound& b, const Eigen::Vector3d& p) {
    const double plane =
        b.normal.x() * p.x() + b.normal.y() * p.y() + b.normal.z() * p.z() - b.offset;
    const double gx = std::max(std::max(b.lo.x() - p.x(), p.x() - b.hi.x()), 0.0);
    const double gy = std::max(std::max(b.lo.y() - p.y(), p.y() - b.hi.y()), 0.0);
    const double gz = std::max(std::max(b.lo.z() - p.z(), p.z() - b.hi.z()), 0.0);
    return std::max(plane * plane, gx * gx + gy * gy + gz * gz);
  }
  double edge_orientation(uint32_t from, uint32_t to, const Eigen::Vector3d& p) const;
  bool ray_crosses(uint32_t t, const Eigen::Vector3d& p) const;
  bool below_floor_polygon(const Eigen::Vector3d& p) const;
  void build_pseudo_normals();
  void build_tree();
  // The leaves' bounds nearest first, skipping subtrees whose box is
  // farther than keep_sq() (read again as it shrinks); pruned(d2) hears of
  // each skipped box's squared distance.
  template <class Visit, class Keep, class Pruned>
  void visit_near(const Eigen::Vector3d& p, Visit&& visit, Keep&& keep_sq, Pruned&& pruned) const;

  struct TreeNode {
    Eigen::Vector3d lo, hi;
    uint32_t begin = 0, end = 0;    // tree_items_[begin, end) for a leaf
    int32_t left = -1, right = -1;  // children; -1 for a leaf
  };
  std::vector<TreeNode> tree_;        // empty: scan bounds_
  std::vector<uint32_t> tree_items_;  // into bounds_

  std::vector<Eigen::Vector3d> vertices_;
  std::vector<std::array<uint32_t, 3>> triangles_;
  std::vector<TriangleFrame> frames_;
  std::vector<Eigen::Vector3d> normals_;  // zero for a zero-area triangle
  std::vector<double> offsets_;           // normal . vertex: the plane
  std::vector<Bound> bounds_;             // in triangle order
  std::vector<uint32_t> bound_of_;        // per triangle: its entry in bounds_
  bool closed_ = false;
  bool degenerate_ = false;
  double floor_z_ = 0;
  std::vector<uint32_t> boundary_;  // the surface's boundary loop

  // Baerentzen & Aanaes angle-weighted pseudo-normals, which give the
  // correct side at edges and vertices where a face normal does not.
  std::vector<Eigen::Vector3d> edge_normals_;  // per triangle edge, 3 t + k
  std::vector<uint8_t> edge_rim_;              // the edge is on the open rim
  std::vector<Eigen::Vector3d> vertex_normals_;
  std::vector<uint8_t> vertex_rim_;
};

}  // namespace seat
