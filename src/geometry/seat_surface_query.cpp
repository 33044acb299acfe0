// The triangulated seat surface (docs/metrics.md, "The seat's solid"):
// closest points and the inside test.
#include "geometry/seat_surface_query.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "geometry/box_tree.h"

namespace seat {
namespace {

double corner_angle(const Eigen::Vector3d& at, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  const Eigen::Vector3d u = p - at, v = q - at;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

// Above this many triangles the queries go through a box tree: a seat grid
// stays below it (so its answers keep their scan), a subdivided seat does
// not (docs/subdivide.md, "Cost").
constexpr size_t kTreeTriangles = 512;
constexpr uint32_t kTreeLeaf = 4;

double box_distance_sq(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                       const Eigen::Vector3d& p) {
  const Eigen::Vector3d gap = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return gap.squaredNorm();
}

}  // namespace

SeatSurface::SeatSurface(QuadSurface surface) : vertices_(std::move(surface.vertices)) {
  triangles_.reserve(2 * surface.quads.size());
  for (const std::array<uint32_t, 4>& q : surface.quads) {
    // Triangles 2 f and 2 f + 1 of quad f, both keeping the quad's
    // orientation, so their normals face the body too.
    triangles_.push_back({q[0], q[1], q[2]});
    triangles_.push_back({q[0], q[2], q[3]});
  }
  closed_ = surface.closed;

  normals_.assign(triangles_.size(), Eigen::Vector3d::Zero());
  offsets_.assign(triangles_.size(), 0.0);
  bound_of_.assign(triangles_.size(), kNoTriangle);
  frames_.reserve(triangles_.size());
  for (uint32_t t = 0; t < triangles_.size(); ++t) {
    const auto& tri = triangles_[t];
    const Eigen::Vector3d& a = vertices_[tri[0]];
    const Eigen::Vector3d& b = vertices_[tri[1]];
    const Eigen::Vector3d& c = vertices_[tri[2]];
    frames_.emplace_back(a, b, c);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double size =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    // Zero-area triangles (collapsed grid edges) have no side; their
    // neighbours cover every point they could be closest for.
    if (!(n.norm() > 1e-14 * size)) {
      degenerate_ = true;
      continue;
    }
    normals_[t] = n.normalized();
    offsets_[t] = normals_[t].dot(a);
    Box3 box;
    for (uint32_t k : tri) box.extend(vertices_[k]);
    Bound bound;
    bound.normal = normals_[t];
    bound.offset = offsets_[t];
    bound.lo = box.lo;
    bound.hi = box.hi;
    bound.triangle = t;
    bound_of_[t] = static_cast<uint32_t>(bounds_.size());
    bounds_.push_back(bound);
  }

  boundary_ = std::move(surface.boundary);
  floor_z_ = surface.floor_z;
  if (!boundary_.empty()) {
    floor_z_ = std::numeric_limits<double>::infinity();
    for (uint32_t v : boundary_) floor_z_ = std::min(floor_z_, vertices_[v].z());
  }
  build_pseudo_normals();
  if (bounds_.size() > kTreeTriangles) build_tree();
}

// Median splits along the widest extent of the boxes' centres; the layout
// depends on the boxes alone.
void SeatSurface::build_tree() {
  tree_items_.resize(bounds_.size());
  for (uint32_t k = 0; k < tree_items_.size(); ++k) tree_items_[k] = k;
  struct Range {
    uint32_t node, begin, end;
  };
  tree_.emplace_back();
  std::vector<Range> todo = {{0, 0, static_cast<uint32_t>(tree_items_.size())}};
  auto centre = [&](uint32_t k, int axis) { return bounds_[k].lo[axis] + bounds_[k].hi[axis]; };
  while (!todo.empty()) {
    const Range r = todo.back();
    todo.pop_back();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo, clo = lo, chi = -lo;
    for (uint32_t k = r.begin; k < r.end; ++k) {
      const Bound& b = bounds_[tree_items_[k]];
      lo = lo.cwiseMin(b.lo);
      hi = hi.cwiseMax(b.hi);
      clo = clo.cwiseMin(b.lo + b.hi);
      chi = chi.cwiseMax(b.lo + b.hi);
    }
    tree_[r.node].lo = lo;
    tree_[r.node].hi = hi;
    tree_[r.node].begin = r.begin;
    tree_[r.node].end = r.end;
    if (r.end - r.begin <= kTreeLeaf) continue;
    int axis = 0;
    const Eigen::Vector3d extent = chi - clo;
    if (extent.y() > extent[axis]) axis = 1;
    if (extent.z() > extent[axis]) axis = 2;
    const uint32_t mid = r.begin + (r.end - r.begin) / 2;
    std::nth_element(tree_items_.begin() + r.begin, tree_items_.begin() + mid,
                     tree_items_.begin() + r.end, [&](uint32_t a, uint32_t b) {
                       const double ca = centre(a, axis), cb = centre(b, axis);
                       return ca < cb || (ca == cb && a < b);
                     });
    const int32_t left = static_cast<int32_t>(tree_.size());
    tree_.emplace_back();
    tree_.emplace_back();
    tree_[r.node].left = left;
    tree_[r.node].right = left + 1;
    todo.push_back({static_cast<uint32_t>(left + 1), mid, r.end});
    todo.push_back({static_cast<uint32_t>(left), r.begin, mid});
  }
}

template <class Visit, class Keep, class Pruned>
void SeatSurface::visit_near(const Eigen::Vector3d& p, Visit&& visit, Keep&& keep_sq,
                             Pruned&& pruned) const {
  uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const TreeNode& n = tree_[stack[--top]];
    const double d2 = box_distance_sq(n.lo, n.hi, p);
    if (d2 > keep_sq()) {
      pruned(d2);
      continue;
    }
    if (n.left < 0) {
      for (uint32_t k = n.begin; k < n.end; ++k) visit(bounds_[tree_items_[k]]);
      continue;
    }
    const TreeNode& a = tree_[n.left];
    const TreeNode& b = tree_[n.right];
    // The nearer child last, so it is visited first and tightens keep_sq.
    const bool left_first = box_distance_sq(a.lo, a.hi, p) <= box_distance_sq(b.lo, b.hi, p);
    stack[top++] = static_cast<uint32_t>(left_first ? n.right : n.left);
    stack[top++] = static_cast<uint32_t>(left_first ? n.left : n.right);
  }
}

void SeatSurface::build_pseudo_normals() {
  // Edges keyed by their sorted endpoints; a sort keeps the grouping (and
  // every sum) in one order.
  struct EdgeUse {
    uint32_t lo, hi, slot;  // slot = 3 t + k
  };
  std::vector<EdgeUse> uses;
  for (uint32_t t = 0; t < triangles_.size(); ++t) {
    if (normals_[t].isZero()) continue;
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t a = triangles_[t][k], b = triangles_[t][(k + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), 3 * t + k});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return std::tie(x.lo, x.hi, x.slot) < std::tie(y.lo, y.hi, y.slot);
  });
  edge_normals_.assign(3 * triangles_.size(), Eigen::Vector3d::Zero());
  edge_rim_.assign(3 * triangles_.size(), 0);
  vertex_rim_.assign(vertices_.size(), 0);
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) {
      sum += normals_[uses[j].slot / 3];
      ++j;
    }
    const bool rim = j - i == 1;
    for (size_t k = i; k < j; ++k) {
      edge_normals_[uses[k].slot] = sum;
      edge_rim_[uses[k].slot] = rim;
    }
    if (rim) vertex_rim_[uses[i].lo] = vertex_rim_[uses[i].hi] = 1;
    i = j;
  }
  vertex_normals_.assign(vertices_.size(), Eigen::Vector3d::Zero());
  for (uint32_t t = 0; t < triangles_.size(); ++t) {
    if (normals_[t].isZero()) continue;
    const auto& tri = triangles_[t];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& at = vertices_[tri[k]];
      vertex_normals_[tri[k]] +=
          corner_angle(at, vertices_[tri[(k + 1) % 3]], vertices_[tri[(k + 2) % 3]]) * normals_[t];
    }
  }
}

void SeatSurface::consider(const Eigen::Vector3d& p, uint32_t t, SurfaceHit& best,
                           double& rejected) const {
  const ClosestOnTriangle c = frames_[t].closest(p);
  const double d2 = (p - c.point).squaredNorm();
  const bool wins = d2 < best.squared_distance ||
                    (d2 == best.squared_distance && (!best.found() || t < best.triangle));
  // rejected: the nearest of everything that is not the best, a superseded
  // best included.
  if (!wins) {
    rejected = std::min(rejected, d2);
  } else {
    if (best.found()) rejected = std::min(rejected, best.squared_distance);
    best.triangle = t;
    best.squared_distance = d2;
    best.point = c.point;
    best.feature = c.feature;
  }
}

SurfaceHit SeatSurface::closest(const Eigen::Vector3d& p, double bound_sq, uint32_t hint,
                                double* lower_bound_sq) const {
  SurfaceHit best;
  best.squared_distance = bound_sq;
  double rejected = std::numeric_limits<double>::infinity();
  if (hint < triangles_.size() && !normals_[hint].isZero()) consider(p, hint, best, rejected);
  auto visit = [&](const Bound& b) {
    if (b.triangle == hint) return;
    // Strictly farther than the best cannot win or tie.
    const double lower = bound_sq_of(b, p);
    if (lower > best.squared_distance) {
      rejected = std::min(rejected, lower);
      return;
    }
    consider(p, b.triangle, best, rejected);
  };
  if (tree_.empty()) {
    for (const Bound& b : bounds_) visit(b);
  } else {
    visit_near(
        p, visit, [&] { return best.squared_distance; },
        [&](double d2) { rejected = std::min(rejected, d2); });
  }
  if (!best.found()) best.squared_distance = std::numeric_limits<double>::infinity();
  if (lower_bound_sq) *lower_bound_sq = best.found() ? best.squared_distance : rejected;
  return best;
}

SurfaceHit SeatSurface::closest_on(const Eigen::Vector3d& p, uint32_t triangle) const {
  const ClosestOnTriangle c = frames_[triangle].closest(p);
  SurfaceHit hit;
  hit.triangle = triangle;
  hit.point = c.point;
  hit.feature = c.feature;
  hit.squared_distance = (p - c.point).squaredNorm();
  return hit;
}

double SeatSurface::triangles_near(const Eigen::Vector3d& p, double limit, double spread,
                                   uint32_t hint, std::vector<Nearby>& out,
                                   uint32_t* nearest_triangle) const {
  const size_t start = out.size();
  const double infinite = std::numeric_limits<double>::infinity();
  SurfaceHit best;  // the nearest measured so far (ties by index)
  double rejected = infinite;
  if (hint < triangles_.size() && !normals_[hint].isZero()) consider(p, hint, best, rejected);
  double unlisted_sq = infinite;  // the smallest bound of a triangle left out
  // The running nearest only falls, so a triangle left out now would be
  // left out at the end too.
  auto keep_sq_of = [&] {
    const double keep = std::min(limit, std::sqrt(best.squared_distance) + spread);
    return keep * keep;
  };
  double keep_sq = keep_sq_of();
  auto visit = [&](const Bound& b) {
    const double lower_sq = bound_sq_of(b, p);
    if (lower_sq > keep_sq) {
      unlisted_sq = std::min(unlisted_sq, lower_sq);
      return;
    }
    double key_sq = lower_sq;
    if (lower_sq <= best.squared_distance) {  // it may be the nearest: measure it
      const SurfaceHit on = closest_on(p, b.triangle);
      key_sq = on.squared_distance;
      if (on.squared_distance < best.squared_distance ||
          (on.squared_distance == best.squared_distance && b.triangle < best.triangle)) {
        best = on;
        keep_sq = keep_sq_of();
      }
    }
    out.push_back({b.triangle, key_sq});  // squared for now
  };
  if (tree_.empty()) {
    for (const Bound& b : bounds_) visit(b);
  } else {
    visit_near(
        p, visit, [&] { return keep_sq; },
        [&](double d2) { unlisted_sq = std::min(unlisted_sq, d2); });
  }
  for (size_t k = start; k < out.size(); ++k) out[k].distance = std::sqrt(out[k].distance);
  const double nearest = std::sqrt(best.squared_distance);
  const double keep = std::min(limit, nearest + spread);
  size_t kept = start;
  for (size_t k = start; k < out.size(); ++k)
    if (out[k].distance <= keep) out[kept++] = out[k];
  out.resize(kept);
  std::sort(out.begin() + start, out.end(), [](const Nearby& a, const Nearby& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.triangle < b.triangle);
  });
  if (nearest_triangle) *nearest_triangle = nearest <= limit ? best.triangle : kNoTriangle;
  if (nearest <= limit) return nearest;
  return std::min(nearest, std::sqrt(std::min(unlisted_sq, rejected)));
}

SurfaceHit SeatSurface::closest_among(const Eigen::Vector3d& p, const Nearby* first,
                                      const Nearby* last, double offset, double bound_sq,
                                      double* nearest_sq, uint32_t hint) const {
  SurfaceHit best;
  best.squared_distance = bound_sq;
  double rejected = std::numeric_limits<double>::infinity();
  // The hint only tightens the bound early: consider() breaks ties by index,
  // so the answer is the same with or without it. (It must be on the list,
  // or the walk's bounds would not cover it; a neighbour's closest is.)
  if (hint != kNoTriangle) consider(p, hint, best, rejected);
  for (const Nearby* n = first; n != last; ++n) {
    // Lipschitz: nothing from here on can come nearer than this. Strictly
    // farther is needed to stop, so tied triangles are still compared.
    const double floor = n->distance - offset;
    if (floor > 0 && floor * floor > best.squared_distance) {
      rejected = std::min(rejected, floor * floor);
      break;
    }
    if (n->triangle == hint) continue;
    // The plane and the box bound the triangle's distance from below too.
    const double lower = bound_sq_of(bounds_[bound_of_[n->triangle]], p);
    if (lower > best.squared_distance) {
      rejected = std::min(rejected, lower);
      continue;
    }
    consider(p, n->triangle, best, rejected);
  }
  if (!best.found()) best.squared_distance = std::numeric_limits<double>::infinity();
  if (nearest_sq) *nearest_sq = std::min(best.squared_distance, rejected);
  return best;
}

// orient2d of p against the edge, always evaluated from the lower vertex
// index so that the two triangles of a shared edge see bit-identical values.
// A zero is resolved by moving p to p + (eps, eps^2) (simulation of
// simplicity), which puts a ray through an edge or vertex into exactly one of
// the triangles around it.
double SeatSurface::edge_orientation(uint32_t from, uint32_t to, const Eigen::Vector3d& p) const {
  const bool flip = from > to;
  const Eigen::Vector3d& a = vertices_[flip ? to : from];
  const Eigen::Vector3d& b = vertices_[flip ? from : to];
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  double v = dx * (p.y() - a.y()) - dy * (p.x() - a.x());
  if (v == 0) {
    // The perturbation's leading terms: -dy eps + dx eps^2. The smallest
    // double carries that sign and, as a barycentric weight, nothing else.
    const double s = dy != 0 ? -dy : dx;
    v = s > 0 ? std::numeric_limits<double>::denorm_min()
              : (s < 0 ? -std::numeric_limits<double>::denorm_min() : 0.0);
  }
  return flip ? -v : v;
}

bool SeatSurface::ray_crosses(uint32_t t, const Eigen::Vector3d& p) const {
  const auto& tri = triangles_[t];
  const double e0 = edge_orientation(tri[0], tri[1], p);
  const double e1 = edge_orientation(tri[1], tri[2], p);
  const double e2 = edge_orientation(tri[2], tri[0], p);
  const bool positive = e0 > 0 && e1 > 0 && e2 > 0;
  const bool negative = e0 < 0 && e1 < 0 && e2 < 0;
  if (!positive && !negative) return false;
  // Barycentric weights: each vertex gets its opposite edge's value.
  const double sum = e0 + e1 + e2;
  if (sum == 0) return false;
  const double z =
      (e1 * vertices_[tri[0]].z() + e2 * vertices_[tri[1]].z() + e0 * vertices_[tri[2]].z()) / sum;
  return z > p.z();
}

bool SeatSurface::below_floor_polygon(const Eigen::Vector3d& p) const {
  // The boundary loop as a fan from its first vertex, counted with signs: the
  // winding number of a possibly non-convex loop, with the same edge rule as
  // the ground ring's rim so the two agree where they meet.
  if (boundary_.size() < 3) return false;
  int winding = 0;
  const uint32_t b0 = boundary_[0];
  for (size_t k = 1; k + 1 < boundary_.size(); ++k) {
    const uint32_t b1 = boundary_[k], b2 = boundary_[k + 1];
    const double e0 = edge_orientation(b0, b1, p);
    const double e1 = edge_orientation(b1, b2, p);
    const double e2 = edge_orientation(b2, b0, p);
    if (e0 > 0 && e1 > 0 && e2 > 0) ++winding;
    if (e0 < 0 && e1 < 0 && e2 < 0) --winding;
  }
  return winding % 2 != 0;
}

bool SeatSurface::inside_by_ray(const Eigen::Vector3d& p) const {
  int crossings = 0;
  // The perturbed point p + (eps, eps^2) lies in a triangle only if p lies
  // in its closed box in x and y.
  auto under = [&p](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    return !(p.x() < lo.x() || p.x() > hi.x() || p.y() < lo.y() || p.y() > hi.y() ||
             p.z() > hi.z());
  };
  if (tree_.empty()) {
    for (const Bound& b : bounds_)
      if (under(b.lo, b.hi)) crossings += ray_crosses(b.triangle, p) ? 1 : 0;
  } else {
    uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const TreeNode& n = tree_[stack[--top]];
      if (!under(n.lo, n.hi)) continue;
      if (n.left >= 0) {
        stack[top++] = static_cast<uint32_t>(n.left);
        stack[top++] = static_cast<uint32_t>(n.right);
        continue;
      }
      for (uint32_t k = n.begin; k < n.end; ++k) {
        const Bound& b = bounds_[tree_items_[k]];
        if (under(b.lo, b.hi)) crossings += ray_crosses(b.triangle, p) ? 1 : 0;
      }
    }
  }
  if (p.z() < floor_z_ && below_floor_polygon(p)) ++crossings;
  return crossings % 2 == 1;
}

int SeatSurface::side_of(const Eigen::Vector3d& p, const SurfaceHit& hit) const {
  if (!hit.found()) return 0;
  const uint32_t t = hit.triangle;
  const auto& tri = triangles_[t];
  Eigen::Vector3d n;
  switch (hit.feature) {
    case TriangleFeature::kFace:
      n = normals_[t];
      break;
    case TriangleFeature::kEdgeAB:
    case TriangleFeature::kEdgeBC:
    case TriangleFeature::kEdgeCA: {
      const uint32_t slot = 3 * t + (static_cast<uint32_t>(hit.feature) -
                                     static_cast<uint32_t>(TriangleFeature::kEdgeAB));
      if (edge_rim_[slot]) return 0;
      n = edge_normals_[slot];
      break;
    }
    default: {
      const uint32_t v = tri[static_cast<uint32_t>(hit.feature) -
                             static_cast<uint32_t>(TriangleFeature::kVertexA)];
      if (vertex_rim_[v]) return 0;
      n = vertex_normals_[v];
      break;
    }
  }
  return (p - hit.point).dot(n) < 0 ? -1 : 1;
}

bool SeatSurface::inside(const Eigen::Vector3d& p, const SurfaceHit& hit) const {
  const int side = side_of(p, hit);
  if (!closed_) return side < 0;
  // Under the footprint, below the floor polygon, a vertex behind its
  // closest face is cut by that face however thin the solid above it is
  // (docs/metrics.md, "Penetration").
  if (side < 0 && in_ground(p)) return true;
  if (side != 0 && std::abs(p.z() - floor_z_) > std::sqrt(hit.squared_distance)) return side < 0;
  return inside_by_ray(p);
}

bool SeatSurface::inside_unbounded(const Eigen::Vector3d& p, uint32_t hint) const {
  if (!closed_) return false;
  if (in_ground(p)) {
    const SurfaceHit hit = closest(p, std::numeric_limits<double>::infinity(), hint);
    if (side_of(p, hit) < 0) return true;
  }
  return inside_by_ray(p);
}

}  // namespace seat
