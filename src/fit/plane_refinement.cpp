// The smooth search and refinement of a fitted plane (docs/template.md, "Smooth search"): a grid
// or lattice picks the basins, Newton's method with a trust region (Nocedal & Wright 2006, ch. 4)
// finds each basin's optimum, the best optimum wins.
#include "fit/plane_refinement.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/numeric.h"
#include "fit/smooth_score.h"
#include "seat.h"

namespace seat {
namespace {

// The grid over the reference cone (rings this far apart), and how many of
// its best normals, at least kDistinct apart, are refined.
constexpr double kGridStep = radians(9.0);
constexpr int kGridStarts = 3;
constexpr double kDistinct = radians(13.5);
// The fixed planes' lattice of angles, and how many of its best, at least
// kFixedDistinct apart, are refined.
constexpr double kLatticeStep = radians(1.0);
constexpr int kLatticeStarts = 2;
constexpr double kFixedDistinct = radians(3.0);
// Optima closer than this are one (rad): a start there ends where the
// earlier one did.
constexpr double kSameOptimum = radians(0.5);
// Newton: the first trust radius, the step below which it has converged, and
// a cap on the iterations.
constexpr double kFirstRadius = radians(2.0);
constexpr double kConverged = 1e-12;
constexpr int kMaxIterations = 60;
constexpr int kWidenings = 3;
// An optimum whose score is below kLeanTo of the segment's weight leans
// towards the wider search's plane, wholly below kLeanFrom (leaning_angle):
// a plane that supports one percent of its part is noise.
constexpr double kLeanFrom = 0.01, kLeanTo = 0.05;

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

Eigen::Vector3d weighted_centroid(const SegmentPoints& p) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double total = 0;
  for (size_t i = 0; i < p.relevant.size(); ++i) {
    c += p.weight[i] * p.relevant[i];
    total += p.weight[i];
  }
  return total > 0 ? Eigen::Vector3d(c / total) : p.relevant.front();
}

// The ascent step: Newton's where the Hessian is negative definite, else
// along the gradient; at most `radius` long.
Eigen::Vector2d ascent_step(const Local& s, double radius, bool& clipped) {
  Eigen::Vector2d step = Eigen::Vector2d::Zero();
  const Eigen::Matrix2d& h = s.h;
  if (h(0, 0) < 0 && h.determinant() > 0) {
    step = -h.inverse() * s.g;
  } else if (s.g.norm() > 0) {
    step = s.g.normalized() * radius;
  }
  clipped = step.norm() > radius;
  if (clipped) step *= radius / step.norm();
  return step;
}

// A free plane's normal refined to its basin's optimum; v is its score.
struct Optimum {
  Eigen::Vector3d n;
  double v = -1;
};

Optimum refine_normal(SmoothScore& score, const Eigen::Vector3d& start,
                      const Eigen::Vector3d& through) {
  Chart chart = chart_at(start, through);
  Local s;
  if (!score.evaluate(chart, s) || !(s.v > 0)) return {start, -1};
  double radius = kFirstRadius;
  for (int it = 0; it < kMaxIterations; ++it) {
    bool clipped = false;
    const Eigen::Vector2d step = ascent_step(s, radius, clipped);
    if (!(step.norm() > 0)) break;
    const Chart next = chart_at(chart.at(step.x(), step.y()), through);
    Local t;
    if (score.evaluate(next, t) && t.v >= s.v) {
      chart = next;
      s = t;
      if (!clipped && step.norm() < kConverged) break;
    } else {
      radius = 0.5 * step.norm();
      if (radius < kConverged) break;
    }
  }
  return {chart.n, s.v};
}

struct Scored {
  double v;
  Eigen::Vector3d n;
};

// The best of `all`, each at least `apart` from those taken, at most `count`.
std::vector<Scored> best_distinct(std::vector<Scored> all, int count, double apart) {
  std::stable_sort(all.begin(), all.end(),
                   [](const Scored& a, const Scored& b) { return a.v > b.v; });
  std::vector<Scored> out;
  for (const Scored& s : all) {
    if (static_cast<int>(out.size()) == count) break;
    bool near = false;
    for (const Scored& o : out) near |= angle_between(o.n, s.n) < apart;
    if (!near) out.push_back(s);
  }
  return out;
}

// The smooth score on the normal search's grid over the reference cone
// (rings kGridStep apart; docs/template.md).
std::vector<Scored> grid_normals(SmoothScore& score, const SegmentPoints& points,
                                 const FitControls& c, const Eigen::Vector3d& through) {
  const Eigen::Vector3d r = points.reference.normalized();
  const Eigen::Vector3d e1 = r.unitOrthogonal(), e2 = r.cross(e1);
  const double cap = c.reference_penalty >= 1.0 ? c.reference_angle : 0.5 * kPi;
  std::vector<Scored> out;
  for (int ring = 0; ring * kGridStep < cap; ++ring) {
    const double theta = ring * kGridStep;
    const int around =
        std::max(1, static_cast<int>(std::ceil(2 * kPi * std::sin(theta) / kGridStep)));
    for (int k = 0; k < around; ++k) {
      const double phi = 2 * kPi * k / around;
      const Eigen::Vector3d n =
          std::cos(theta) * r + std::sin(theta) * (std::cos(phi) * e1 + std::sin(phi) * e2);
      const double v = score.value(chart_at(n, through));
      if (v > 0) out.push_back({v, n});
    }
  }
  return out;
}

PlaneFit free_plane(const SegmentPoints& points, const FitControls& c, const SmoothScore& score,
                    const Optimum& o, const Eigen::Vector3d& through, int32_t method) {
  PlaneFit out;
  out.found = true;
  out.method = method;
  out.plane.normal = o.n;
  out.plane.centre = through + o.n * score.hard_shift(o.n, through);
  out.score = o.v;
  out.supported_weight = supported_weight(points, out.plane, c.supporting_distance);
  return out;
}

}  // namespace

PlaneFit smooth_free_fit(const SegmentPoints& points, const PlaneContext& ctx, const FitControls& c,
                         const PlaneFit& sampled) {
  if (points.relevant.size() < 3 || !(points.total_weight > 0)) return sampled;
  SmoothScore score(points, ctx, c);
  const Eigen::Vector3d through = weighted_centroid(points);
  std::vector<Scored> starts =
      best_distinct(grid_normals(score, points, c, through), kGridStarts, kDistinct);
  Optimum best;
  int32_t method = SEAT_FIT_RANSAC;
  std::vector<Optimum> found;
  auto consider = [&](const Eigen::Vector3d& n, int32_t m) {
    for (const Optimum& f : found)
      if (angle_between(f.n, n) < kSameOptimum) return;  // a basin already climbed
    const Optimum o = refine_normal(score, n, through);
    if (!(o.v > 0)) return;
    for (const Optimum& f : found)
      if (angle_between(f.n, o.n) < kSameOptimum) return;  // ended on an optimum found before
    found.push_back(o);
    if (o.v > best.v) {
      best = o;
      method = m;
    }
  };
  for (const Scored& s : starts) consider(s.n, SEAT_FIT_RANSAC);
  if (sampled.found) consider(sampled.plane.normal, sampled.method);
  // The parent factor peaks where the plane is parallel to its parent row's,
  // an optimum no other start need climb to: without this start it was found
  // only when RANSAC's winning sample fell into it, which noise of 1e-7 m on
  // the body decided (docs/stability.md, "Noise, traced again").
  if (ctx.has_parent) consider(ctx.parent.normal, SEAT_FIT_RANSAC);
  if (!(best.v > 0)) return sampled;
  return free_plane(points, c, score, best, through, method);
}

namespace {

// Planes about a fixed axis: the normal at angle theta from e1 towards e2.
struct AxisPlanes {
  Eigen::Vector3d a, mid, e1, e2, axis;
  Eigen::Vector3d normal(double theta) const { return std::cos(theta) * e1 + std::sin(theta) * e2; }
  Chart chart(double theta) const {
    Chart c;
    c.n = normal(theta);
    c.t1 = -std::sin(theta) * e1 + std::cos(theta) * e2;
    c.t2 = axis;
    c.through = mid;
    return c;
  }
};

// The angle's optimum from a start (Newton in one angle); v is its score.
Scored refine_angle(SmoothScore& score, const AxisPlanes& ap, double theta) {
  Local s;
  if (!score.evaluate(ap.chart(theta), s) || !(s.v > 0)) return {-1, Eigen::Vector3d::Zero()};
  double radius = kFirstRadius;
  for (int it = 0; it < kMaxIterations && s.g.x() != 0; ++it) {
    double step = s.h(0, 0) < 0 ? -s.g.x() / s.h(0, 0) : (s.g.x() > 0 ? radius : -radius);
    const bool clipped = std::abs(step) > radius;
    step = std::clamp(step, -radius, radius);
    Local t;
    if (score.evaluate(ap.chart(theta + step), t) && t.v >= s.v) {
      theta += step;
      s = t;
      if (!clipped && std::abs(step) < kConverged) break;
    } else {
      radius = 0.5 * std::abs(step);
      if (radius < kConverged) break;
    }
  }
  return {s.v, Eigen::Vector3d(theta, 0, 0)};
}

// The start angles: a lattice k kLatticeStep over the reference cone (a
// half turn without the reference penalty), nearest the reference first,
// then the planes through the axis and each relevant vertex (the fixed
// RANSAC's candidates), which find the slivers where a plane turned onto the
// body just touches it.
std::vector<double> start_angles(const SegmentPoints& points, const AxisPlanes& ap,
                                 const FitControls& c) {
  std::vector<double> out;
  const double cap = c.reference_penalty >= 1.0 ? c.reference_angle : 0.5 * kPi;
  const int last = static_cast<int>(std::ceil(cap / kLatticeStep));
  for (int k = 0; k <= 2 * last; ++k)
    out.push_back((k % 2 ? 1 : -1) * ((k + 1) / 2) * kLatticeStep);
  for (const Eigen::Vector3d& p : points.relevant) {
    Eigen::Vector3d n = ap.axis.cross(p - ap.a);
    if (n.norm() < kZeroLength) continue;
    if (n.dot(points.reference) < 0) n = -n;
    out.push_back(std::atan2(n.dot(ap.e2), n.dot(ap.e1)));
  }
  return out;
}

// The start angles scored (those that cannot beat the best so far skipped).
std::vector<Scored> lattice(SmoothScore& score, const SegmentPoints& points, const AxisPlanes& ap,
                            const FitControls& c) {
  std::vector<Scored> out;
  double best = 0;
  for (double theta : start_angles(points, ap, c)) {
    const Eigen::Vector3d n = ap.normal(theta);
    if (c.reference_penalty >= 1.0 && angle_between(n, points.reference) >= c.reference_angle)
      continue;
    if (score.bound(n) <= best) continue;
    const double v = score.value(ap.chart(theta));
    if (!(v > 0)) continue;
    best = std::max(best, v);
    out.push_back({v, Eigen::Vector3d(std::cos(theta), std::sin(theta), 0)});
  }
  return out;
}

// The best angle at one supporting distance (start angles from the
// lattice, each refined); v is its score, or -1 where nothing scores.
Scored best_angle(const SegmentPoints& points, const AxisPlanes& ap, const PlaneContext& ctx,
                  const DegenerationGuard& guard, const FitControls& c) {
  const AxisLock lock{&guard, ap.a};
  SmoothScore score(points, ctx, c, &lock);
  const std::vector<Scored> starts =
      best_distinct(lattice(score, points, ap, c), kLatticeStarts, kFixedDistinct);
  Scored best{-1, Eigen::Vector3d::Zero()};
  for (const Scored& s : starts) {
    const Scored o = refine_angle(score, ap, std::atan2(s.n.y(), s.n.x()));
    if (o.v > best.v) best = o;
  }
  return best;
}

// The widening of the supporting distance made continuous: an optimum that
// supports little of the weight leans towards the next, wider search's
// angle, and the widest towards 0, the plane through the axis nearest the
// reference, so the angle never jumps between "found" and "not found". The
// outer face then continues the inner one as closely as the lock allows,
// and the repair (penetration_repair.h) clears any cut; turning it away from
// the body instead stood the seat's outer faces on end.
double leaning_angle(const SegmentPoints& points, const AxisPlanes& ap, const PlaneContext& ctx,
                     const DegenerationGuard& guard, FitControls c, int widening, double* score) {
  if (widening > kWidenings) return 0;
  const Scored best = best_angle(points, ap, ctx, guard, c);
  if (widening == 0) *score = best.v;
  const double share = best.v > 0 ? best.v / points.total_weight : 0;
  const double x = std::clamp((share - kLeanFrom) / (kLeanTo - kLeanFrom), 0.0, 1.0);
  const double lean = x * x * (3 - 2 * x);
  if (lean >= 1) return best.n.x();
  c.supporting_distance *= 2.0;
  const double wider = leaning_angle(points, ap, ctx, guard, c, widening + 1, score);
  return wider + lean * (best.n.x() - wider);
}

}  // namespace

PlaneFit smooth_fixed_fit(const SegmentPoints& points, const Eigen::Vector3d& a,
                          const Eigen::Vector3d& b, const PlaneContext& ctx,
                          const DegenerationGuard& guard, const FitControls& c) {
  AxisPlanes ap;
  ap.a = a;
  ap.mid = 0.5 * (a + b);
  ap.axis = (b - a).normalized();
  Eigen::Vector3d e1 = points.reference - ap.axis * points.reference.dot(ap.axis);
  if (e1.norm() < kZeroLength) e1 = ap.axis.unitOrthogonal();
  ap.e1 = e1.normalized();
  ap.e2 = ap.axis.cross(ap.e1);
  PlaneFit out;
  out.method = SEAT_FIT_FIXED_RANSAC;
  out.found = true;
  out.score = 0;
  const double theta = leaning_angle(points, ap, ctx, guard, c, 0, &out.score);
  out.plane.centre = ap.mid;
  out.plane.normal = ap.normal(theta);
  out.supported_weight = supported_weight(points, out.plane, c.supporting_distance);
  return out;
}

}  // namespace seat
