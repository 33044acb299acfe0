// Total support TS (thesis 7.1.1; docs/metrics.md, "Total support").
#include "metrics/total_support.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "core/numeric.h"
#include "geometry/box_tree.h"

namespace seat {
namespace {

constexpr uint32_t kNoSlab = 0xffffffffu;
// A vertex within this of a slab's faces or sides counts as in it (m): the
// fit sets a plane exactly onto its deepest vertex (eq. 4.5) and the grid's
// edges onto the body's extremes, and on a regular mesh whole rows of
// vertices lie there to the last digit; without the slack the host's
// rounding (a turn by cos(pi / 2) = 6e-17) flips them in or out, and the
// count by up to 1 % (docs/stability.md).
constexpr double kSupportSlack = 1e-6;

// A face's supporting slab: its plane, an in-plane basis, and the quad's
// corners projected into that basis.
struct FaceSlab {
  Eigen::Vector3d centre, normal, u, w;
  std::array<Eigen::Vector2d, 4> corners;
  double off_plane;  // the largest corner distance from the plane
  Box3 box;          // where a vertex it supports can be
};

// The best-fit plane of a quad: the diagonals' cross product is twice its
// vector area, so it points along the right-hand-rule normal, and it is the
// least-squares normal of a planar quad. Returns false for a zero-area quad.
bool best_fit_plane(const std::array<Eigen::Vector3d, 4>& q, Eigen::Vector3d& centre,
                    Eigen::Vector3d& normal) {
  centre = 0.25 * (q[0] + q[1] + q[2] + q[3]);
  const Eigen::Vector3d n = (q[2] - q[0]).cross(q[3] - q[1]);
  const double scale = (q[2] - q[0]).norm() * (q[3] - q[1]).norm();
  if (!(n.norm() > kDegenerateArea * scale)) return false;
  normal = n.normalized();
  return true;
}

bool inside_polygon(const std::array<Eigen::Vector2d, 4>& c, const Eigen::Vector2d& p) {
  // Crossing number: right for the non-convex or even folded projections an
  // invalid grid can have, where a same-side test would not be.
  bool inside = false;
  for (int i = 0, j = 3; i < 4; j = i++) {
    if ((c[i].y() > p.y()) != (c[j].y() > p.y())) {
      const double x =
          c[i].x() + (c[j].x() - c[i].x()) * (p.y() - c[i].y()) / (c[j].y() - c[i].y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

// Inside, or within kSupportSlack of an edge.
bool inside_or_on_polygon(const std::array<Eigen::Vector2d, 4>& c, const Eigen::Vector2d& p) {
  if (inside_polygon(c, p)) return true;
  for (int i = 0, j = 3; i < 4; j = i++) {
    const Eigen::Vector2d e = c[i] - c[j];
    const double t = std::clamp((p - c[j]).dot(e) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
    if ((c[j] + t * e - p).squaredNorm() <= kSupportSlack * kSupportSlack) return true;
  }
  return false;
}

// The faces' supporting slabs, a box tree over them, the slab of each face
// (kNoSlab for a face that supports nothing) and the slabs by how far their
// corners leave their plane, most first.
struct FaceSlabs {
  std::vector<FaceSlab> slabs;
  std::vector<Box3> boxes;
  std::vector<uint32_t> slab_of_face;
  std::vector<uint32_t> warped;
};

// A face's plane: its fitted plane, or the quad's best fit without one.
bool face_plane(const SeatGrid& grid, uint32_t r, uint32_t c,
                const std::array<Eigen::Vector3d, 4>& q, FaceSlab& s) {
  const GridFace& face = grid.face(r, c);
  if (face.plane >= 0) {
    if (static_cast<size_t>(face.plane) >= grid.planes.size())
      fail(SEAT_ERR_INTERNAL, "seat grid face (%u, %u) names plane %d of %zu", r, c, face.plane,
           grid.planes.size());
    const FittedPlane& plane = grid.planes[face.plane];
    const double length = plane.normal.norm();
    if (length > 0) {
      s.centre = plane.centre;
      s.normal = plane.normal / length;
      return true;
    }
  }
  return best_fit_plane(q, s.centre, s.normal);
}

// reach: how far off its plane a supported vertex may be, either way.
FaceSlabs face_slabs(const SeatGrid& grid, double reach) {
  FaceSlabs out;
  out.slab_of_face.assign(grid.faces.size(), kNoSlab);
  for (uint32_t r = 0; r < grid.rows; ++r) {
    for (uint32_t c = 0; c < grid.cols; ++c) {
      const std::array<uint32_t, 4> qi = grid.quad(r, c);
      const std::array<Eigen::Vector3d, 4> q = {grid.vertices[qi[0]], grid.vertices[qi[1]],
                                                grid.vertices[qi[2]], grid.vertices[qi[3]]};
      FaceSlab s;
      if (!face_plane(grid, r, c, q, s)) continue;  // supports nothing
      s.u = s.normal.unitOrthogonal();
      s.w = s.normal.cross(s.u);
      // A supported point is its projection (inside the projected quad, so
      // within the corners' box grown by their distances to the plane) moved
      // at most `reach` along the normal: that bounds the face's box.
      Box3 box;
      double off_plane = 0;
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d d = q[k] - s.centre;
        s.corners[k] = Eigen::Vector2d(d.dot(s.u), d.dot(s.w));
        off_plane = std::max(off_plane, std::abs(d.dot(s.normal)));
        box.extend(q[k]);
      }
      box.inflate(off_plane + reach + kSupportSlack);
      s.off_plane = off_plane;
      s.box = box;
      out.slab_of_face[r * grid.cols + c] = static_cast<uint32_t>(out.slabs.size());
      out.slabs.push_back(s);
      out.boxes.push_back(box);
    }
  }
  out.warped.resize(out.slabs.size());
  for (uint32_t f = 0; f < out.warped.size(); ++f) out.warped[f] = f;
  const std::vector<FaceSlab>& slabs = out.slabs;
  std::sort(out.warped.begin(), out.warped.end(), [&](uint32_t a, uint32_t b) {
    return slabs[a].off_plane > slabs[b].off_plane ||
           (slabs[a].off_plane == slabs[b].off_plane && a < b);
  });
  return out;
}

// Whether some face supports body vertex v at x.
bool vertex_supported(const FaceSlabs& f, const BoxTree& tree, const Eigen::Vector3d& x,
                      double soft, double supporting_distance, const SupportHints& hints,
                      size_t v) {
  if (hints.supported_elsewhere != nullptr && (*hints.supported_elsewhere)[v] != 0) return true;
  auto supports = [&](uint32_t k) {
    const FaceSlab& s = f.slabs[k];
    const Eigen::Vector3d d = x - s.centre;
    const double h = d.dot(s.normal);
    if (h < -soft - kSupportSlack || h > supporting_distance + kSupportSlack) return false;
    return inside_or_on_polygon(s.corners, Eigen::Vector2d(d.dot(s.u), d.dot(s.w)));
  };
  // A vertex supported by face f is x = p + h n with p inside the
  // projected quad. The fan (v0, v1, v2), (v0, v2, v3) covers every point
  // of odd winding, so some surface point s projects onto p, and
  // |x - s| <= |h| + s's distance to the plane <= max(t^u, t^s) + f's
  // off_plane. So a vertex farther than max(t^u, t^s) from the seat can
  // only be supported by the faces warped by at least the excess.
  const double excess =
      hints.distance_lower_bound == nullptr
          ? 0.0
          : (*hints.distance_lower_bound)[v] - std::max(supporting_distance, soft) - kSupportSlack;
  if (excess <= 0) {
    const uint32_t t = hints.closest_triangle ? (*hints.closest_triangle)[v] : kNoSlab;
    const uint32_t first =
        t != kNoSlab && t / 2 < f.slab_of_face.size() ? f.slab_of_face[t / 2] : kNoSlab;
    return (first != kNoSlab && supports(first)) || tree.any_containing(x, supports);
  }
  for (size_t k = 0; k < f.warped.size() && f.slabs[f.warped[k]].off_plane >= excess; ++k) {
    if (f.slabs[f.warped[k]].box.contains(x) && supports(f.warped[k])) return true;
  }
  return false;
}

}  // namespace

SupportMeasure measure_total_support(const PosedBody& body, const std::vector<double>& importance,
                                     const std::vector<Eigen::Vector3d>& force, double weight,
                                     const SeatGrid& grid, double supporting_distance,
                                     const std::vector<double>& softness, const Progress& progress,
                                     const SupportHints& hints) {
  const size_t n = body.positions.size();
  SupportMeasure out;
  out.supported.assign(n, 0);

  double deepest = 0;  // the largest softness: how far below a plane still counts
  for (double s : softness) deepest = std::max(deepest, s);
  const FaceSlabs slabs = face_slabs(grid, std::max(supporting_distance, deepest));
  const BoxTree tree(slabs.boxes);

  double force_total = 0, force_supported = 0, vertical_supported = 0;
  for (size_t v = 0; v < n; ++v) {
    progress.check_every(v);
    const bool supported = vertex_supported(slabs, tree, body.positions[v], softness[v],
                                            supporting_distance, hints, v);
    const double importance_v = importance.empty() ? 0.0 : importance[v];
    const double force_v = force.empty() ? 0.0 : force[v].norm();
    out.total_importance += importance_v;
    force_total += force_v;
    if (!supported) continue;
    out.supported[v] = 1;
    ++out.supported_vertices;
    out.total_support += importance_v;
    force_supported += force_v;
    if (!force.empty()) vertical_supported += force[v].z();
  }
  out.supported_weight_share = weight > 0 ? vertical_supported / weight : 0.0;
  out.supported_force_share = force_total > 0 ? force_supported / force_total : 0.0;
  return out;
}

}  // namespace seat
