// Weighted PCA and RANSAC plane fits (thesis 4.2.2-4.2.3, eq. 4.4-4.9; Fischler and Bolles 1981;
// Chum et al. 2003).
#include "fit/plane_fitting.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/numeric.h"
#include "seat.h"

namespace seat {
namespace {

// Rounds of the local optimisation after the sampling (fit_plane_ransac).
constexpr int kRefineRounds = 3;

// The normal search's first grid over the reference cone, and the step at
// which its refinement stops (search_normals, docs/template.md).
constexpr double kNormalGridStep = radians(9.0);
constexpr double kNormalFinestStep = radians(0.25);
constexpr int kNormalNeighbours = 8;
// Candidate planes of the fixed RANSAC closer than this about the locked axis
// are the same plane to within the mesh's resolution (docs/template.md).
constexpr double kFixedAngleStep = radians(0.25);
constexpr int kWidenings = 3;

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Eq. 4.7.
double reference_factor(const Eigen::Vector3d& normal, const SegmentPoints& points,
                        const FitControls& c) {
  const double delta = std::abs(angle_between(normal, points.reference));
  const double p = 1.0 - std::min(delta / c.reference_angle, 1.0);
  return 1.0 - c.reference_penalty + p * c.reference_penalty;
}

// Eq. 4.8 / 4.10 and the "between the centres" rejection; returns a negative
// factor for a rejected plane.
double parent_factor(const Plane& plane, const PlaneContext& ctx, const FitControls& c) {
  if (!ctx.has_parent) return 1.0;
  double alpha = 0;
  if (ctx.has_side) {
    Line line;
    const Eigen::Vector3d mid = 0.5 * (plane.centre + ctx.parent.centre);
    if (intersect_planes(plane, ctx.parent, mid, &line)) {
      const Eigen::Vector3d span = plane.centre - ctx.parent.centre;
      const double t = (line.point - ctx.parent.centre).dot(span) / span.squaredNorm();
      if (!(t >= 0.0 && t <= 1.0)) return -1.0;
      alpha = std::acos(std::min(1.0, std::abs(line.direction.dot(ctx.side))));
    }
  } else {
    const Eigen::Vector3d d2 = plane.normal.cross(ctx.parent.normal);
    const Eigen::Vector3d d1 = (plane.centre - ctx.parent.centre).cross(ctx.parent.normal);
    const double n = d1.norm() * d2.norm();
    if (n > 1e-12) alpha = std::acos(std::min(1.0, std::abs(d1.dot(d2)) / n));
  }
  const double p = 1.0 - std::min(alpha, c.parent_angle) / c.parent_angle;
  return 1.0 - c.angle_penalty + p * c.angle_penalty;
}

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

// A deterministic search of the same score over the normal (docs/template.md,
// "Normal search"): a grid over the reference cone, then a compass search
// (Kolda, Lewis & Torczon 2003) that halves its step down to a quarter degree.
// Sampled triples land near the best plane but each seed elsewhere, and the
// grid's vertices follow the planes: the seed moved total support by up to
// 17 %. The search lands on one plane whatever the seed.
PlaneFit search_normals(const SegmentPoints& points, const PlaneContext& ctx,
                        const FitControls& c) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < points.relevant.size(); ++i) {
    centroid += points.weight[i] * points.relevant[i];
  }
  centroid /= points.total_weight;
  const Eigen::Vector3d r = points.reference.normalized();
  const Eigen::Vector3d e1 = r.unitOrthogonal(), e2 = r.cross(e1);
  const double cap = c.reference_penalty >= 1.0 ? c.reference_angle : 0.5 * kPi;
  PlaneFit found;
  for (int ring = 0; ring * kNormalGridStep < cap; ++ring) {
    const double theta = ring * kNormalGridStep;
    const int around =
        std::max(1, static_cast<int>(std::ceil(2 * kPi * std::sin(theta) / kNormalGridStep)));
    for (int k = 0; k < around; ++k) {
      const double phi = 2 * kPi * k / around;
      const Eigen::Vector3d n =
          std::cos(theta) * r + std::sin(theta) * (std::cos(phi) * e1 + std::sin(phi) * e2);
      if (score_bound(points, n, c) <= found.score) continue;
      const PlaneFit fit = plane_of_normal(points, ctx, c, n, centroid);
      if (fit.score > found.score) found = fit;
    }
  }
  if (!(found.score > 0)) return found;
  for (double step = 0.5 * kNormalGridStep; step >= kNormalFinestStep;) {
    const Eigen::Vector3d n0 = found.plane.normal;
    const Eigen::Vector3d t1 = n0.unitOrthogonal(), t2 = n0.cross(t1);
    bool moved = false;
    for (int k = 0; k < kNormalNeighbours && !moved; ++k) {
      const double phi = 2 * kPi * k / kNormalNeighbours;
      const Eigen::Vector3d n =
          (std::cos(step) * n0 + std::sin(step) * (std::cos(phi) * t1 + std::sin(phi) * t2))
              .normalized();
      if (!inside_reference_cone(n, points, c)) continue;
      if (score_bound(points, n, c) <= found.score) continue;
      const PlaneFit fit = plane_of_normal(points, ctx, c, n, centroid);
      if (fit.score > found.score) {
        found = fit;
        moved = true;
      }
    }
    if (!moved) step *= 0.5;
  }
  return found;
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
  // The search wins ties, so equal scores give the seed-independent plane.
  const PlaneFit searched = search_normals(points, ctx, c);
  if (searched.score > 0 && searched.score >= best.score) best = searched;
  return best;
}

namespace {

bool passes_degeneration(const Plane& candidate, const Eigen::Vector3d& v1,
                         const DegenerationGuard& g) {
  if (!g.active) return true;
  Line line;
  if (!intersect_planes(candidate, g.previous, v1, &line)) return true;
  Eigen::Vector3d d = line.direction;
  if (d.dot(g.d0) < 0) d = -d;
  const Eigen::Vector3d p1 = v1 + d * g.width;
  const Eigen::Vector3d p0 = g.v0 + g.d0 * g.width;
  Eigen::Vector3d d01 = p1 - p0;
  d01 -= g.previous_normal * d01.dot(g.previous_normal);
  return d01.dot(v1 - g.v0) >= 0;
}

// The plane through the locked axis whose normal is nearest the reference:
// the outer face continues the inner one as closely as the lock allows, and
// the grid's repair pass (penetration_repair.h) clears any cut. Turning it
// away from the body instead stood the seat's outer faces on end.
PlaneFit fixed_fallback(const SegmentPoints& points, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& axis, const FitControls& c) {
  PlaneFit fit;
  fit.method = SEAT_FIT_FIXED_RANSAC;
  fit.found = true;
  Eigen::Vector3d n = points.reference - axis * points.reference.dot(axis);
  if (n.norm() < kZeroLength) n = axis.unitOrthogonal();
  fit.plane.centre = a;
  fit.plane.normal = oriented(n.normalized(), points.reference);
  fit.supported_weight = supported_weight(points, fit.plane, c.supporting_distance);
  fit.score = 0;
  return fit;
}

}  // namespace

PlaneFit fit_plane_fixed(const SegmentPoints& points, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b, const PlaneContext& ctx,
                         const DegenerationGuard& guard, const FitControls& controls) {
  const Eigen::Vector3d axis_raw = b - a;
  if (axis_raw.norm() < kZeroLength || points.relevant.empty()) {
    PlaneFit none;
    none.method = SEAT_FIT_FIXED_RANSAC;
    return none;
  }
  const Eigen::Vector3d axis = axis_raw.normalized();
  const Eigen::Vector3d mid = 0.5 * (a + b);
  // Each relevant vertex gives one plane about the axis; candidates are
  // listed by their angle so that planes closer than kFixedAngleStep are
  // evaluated once.
  Eigen::Vector3d e1 = points.reference - axis * points.reference.dot(axis);
  if (e1.norm() < kZeroLength) e1 = axis.unitOrthogonal();
  e1.normalize();
  const Eigen::Vector3d e2 = axis.cross(e1);
  std::vector<std::pair<double, Eigen::Vector3d>> candidates;
  candidates.reserve(points.relevant.size());
  for (const Eigen::Vector3d& p : points.relevant) {
    Eigen::Vector3d n = axis.cross(p - a);
    const double len = n.norm();
    if (len < kZeroLength) continue;
    n = oriented(n / len, points.reference);
    candidates.emplace_back(std::atan2(n.dot(e2), n.dot(e1)), n);
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  FitControls c = controls;
  for (int widening = 0; widening <= kWidenings; ++widening) {
    PlaneFit best;
    best.method = SEAT_FIT_FIXED_RANSAC;
    double last_angle = -1e9;
    for (const auto& cand : candidates) {
      if (cand.first - last_angle < kFixedAngleStep) continue;
      last_angle = cand.first;
      if (!inside_reference_cone(cand.second, points, c)) continue;
      if (score_bound(points, cand.second, c) < best.score) continue;
      PlaneFit fit;
      fit.method = SEAT_FIT_FIXED_RANSAC;
      fit.found = true;
      fit.plane.centre = mid;
      fit.plane.normal = cand.second;
      if (min_collision_margin(points, fit.plane) < -1e-9) continue;
      if (!passes_degeneration(fit.plane, a, guard)) continue;
      score(points, ctx, c, fit);
      if (fit.score > 0 && fit.score >= best.score) best = fit;
    }
    if (best.found) return best;
    c.supporting_distance *= 2.0;
  }
  return fixed_fallback(points, a, axis, controls);
}

}  // namespace seat
