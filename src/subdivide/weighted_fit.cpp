// The weighted fitting (docs/subdivide.md, "The fit").
#include "subdivide/weighted_fit.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "seat.h"
#include "subdivide/body_correspondence.h"
#include "subdivide/cage_system.h"

namespace seat {
namespace {

// Body vertices farther than this from the starting surface take no part.
constexpr double kTrackRadius = 0.25;
// The data terms weigh a loaded vertex fully within kDataNear of the
// surface and fade it out smoothly by kDataFar (docs/subdivide.md, "Weights").
constexpr double kDataNear = 0.05, kDataFar = 0.15;
// The penalty holds the surface kSoftMargin short of the softness, and it
// and the pull switch on smoothly over kRamp.
constexpr double kSoftMargin = 0.005, kRamp = 0.005;
// Behind the surface by more than kDeep (fading out over kDeepRamp) a body
// vertex is taken to be outside the seat's solid after all (an arm beyond
// a side wall is behind the wall but not under the seat), not cut: the
// terms let it be. A real cut that deep is the guard's (docs/subdivide.md,
// "Terms").
constexpr double kDeep = kTermsReach, kDeepRamp = 0.02;
// Conforming means touching, not digging in: where the surface is inside
// the body the data terms weigh (1 + kInsideBias) times more, switched on
// smoothly over kRamp (docs/subdivide.md, "Terms").
constexpr double kInsideBias = 8.0;
// The rings' thin plate relative to the faces that carry the body.
constexpr double kGroundStiffness = 8.0, kBorderStiffness = 2.0;
// The thin-plate term's scale (m^2), so that smoothing 1 balances it against
// the data terms' mean squared distance (docs/subdivide.md, "Weights").
constexpr double kSmoothingScale = 1e-4;
// A Tikhonov pull to the start: keeps the matrix definite where neither data
// nor a locked vertex fixes a displacement the thin plate leaves free.
constexpr double kAnchor = 1e-9;

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

double scale_at(const std::vector<double>& scales, size_t i) {
  return scales.empty() ? 1.0 : scales[i];
}

// sum_j m_j |(L (X - X0))_j|^2 with the umbrella Laplacian of the cage's grid
// lines and m_j = smoothing kSmoothingScale scale_j / h_j^2 (h_j: the mean
// length of j's edges at the start), so the sum approximates the thin-plate
// energy of the displacement, whatever the cage's resolution.
Eigen::SparseMatrix<double> thin_plate(const SeatGrid& cage, double smoothing,
                                       const std::vector<double>& scales) {
  const uint32_t rows = cage.rows, cols = cage.cols;
  std::vector<Eigen::Triplet<double>> l, m;
  for (uint32_t r = 0; r <= rows; ++r) {
    for (uint32_t c = 0; c <= cols; ++c) {
      const uint32_t v = cage.vertex_index(r, c);
      std::vector<uint32_t> around;
      if (r > 0) around.push_back(cage.vertex_index(r - 1, c));
      if (r < rows) around.push_back(cage.vertex_index(r + 1, c));
      if (c > 0) around.push_back(cage.vertex_index(r, c - 1));
      if (c < cols) around.push_back(cage.vertex_index(r, c + 1));
      double h = 0;
      for (uint32_t u : around) h += (cage.vertices[u] - cage.vertices[v]).norm();
      h = std::max(h / around.size(), 1e-3);
      l.emplace_back(v, v, 1.0);
      for (uint32_t u : around) l.emplace_back(v, u, -1.0 / around.size());
      m.emplace_back(v, v, smoothing * kSmoothingScale * scale_at(scales, v) / (h * h));
    }
  }
  const Eigen::Index n = static_cast<Eigen::Index>(cage.vertices.size());
  Eigen::SparseMatrix<double> lm(n, n), mm(n, n);
  lm.setFromTriplets(l.begin(), l.end());
  mm.setFromTriplets(m.begin(), m.end());
  return Eigen::SparseMatrix<double>(lm.transpose() * mm * lm);
}

// The thin plate's weight per cage vertex by the kinds of its faces
// (docs/subdivide.md, "Weights"): the rings that only close the seat down
// to the floor are stiffer than the faces that carry the body, so the seat
// follows the body where it touches it and the rings stay smooth.
std::vector<double> kind_scales(const ControlCage& cage, const std::vector<double>& raised) {
  const SeatGrid& g = cage.grid;
  std::vector<double> sum(g.vertices.size(), 0.0), count(g.vertices.size(), 0.0);
  for (uint32_t r = 0; r < g.rows; ++r)
    for (uint32_t c = 0; c < g.cols; ++c) {
      const int32_t kind = g.face(r, c).kind;
      const double k = kind == SEAT_FACE_GROUND   ? kGroundStiffness
                       : kind == SEAT_FACE_BORDER ? kBorderStiffness
                                                  : 1.0;
      for (uint32_t v : g.quad(r, c)) {
        sum[v] += k;
        count[v] += 1;
      }
    }
  for (size_t v = 0; v < sum.size(); ++v)
    sum[v] = (count[v] > 0 ? sum[v] / count[v] : 1.0) * scale_at(raised, v);
  return sum;
}

// The constant part over the unknowns: the thin plate restricted to them,
// the anchor, and their right-hand side (S X0 + anchor X0).
void constant_part(const ControlCage& cage, const CageSystem& system, double smoothing,
                   const FitScales& scales, Eigen::SparseMatrix<double>& k, Eigen::MatrixX3d& rhs) {
  const Eigen::SparseMatrix<double> s =
      thin_plate(cage.grid, smoothing, kind_scales(cage, scales.smoothing));
  const Eigen::Index n = static_cast<Eigen::Index>(system.unknowns());
  std::vector<Eigen::Triplet<double>> t;
  rhs = Eigen::MatrixX3d::Zero(n, 3);
  for (Eigen::Index col = 0; col < s.outerSize(); ++col) {
    const int32_t uc = system.unknown_of(static_cast<uint32_t>(col));
    if (uc < 0) continue;
    for (Eigen::SparseMatrix<double>::InnerIterator it(s, col); it; ++it) {
      const int32_t ur = system.unknown_of(static_cast<uint32_t>(it.row()));
      if (ur < 0) continue;
      t.emplace_back(ur, uc, it.value());
      rhs.row(ur) += it.value() * cage.grid.vertices[col].transpose();
    }
  }
  for (Eigen::Index u = 0; u < n; ++u) t.emplace_back(u, u, kAnchor);
  k.resize(n, n);
  k.setFromTriplets(t.begin(), t.end());
  for (uint32_t v = 0; v < cage.grid.vertices.size(); ++v) {
    const int32_t u = system.unknown_of(v);
    if (u >= 0) rhs.row(u) += kAnchor * cage.grid.vertices[v].transpose();
  }
}

struct BodyTotals {
  double force = 0;        // sum of importance x area: the data weights' normaliser
  double loaded_area = 0;  // sum of area where importance > 0: the penalty's
};

BodyTotals body_totals(const FitBody& b) {
  BodyTotals t;
  for (size_t v = 0; v < b.positions->size(); ++v) {
    const double i = (*b.importance)[v], a = (*b.area)[v];
    if (!(i > 0) || !(a > 0)) continue;
    t.force += i * a;
    t.loaded_area += a;
  }
  return t;
}

struct TermContext {
  const SurfaceSampler& sampler;
  const FitBody& body;
  const SubdivideSettings& settings;
  const FitScales& scales;
  BodyTotals totals;
  std::vector<double> support;  // per sample: SupportField's
};

// How much a surface point may carry the body, per sample: 0 on the ground
// ring (the base down to the floor, thesis 6.2.3), 1 elsewhere, averaged
// over the quads around each sample, so a correspondence that walks onto
// the ground ring loses its data weight gradually, not at once.
std::vector<double> support_field(const ControlCage& cage, const SurfaceSampler& sampler) {
  const uint32_t rows = sampler.rows(), cols = sampler.cols();
  std::vector<double> sum(sampler.samples(), 0.0), count(sampler.samples(), 0.0);
  for (uint32_t i = 0; i < rows; ++i)
    for (uint32_t j = 0; j < cols; ++j) {
      const double f =
          cage.grid.faces[sampler.quad(i * cols + j).face].kind == SEAT_FACE_GROUND ? 0 : 1;
      for (uint32_t k : {sampler.sample_index(i, j), sampler.sample_index(i + 1, j),
                         sampler.sample_index(i + 1, j + 1), sampler.sample_index(i, j + 1)}) {
        sum[k] += f;
        count[k] += 1;
      }
    }
  for (size_t k = 0; k < sum.size(); ++k) sum[k] = count[k] > 0 ? sum[k] / count[k] : 0.0;
  return sum;
}

double support_at(const TermContext& in, const Correspondence& c) {
  const std::array<int, 3> k = SampledSurface::corners(c.half);
  const SampledSurface shape{in.sampler.rows(), in.sampler.cols(), nullptr, nullptr};
  double s = 0;
  for (int a = 0; a < 3; ++a) s += c.bary[a] * in.support[shape.corner_sample(c.quad, k[a])];
  return s;
}

// One body vertex's terms (docs/subdivide.md, "Terms"): every weight and
// target is a continuous function of the current surface.
void add_terms(const TermContext& in, const Tracked& t, CageSystem& system) {
  const uint32_t v = t.vertex;
  const Correspondence& c = t.c;
  const Eigen::Vector3d& x = (*in.body.positions)[v];
  const double importance = (*in.body.importance)[v], area = (*in.body.area)[v];
  if (!(area > 0)) return;
  auto add = [&](double weight, const Eigen::Vector3d& y) {
    system.add(c.quad, c.half, c.bary, weight, y);
  };
  const SubdivideSettings& s = in.settings;
  const double d = c.distance;
  const double soft = s.softness.empty() ? 0.0 : s.softness[v];
  const double behind = 1 - smoothstep((-d - kDeep) / kDeepRamp);
  if (importance > 0 && in.totals.force > 0) {
    const double w = importance * area / in.totals.force * support_at(in, c) *
                     (1 - smoothstep((std::abs(d) - kDataNear) / (kDataFar - kDataNear))) *
                     (1 + kInsideBias * smoothstep(-d / kRamp)) * behind;
    // Point to point: onto the body vertex. Point to the body's tangent
    // plane: the surface point projected onto it (so it may slide in it).
    const Eigen::Vector3d& n = (*in.body.normals)[v];
    const Eigen::Vector3d on_plane = c.point - (c.point - x).dot(n) * n;
    const double wp = s.point_weight, wt = s.plane_weight;
    add(w * (wp + wt), (wp * x + wt * on_plane) / (wp + wt));
    // The pull: beyond the supporting distance, onto it.
    const double pull = w * s.pull_weight * smoothstep((d - s.supporting_distance + kRamp) / kRamp);
    add(pull, x - std::min(d, s.supporting_distance) * c.normal);
  }
  if (in.totals.loaded_area > 0) {
    // Within kRamp of the limit it switches on and holds the surface where it
    // is; past the limit it pulls it back to the limit (the majoriser of the
    // one-sided max(0, depth - limit)^2 at the current depth, so no step it
    // allows can overshoot into the body).
    const double limit = std::max(soft - kSoftMargin, 0.0), depth = -d;
    const double w = s.penetration_weight * scale_at(in.scales.penetration, v) * area /
                     in.totals.loaded_area * smoothstep((depth - limit + kRamp) / kRamp) * behind;
    add(w, x + std::min(depth, limit) * c.normal);
  }
}

// How far (metres) body vertex t is from having a term: its distance may
// change by the surface's largest move before it has one, so until then its
// correspondence need not be followed.
double slack_of(const TermContext& in, const Tracked& t) {
  const double soft = in.settings.softness.empty() ? 0.0 : in.settings.softness[t.vertex];
  const double d = t.c.distance;
  const double penalty = d + std::max(soft - kSoftMargin, 0.0) - kRamp;
  if (!((*in.body.importance)[t.vertex] > 0)) return penalty;
  return std::min(penalty, std::abs(d) - kDataFar);
}

// The floor (docs/subdivide.md, "Terms"): a sample within kRamp of the
// floor rectangle's height, or below it, is held kFloorMargin above it, by
// the penalty's weight shared over the samples (the majoriser of the
// one-sided max(0, floor - z)^2, as for the body), times the sample's scale
// (raised by a refit where the surface reached the floor).
void add_floor_terms(const SurfaceSampler& sampler, const std::vector<Eigen::Vector3d>& positions,
                     double floor_z, double weight, const std::vector<double>& scales,
                     CageSystem& system) {
  if (!std::isfinite(floor_z)) return;
  const uint32_t rows = sampler.rows(), cols = sampler.cols();
  const double w = weight / static_cast<double>(sampler.samples());
  for (uint32_t i = 0; i <= rows; ++i)
    for (uint32_t j = 0; j <= cols; ++j) {
      const uint32_t k = sampler.sample_index(i, j);
      const Eigen::Vector3d& p = positions[k];
      const double limit = floor_z + kFloorMargin;
      const double on = smoothstep((limit - p.z() + kRamp) / kRamp);
      if (!(on > 0)) continue;
      // the sample as a corner of a quad: (i, j) is corner 0 of quad (i, j),
      // 1 of (i - 1, j), 2 of (i - 1, j - 1), 3 of (i, j - 1)
      const uint32_t qi = std::min(i, rows - 1), qj = std::min(j, cols - 1);
      const int corner = (i > qi ? 1 : 0) + (j > qj ? (i > qi ? 1 : 3) : 0);
      const int half = corner == 3 ? 1 : 0;
      std::array<double, 3> bary = {0, 0, 0};
      bary[corner == 0 ? 0 : corner == 1 ? 1 : 2] = 1;
      const Eigen::Vector3d target(p.x(), p.y(), std::max(p.z(), limit));
      system.add(qi * cols + qj, half, bary, w * on * scale_at(scales, k), target);
    }
}

double largest_move(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  double most = 0;
  for (size_t k = 0; k < a.size(); ++k) most = std::max(most, (a[k] - b[k]).norm());
  return most;
}

double weighted_distance(const std::vector<Tracked>& tracked, const FitBody& body) {
  double sum = 0, weight = 0;
  for (const Tracked& t : tracked) {
    const double w = (*body.importance)[t.vertex] * (*body.area)[t.vertex];
    if (!(w > 0)) continue;
    sum += w * t.c.distance * t.c.distance;
    weight += w;
  }
  return weight > 0 ? std::sqrt(sum / weight) : 0.0;
}

}  // namespace

CageFit fit_cage(const ControlCage& cage, const SurfaceSampler& sampler, CageSystem& system,
                 const FitBody& body, const SubdivideSettings& settings, const FitScales& scales,
                 const std::vector<Eigen::Vector3d>* start, uint32_t iterations) {
  CageFit out;
  out.vertices = start != nullptr ? *start : cage.grid.vertices;
  std::vector<Eigen::Vector3d> positions, normals;
  sampler.evaluate(out.vertices, positions, normals);
  const SampledSurface surface{sampler.rows(), sampler.cols(), &positions, &normals};
  std::vector<Tracked> tracked =
      track_near(surface, *body.positions, kTrackRadius, settings.cancel);
  out.distance_before = weighted_distance(tracked, body);
  Eigen::SparseMatrix<double> constant;
  Eigen::MatrixX3d constant_rhs;
  constant_part(cage, system, settings.smoothing, scales, constant, constant_rhs);
  const TermContext context{
      sampler, body, settings, scales, body_totals(body), support_field(cage, sampler)};
  std::vector<double> slack(tracked.size());
  for (size_t k = 0; k < tracked.size(); ++k) slack[k] = slack_of(context, tracked[k]);
  std::vector<Eigen::Vector3d> last;
  for (uint32_t it = 0; it < iterations; ++it) {
    if (settings.progress && !settings.progress(double(it) / iterations)) {
      out.cancelled = true;
      return out;
    }
    system.reset(constant, constant_rhs);
    for (size_t k = 0; k < tracked.size(); ++k) {
      if (settings.cancel != nullptr) settings.cancel->check_every(k, 256);
      if (slack[k] <= 0) add_terms(context, tracked[k], system);
    }
    add_floor_terms(sampler, positions, cage.floor_z, settings.penetration_weight, scales.floor,
                    system);
    if (!system.solve(out.vertices)) {
      out.solver_failed = true;
      return out;
    }
    last.swap(positions);
    sampler.evaluate(out.vertices, positions, normals);
    ++out.iterations;
    const double moved = largest_move(positions, last);
    for (size_t k = 0; k < tracked.size(); ++k) {
      if (settings.cancel != nullptr) settings.cancel->check_every(k, 64);
      slack[k] -= moved;
      if (slack[k] > 0) continue;
      project_correspondence(surface, (*body.positions)[tracked[k].vertex], tracked[k].c);
      slack[k] = slack_of(context, tracked[k]);
    }
  }
  out.distance_after = weighted_distance(tracked, body);
  return out;
}

}  // namespace seat
