// Where body vertices meet the sampled surface (docs/subdivide.md,
// "Correspondences").
#include "subdivide/body_correspondence.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <nanoflann.hpp>

#include "core/checked_fill.h"
#include "core/progress.h"
#include "geometry/vertex_buckets.h"

namespace seat {
namespace {

void finish(const SampledSurface& s, const Eigen::Vector3d& p, Correspondence& c) {
  const std::array<int, 3> k = SampledSurface::corners(c.half);
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) n += c.bary[i] * (*s.normals)[s.corner_sample(c.quad, k[i])];
  c.normal = n.norm() > 0 ? n.normalized() : Eigen::Vector3d::UnitZ();
  const double d = (p - c.point).norm();
  c.distance = (p - c.point).dot(c.normal) >= 0 ? d : -d;
}

struct SampleCloud {
  const std::vector<Eigen::Vector3d>& points;
  size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(size_t i, size_t dim) const { return points[i][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

}  // namespace

uint32_t SampledSurface::corner_sample(uint32_t quad, int k) const {
  const uint32_t i = quad / cols, j = quad % cols;
  switch (k) {
    case 0:
      return sample(i, j);
    case 1:
      return sample(i + 1, j);
    case 2:
      return sample(i + 1, j + 1);
    default:
      return sample(i, j + 1);
  }
}

namespace {

// The normal-field projection (docs/subdivide.md, "Correspondences"): on
// triangle (quad, half), the barycentrics (1 - u - v, u, v) and offset t
// with p(u, v) + t n(u, v) = x, p and n interpolated linearly over the
// corners (n unnormalised), by Newton from the triangle's current estimate.
// The interpolated normals agree along a shared edge, so the solution is
// continuous across edges, and unlike the closest point on the flat
// triangles it does not jump across the bisector of two of them.
constexpr int kNewtonSteps = 8;
// Newton stops once a step is this small in barycentrics (quadratic
// convergence: the next would change the result by rounding alone), or when
// its estimate is this far outside the triangle.
constexpr double kConverged = 1e-13, kBeyond = 0.5;
// A solution this far outside its triangle (in barycentrics) is on its edge:
// rounding, not a reason to move on (and back).
constexpr double kInside = 1e-12;

bool project_on(const SampledSurface& s, const Eigen::Vector3d& x, uint32_t quad, int half,
                bool may_leave, double& u, double& v) {
  const std::array<int, 3> k = SampledSurface::corners(half);
  const std::vector<Eigen::Vector3d>& ps = *s.positions;
  const std::vector<Eigen::Vector3d>& ns = *s.normals;
  const Eigen::Vector3d& a = ps[s.corner_sample(quad, k[0])];
  const Eigen::Vector3d ab = ps[s.corner_sample(quad, k[1])] - a;
  const Eigen::Vector3d ac = ps[s.corner_sample(quad, k[2])] - a;
  const Eigen::Vector3d& na = ns[s.corner_sample(quad, k[0])];
  const Eigen::Vector3d nab = ns[s.corner_sample(quad, k[1])] - na;
  const Eigen::Vector3d nac = ns[s.corner_sample(quad, k[2])] - na;
  Eigen::Vector3d n = na + u * nab + v * nac;
  double t = n.squaredNorm() > 0 ? (x - a - u * ab - v * ac).dot(n) / n.squaredNorm() : 0.0;
  for (int step = 0; step < kNewtonSteps; ++step) {
    n = na + u * nab + v * nac;
    const Eigen::Vector3d f = a + u * ab + v * ac + t * n - x;
    Eigen::Matrix3d j;
    j.col(0) = ab + t * nab;
    j.col(1) = ac + t * nac;
    j.col(2) = n;
    const Eigen::Vector3d d = j.inverse() * f;
    if (!d.allFinite()) return false;
    // a step past a neighbour's reach is cut short: the walk then moves on
    const double most = std::max(std::abs(d.x()), std::abs(d.y()));
    const double cut = most > 2 ? 2 / most : 1.0;
    u -= cut * d.x();
    v -= cut * d.y();
    t -= cut * d.z();
    // converged to rounding, or the solution lies well beyond this triangle
    // (the walk moves on, and the triangle it ends on converges in full)
    if (most < kConverged || (may_leave && std::min({1 - u - v, u, v}) < -kBeyond)) break;
  }
  return true;
}

// Where no triangle holds the solution (at the rim, or each of two
// triangles sends it to the other), the point of the edge between them
// nearest to solving it: s along the edge from corner p to corner q and t
// minimising |p + s (q - p) + t n(s) - x|, by Gauss-Newton, s within the
// edge. Where a triangle's solution reaches the edge it is this one, so the
// correspondence stays continuous as it comes and goes.
double edge_projection(const SampledSurface& s, const Eigen::Vector3d& x, uint32_t quad, int kp,
                       int kq) {
  const Eigen::Vector3d& p = (*s.positions)[s.corner_sample(quad, kp)];
  const Eigen::Vector3d pq = (*s.positions)[s.corner_sample(quad, kq)] - p;
  const Eigen::Vector3d& np = (*s.normals)[s.corner_sample(quad, kp)];
  const Eigen::Vector3d npq = (*s.normals)[s.corner_sample(quad, kq)] - np;
  double e = pq.squaredNorm() > 0 ? std::clamp((x - p).dot(pq) / pq.squaredNorm(), 0.0, 1.0) : 0;
  for (int step = 0; step < kNewtonSteps; ++step) {
    const Eigen::Vector3d n = np + e * npq;
    const double t = n.squaredNorm() > 0 ? (x - p - e * pq).dot(n) / n.squaredNorm() : 0.0;
    const Eigen::Vector3d f = p + e * pq + t * n - x, j = pq + t * npq;
    if (!(j.squaredNorm() > 0)) break;
    const double d = f.dot(j) / j.squaredNorm();
    e = std::clamp(e - d, 0.0, 1.0);
    if (std::abs(d) < kConverged) break;
  }
  return e;
}

// The triangle across edge e of triangle (quad, half): e is the edge
// opposite barycentric e (0: the first corner). False at the surface's rim.
bool across(const SampledSurface& s, uint32_t& quad, int& half, int e) {
  if (e == (half == 0 ? 1 : 2)) {  // the diagonal
    half = 1 - half;
    return true;
  }
  const int32_t i = static_cast<int32_t>(quad / s.cols), j = static_cast<int32_t>(quad % s.cols);
  // half 0: opposite 0 is quad edge 1 (row i + 1), opposite 2 is edge 0
  // (column j); half 1: opposite 0 is edge 2 (column j + 1), opposite 1
  // is edge 3 (row i). Across edge 0 or 1 lies half 1, across 2 or 3 half 0.
  const int di = half == 0 ? (e == 0 ? 1 : 0) : (e == 1 ? -1 : 0);
  const int dj = half == 0 ? (e == 2 ? -1 : 0) : (e == 0 ? 1 : 0);
  const int32_t a = i + di, b = j + dj;
  if (a < 0 || b < 0 || a >= static_cast<int32_t>(s.rows) || b >= static_cast<int32_t>(s.cols))
    return false;
  quad = static_cast<uint32_t>(a) * s.cols + static_cast<uint32_t>(b);
  half = 1 - half;
  return true;
}

}  // namespace

void project_correspondence(const SampledSurface& s, const Eigen::Vector3d& x, Correspondence& c) {
  uint32_t quad = c.quad;
  int half = c.half;
  double u = c.bary[1], v = c.bary[2];
  const uint32_t max_steps = 4 * (s.rows + s.cols);
  uint32_t came_from = UINT32_MAX;  // the triangle before, as 2 quad + half
  for (uint32_t step = 0; step < max_steps; ++step) {
    if (!project_on(s, x, quad, half, true, u, v)) break;
    const double b[3] = {1 - u - v, u, v};
    const int worst = static_cast<int>(std::min_element(b, b + 3) - b);
    if (b[worst] >= -kInside) break;
    uint32_t q = quad;
    int h = half;
    // at the rim, or sent back where it came from: no triangle holds the
    // solution, the edge between them gives the nearest
    if (!across(s, q, h, worst) || 2 * q + h == came_from) {
      const std::array<int, 3> k = SampledSurface::corners(half);
      const double e = edge_projection(s, x, quad, k[(worst + 1) % 3], k[(worst + 2) % 3]);
      double w[3];
      w[worst] = 0;
      w[(worst + 1) % 3] = 1 - e;
      w[(worst + 2) % 3] = e;
      u = w[1];
      v = w[2];
      break;
    }
    came_from = 2 * quad + half;
    quad = q;
    half = h;
    u = v = 1.0 / 3;  // Newton converges from the centre of the next one
  }
  // within the triangle: on the rim (or where the walk gave up) the nearest
  // barycentrics inside it, a continuous clamp
  double b[3] = {std::max(1 - u - v, 0.0), std::max(u, 0.0), std::max(v, 0.0)};
  const double sum = b[0] + b[1] + b[2];
  for (double& w : b) w = sum > 0 ? w / sum : 1.0 / 3;
  c.quad = quad;
  c.half = static_cast<uint8_t>(half);
  c.bary = {b[0], b[1], b[2]};
  const std::array<int, 3> k = SampledSurface::corners(half);
  c.point = Eigen::Vector3d::Zero();
  for (int a = 0; a < 3; ++a) c.point += c.bary[a] * (*s.positions)[s.corner_sample(quad, k[a])];
  finish(s, x, c);
}

namespace {

using SampleTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, SampleCloud>,
                                        SampleCloud, 3, uint32_t>;

// The quad whose corner 0 is the sample nearest p (clamped at the far edges).
uint32_t start_quad(const SampledSurface& s, const SampleTree& tree, const Eigen::Vector3d& p,
                    double* distance) {
  uint32_t nearest = 0;
  double squared = 0;
  tree.knnSearch(p.data(), 1, &nearest, &squared);
  if (distance) *distance = std::sqrt(squared);
  const uint32_t i = std::min(nearest / (s.cols + 1), s.rows - 1);
  const uint32_t j = std::min(nearest % (s.cols + 1), s.cols - 1);
  return i * s.cols + j;
}

// Cells of 5 cm: a point is then within 4.4 cm of its cell's centre, a
// short walk from the centre's nearest sample.
constexpr double kCell = 0.05;

}  // namespace

std::vector<Tracked> track_near(const SampledSurface& s, const std::vector<Eigen::Vector3d>& points,
                                double radius, const Progress* cancel) {
  std::vector<Tracked> out;
  if (points.empty() || s.rows == 0 || s.cols == 0) return out;
  const Progress none;
  const Progress& progress = cancel != nullptr ? *cancel : none;
  // Only the near points are kept, in chunks that never move (a per-vertex
  // array of correspondences is 80 MB at 850k vertices, and growing one
  // copies it whole: docs/cancel.md, "Fresh memory"); each point's slot
  // among them puts them back in vertex order.
  constexpr uint32_t kFar = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> slot = filled_checked(points.size(), kFar, progress);
  std::deque<Tracked> near;
  const SampleCloud cloud{*s.positions};
  const SampleTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  const VertexBuckets buckets(points, kCell, 256, progress);
  const double half_diagonal = 0.5 * std::sqrt(3.0) * buckets.cell_size();
  size_t visited = 0;
  for (uint32_t cell = 0; cell < buckets.cells(); ++cell) {
    if (buckets.begin(cell) == buckets.end(cell)) continue;
    progress.check();
    double centre_distance = 0;
    start_quad(s, tree, buckets.centre_of(cell), &centre_distance);
    // The nearest sample is no farther than the surface plus a quad's reach
    // (a radius's worth, generously), so this only skips cells that are
    // surely out of range.
    if (centre_distance - half_diagonal > 2 * radius) continue;
    for (const uint32_t* v = buckets.begin(cell); v != buckets.end(cell); ++v) {
      progress.check_every(++visited, 64);
      Tracked t;
      t.vertex = *v;
      t.c.quad = start_quad(s, tree, points[*v], nullptr);
      project_correspondence(s, points[*v], t.c);
      if (std::abs(t.c.distance) > radius) continue;
      slot[*v] = static_cast<uint32_t>(near.size());
      near.push_back(t);
    }
  }
  out.reserve(near.size());
  for (size_t v = 0; v < points.size(); ++v) {
    progress.check_every(v);
    if (slot[v] != kFar) out.push_back(near[slot[v]]);
  }
  return out;
}

}  // namespace seat
