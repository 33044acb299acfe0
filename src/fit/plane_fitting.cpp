// Weighted PCA and RANSAC plane fits (thesis 4.2.2-4.2.3, eq. 4.4-4.9; Fischler and Bolles 1981;
// Chum et al. 2003).
#include "fit/plane_fitting.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/numeric.h"
#include "fit/plane_refinement.h"
#include "seat.h"

namespace seat {
namespace {

// Rounds of the local optimisation after the sampling (fit_plane_ransac).
constexpr int kRefineRounds = 3;
// In the smooth score (plane_refinement.h) a plane whose intersection with
// its parent lies within this share of the span of either centre fades out
// towards the rejection there.
constexpr double kBetweenFade = 0.1;

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// An angle with its kink at 0 rounded over `rounding` (docs/template.md,
// "Refinement"): sqrt(a^2 + r^2) - r, the angle itself for r = 0.
double rounded(double angle, double rounding) {
  if (rounding <= 0) return angle;
  return std::sqrt(angle * angle + rounding * rounding) - rounding;
}

double reference_factor(const Eigen::Vector3d& normal, const SegmentPoints& points,
                        const FitControls& c) {
  return seat::reference_factor(normal, points.reference, c);
}

// 1 where t lies in [kBetweenFade, 1 - kBetweenFade], falling smoothly (C1)
// to 0 at 0 and 1: the smooth score rejects what eq. 4.10's test rejects.
double between_fade(double t) {
  const double in = std::min(t, 1.0 - t) / kBetweenFade;
  if (in >= 1) return 1.0;
  if (in <= 0) return 0.0;
  return in * in * (3.0 - 2.0 * in);
}

}  // namespace

double reference_factor(const Eigen::Vector3d& normal, const Eigen::Vector3d& reference,
                        const FitControls& c, double rounding) {
  const double delta = rounded(std::abs(angle_between(normal, reference)), rounding);
  const double p = 1.0 - std::min(delta / c.reference_angle, 1.0);
  return 1.0 - c.reference_penalty + p * c.reference_penalty;
}

double parent_factor(const Plane& plane, const PlaneContext& ctx, const FitControls& c,
                     double rounding) {
  if (!ctx.has_parent) return 1.0;
  double alpha = 0, between = 1;
  if (ctx.has_side) {
    Line line;
    const Eigen::Vector3d mid = 0.5 * (plane.centre + ctx.parent.centre);
    if (intersect_planes(plane, ctx.parent, mid, &line)) {
      const Eigen::Vector3d span = plane.centre - ctx.parent.centre;
      const double t = (line.point - ctx.parent.centre).dot(span) / span.squaredNorm();
      between = rounding > 0 ? between_fade(t) : (t >= 0.0 && t <= 1.0 ? 1.0 : 0.0);
      if (!(between > 0)) return -1.0;
      alpha = std::acos(std::min(1.0, std::abs(line.direction.dot(ctx.side))));
    }
  } else {
    const Eigen::Vector3d d2 = plane.normal.cross(ctx.parent.normal);
    const Eigen::Vector3d d1 = (plane.centre - ctx.parent.centre).cross(ctx.parent.normal);
    const double n = d1.norm() * d2.norm();
    if (n > 1e-12) alpha = std::acos(std::min(1.0, std::abs(d1.dot(d2)) / n));
  }
  const double p = 1.0 - std::min(rounded(alpha, rounding), c.parent_angle) / c.parent_angle;
  return between * (1.0 - c.angle_penalty + p * c.angle_penalty);
}

namespace {

double min_collision_margin(const SegmentPoints& points, const Plane& plane) {
  double lowest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < points.collision.size(); ++i) {
    const double d = (points.collision[i] - plane.centre).dot(plane.normal);
    lowest = std::min(lowest, d + points.collision_softness[i]);
  }
  return lowest;
}

Eigen::Vector3d oriented(Eigen::Vector3d n, const Eigen::Vector3d& reference) {
  return n.dot(reference) < 0 ? Eigen::Vector3d(-n) : n;
}

size_t sample_index(const std::vector<double>& cumulative, Random& random) {
  const double u = random.uniform() * cumulative.back();
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), u);
  return std::min(static_cast<size_t>(it - cumulative.begin()), cumulative.size() - 1);
}

// Eq. 4.9 with w_P at its largest (every relevant vertex supported) and the
// parent factor at its largest (1): what a plane with this normal can score
// at most. A candidate whose bound cannot beat the best so far skips the
// collision shift and the support count, which are the fit's inner loops;
// the result is the same.
double score_bound(const SegmentPoints& points, const Eigen::Vector3d& normal,
                   const FitControls& c) {
  return points.total_weight * reference_factor(normal, points, c);
}

void score(const SegmentPoints& points, const PlaneContext& ctx, const FitControls& c,
           PlaneFit& fit) {
  check_cancel(c.progress);
  const double parent = parent_factor(fit.plane, ctx, c);
  if (parent < 0) {
    fit.score = -1;
    return;
  }
  fit.supported_weight = supported_weight(points, fit.plane, c.supporting_distance);
  fit.score = fit.supported_weight * reference_factor(fit.plane.normal, points, c) * parent;
}

}  // namespace

void shift_out_of_collision(const SegmentPoints& points, Plane& plane) {
  if (points.collision.empty()) return;
  plane.centre += plane.normal * min_collision_margin(points, plane);
}

double supported_weight(const SegmentPoints& points, const Plane& plane,
                        double supporting_distance) {
  double sum = 0;
  for (size_t i = 0; i < points.relevant.size(); ++i) {
    const double d = (points.relevant[i] - plane.centre).dot(plane.normal);
    if (d >= -points.relevant_softness[i] && d <= supporting_distance) sum += points.weight[i];
  }
  return sum;
}

PlaneFit fit_plane_pca(const SegmentPoints& points, const FitControls& controls) {
  PlaneFit fit;
  fit.method = SEAT_FIT_PCA;
  if (points.relevant.empty()) return fit;
  const bool weighted = points.total_weight > 0;
  double total = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < points.relevant.size(); ++i) {
    const double w = weighted ? points.weight[i] : 1.0;
    centre += w * points.relevant[i];
    total += w;
  }
  centre /= total;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < points.relevant.size(); ++i) {
    const double w = weighted ? points.weight[i] : 1.0;
    const Eigen::Vector3d d = points.relevant[i] - centre;
    cov += w * d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  fit.plane.centre = centre;
  fit.plane.normal = oriented(eig.eigenvectors().col(0).normalized(), points.reference);
  shift_out_of_collision(points, fit.plane);
  fit.supported_weight = supported_weight(points, fit.plane, controls.supporting_distance);
  fit.score = fit.supported_weight * reference_factor(fit.plane.normal, points, controls);
  fit.found = true;
  return fit;
}

PlaneFit fit_plane_along(const SegmentPoints& points, const Eigen::Vector3d& normal,
                         const FitControls& controls) {
  PlaneFit fit;
  fit.method = SEAT_FIT_SKELETON;
  if (points.relevant.empty()) return fit;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& x : points.relevant) centre += x;
  fit.plane.centre = centre / static_cast<double>(points.relevant.size());
  fit.plane.normal = normal.normalized();
  shift_out_of_collision(points, fit.plane);
  fit.supported_weight = supported_weight(points, fit.plane, controls.supporting_distance);
  fit.score = fit.supported_weight;
  fit.found = true;
  return fit;
}

namespace {

// Local optimisation of the best sample (Chum, Matas & Kittler, "Locally
// optimized RANSAC", 2003): the importance-weighted least-squares plane of
// the vertices it supports, shifted out of collision, replaces it while it
// scores higher. Samples that find the same support then end on the same
// plane, so the seed moves the result less (docs/template.md, "Determinism").
void refine_on_support(const SegmentPoints& points, const PlaneContext& ctx, const FitControls& c,
                       PlaneFit& best) {
  for (int round = 0; round < kRefineRounds; ++round) {
    double total = 0;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    std::vector<size_t> support;
    for (size_t i = 0; i < points.relevant.size(); ++i) {
      const double d = (points.relevant[i] - best.plane.centre).dot(best.plane.normal);
      if (d < -points.relevant_softness[i] || d > c.supporting_distance) continue;
      support.push_back(i);
      centre += points.weight[i] * points.relevant[i];
      total += points.weight[i];
    }
    if (support.size() < 3 || !(total > 0)) return;
    centre /= total;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (size_t i : support) {
      const Eigen::Vector3d d = points.relevant[i] - centre;
      cov += points.weight[i] * d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    PlaneFit candidate = best;
    candidate.plane.centre = centre;
    candidate.plane.normal = oriented(eig.eigenvectors().col(0).normalized(), points.reference);
    shift_out_of_collision(points, candidate.plane);
    score(points, ctx, c, candidate);
    if (!(candidate.score > best.score)) return;
    best = candidate;
  }
}

// The plane of a normal through a point, scored: eq. 4.5 moves it until it
// touches the collision vertices, so with any collision vertices its place
// follows from the normal alone.
PlaneFit plane_of_normal(const SegmentPoints& points, const PlaneContext& ctx, const FitControls& c,
                         const Eigen::Vector3d& normal, const Eigen::Vector3d& through) {
  PlaneFit fit;
  fit.method = SEAT_FIT_RANSAC;
  fit.found = true;
  fit.plane.normal = normal;
  fit.plane.centre = through;
  shift_out_of_collision(points, fit.plane);
  score(points, ctx, c, fit);
  return fit;
}

bool inside_reference_cone(const Eigen::Vector3d& n, const SegmentPoints& points,
                           const FitControls& c) {
  return c.reference_penalty < 1.0 ||
         std::abs(angle_between(n, points.reference)) < c.reference_angle;
}

}  // namespace

PlaneFit fit_plane_ransac(const SegmentPoints& points, const PlaneContext& ctx,
                          const FitControls& c, Random& random) {
  PlaneFit best = fit_plane_pca(points, c);
  if (points.relevant.size() < 3 || !(points.total_weight > 0)) return best;
  {
    // The PCA plane competes under the same penalties as the samples.
    PlaneFit pca = best;
    score(points, ctx, c, pca);
    best.score = pca.score;
  }
  std::vector<double> cumulative(points.weight.size());
  double run = 0;
  for (size_t i = 0; i < points.weight.size(); ++i) cumulative[i] = run += points.weight[i];
  for (uint32_t it = 0; it < c.iterations; ++it) {
    const size_t i0 = sample_index(cumulative, random);
    const size_t i1 = sample_index(cumulative, random);
    const size_t i2 = sample_index(cumulative, random);
    if (i0 == i1 || i1 == i2 || i0 == i2) continue;
    const Eigen::Vector3d& a = points.relevant[i0];
    const Eigen::Vector3d& b = points.relevant[i1];
    const Eigen::Vector3d& d = points.relevant[i2];
    Eigen::Vector3d n = (b - a).cross(d - a);
    const double len = n.norm();
    if (!(len > kNoDirection)) continue;
    n = oriented(n / len, points.reference);
    if (!inside_reference_cone(n, points, c)) continue;  // its score would be 0
    if (score_bound(points, n, c) < best.score) continue;
    const PlaneFit candidate = plane_of_normal(points, ctx, c, n, (a + b + d) / 3.0);
    if (candidate.score >= best.score && candidate.score > 0) best = candidate;
  }
  if (best.method == SEAT_FIT_RANSAC) refine_on_support(points, ctx, c, best);
  return smooth_free_fit(points, ctx, c, best);
}

double degeneration_cosine(const Plane& candidate, const Eigen::Vector3d& v1,
                           const DegenerationGuard& g) {
  if (!g.active) return 1.0;
  Line line;
  if (!intersect_planes(candidate, g.previous, v1, &line)) return 1.0;
  Eigen::Vector3d d = line.direction;
  if (d.dot(g.d0) < 0) d = -d;
  const Eigen::Vector3d p1 = v1 + d * g.width;
  const Eigen::Vector3d p0 = g.v0 + g.d0 * g.width;
  Eigen::Vector3d d01 = p1 - p0;
  d01 -= g.previous_normal * d01.dot(g.previous_normal);
  const double scale = d01.norm() * (v1 - g.v0).norm();
  return scale > 0 ? d01.dot(v1 - g.v0) / scale : 1.0;
}

PlaneFit fit_plane_fixed(const SegmentPoints& points, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b, const PlaneContext& ctx,
                         const DegenerationGuard& guard, const FitControls& controls) {
  const Eigen::Vector3d axis_raw = b - a;
  if (axis_raw.norm() < kZeroLength || points.relevant.empty()) {
    PlaneFit none;
    none.method = SEAT_FIT_FIXED_RANSAC;
    return none;
  }
  return smooth_fixed_fit(points, a, b, ctx, guard, controls);
}

}  // namespace seat
