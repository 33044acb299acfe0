// Eq. 4.5-4.10 with smooth edges (docs/template.md, "Smooth search"): a C2 band, a log-sum-exp
// shift, rounded penalty angles; analytic derivatives of the support, central differences of the
// O(1) penalty factors.
#include "fit/smooth_score.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/numeric.h"

namespace seat {
namespace {

// The band's edges are smooth over this share of the supporting distance on
// each side, and the shift's soft minimum has this temperature (same share).
constexpr double kRampShare = 0.2;
constexpr double kLowRampShare = 0.05;
constexpr double kSoftShare = 0.05;
// Margins further than this many temperatures above the minimum weigh nothing
// (e^-36 = 2e-16 of the nearest).
constexpr double kSoftCutoff = 36.0;
// A plane on a fixed axis fades out as a collision vertex sinks this share of
// the supporting distance past its softness, and as eq. 4.11's cosine falls
// this far below 0 (AxisLock).
constexpr double kSinkShare = 0.1;
constexpr double kDegenerationFade = 0.1;
// The penalties' angles are rounded at 0 over this (rad).
constexpr double kAngleRounding = radians(0.5);
// Finite-difference steps of the penalty factors (rad): far below their
// rounding of half a degree, so the gradient is good to about 1e-9 of itself
// and a Newton step stays an ascent down to the last digits.
constexpr double kGradientStep = 1e-7;
constexpr double kHessianStep = 1e-5;

// The C2 step 0 -> 1 over u in [-1, 1] (the quintic smoothstep) and its
// first two derivatives in u.
struct Step {
  double v = 0, d = 0, dd = 0;
};
Step smooth_step(double u) {
  Step s;
  if (u <= -1) return s;
  if (u >= 1) {
    s.v = 1;
    return s;
  }
  const double x = 0.5 * (u + 1);
  s.v = x * x * x * (x * (6 * x - 15) + 10);
  s.d = 0.5 * 30 * x * x * (x - 1) * (x - 1);
  s.dd = 0.25 * 60 * x * (x - 1) * (2 * x - 1);
  return s;
}

}  // namespace

Chart chart_at(const Eigen::Vector3d& n, const Eigen::Vector3d& through) {
  Chart c;
  c.n = n;
  c.t1 = n.unitOrthogonal();
  c.t2 = n.cross(c.t1);
  c.through = through;
  return c;
}

SmoothScore::SmoothScore(const SegmentPoints& points, const PlaneContext& ctx, const FitControls& c,
                         const AxisLock* lock)
    : p_(points), ctx_(ctx), c_(c), lock_(lock), shift_(!lock && !points.collision.empty()) {
  ramp_ = kRampShare * c.supporting_distance;
  low_ramp_ = kLowRampShare * c.supporting_distance;
  tau_ = kSoftShare * c.supporting_distance;
  sink_ = kSinkShare * c.supporting_distance;
  margin_.resize(points.collision.size());
}

namespace {

// The product rule for a b with their derivatives.
Local product(const Local& a, const Local& b) {
  Local s;
  s.v = a.v * b.v;
  s.g = b.v * a.g + a.v * b.g;
  s.h = b.v * a.h + a.g * b.g.transpose() + b.g * a.g.transpose() + a.v * b.h;
  return s;
}

}  // namespace

bool SmoothScore::evaluate(const Chart& chart, Local& s) {
  check_cancel(c_.progress);  // each evaluation is a pass over the segment's vertices
  Local shift;
  if (shift_) soft_shift(chart, shift, true);
  Local g;
  if (!factors(chart, shift, g)) return false;
  s = product(support(chart, shift, true), g);
  if (lock_) s = product(s, clearance(chart, true));
  return true;
}

double SmoothScore::value(const Chart& chart) {
  check_cancel(c_.progress);
  Local shift;
  if (shift_) soft_shift(chart, shift, false);
  const double g = factor(chart, shift, 0, 0);
  if (g < 0) return -1;
  const double clear = lock_ ? clearance(chart, false).v : 1.0;
  return clear > 0 ? g * clear * support(chart, shift, false).v : 0.0;
}

// C = prod_j c(margin_j), c = 1 at a margin >= 0 falling to 0 at -sink (C2):
// through log C = sum log c, whose derivatives add up over the few vertices
// in the fade.
Local SmoothScore::clearance(const Chart& chart, bool derivatives) const {
  Local log_c, c;
  const double inv = 2.0 / sink_;
  for (size_t j = 0; j < p_.collision.size(); ++j) {
    const Eigen::Vector3d y = p_.collision[j] - chart.through;
    const double m = y.dot(chart.n) + p_.collision_softness[j] - sink_;
    if (m >= 0) continue;
    if (m <= -sink_) return c;  // sunk through: nothing
    const Step k = smooth_step((m + sink_) * inv - 1);
    log_c.v += std::log(k.v);
    if (!derivatives) continue;
    const double d1 = k.d * inv / k.v, d2 = k.dd * inv * inv / k.v - d1 * d1;
    const Eigen::Vector2d dm(y.dot(chart.t1), y.dot(chart.t2));
    log_c.g += d1 * dm;
    log_c.h += d2 * dm * dm.transpose() - d1 * y.dot(chart.n) * Eigen::Matrix2d::Identity();
  }
  c.v = std::exp(log_c.v);
  c.g = c.v * log_c.g;
  c.h = c.v * (log_c.h + log_c.g * log_c.g.transpose());
  return c;
}

double SmoothScore::bound(const Eigen::Vector3d& n) const {
  return p_.total_weight * reference_factor(n, p_.reference, c_, kAngleRounding);
}

double SmoothScore::hard_shift(const Eigen::Vector3d& n, const Eigen::Vector3d& through) const {
  if (p_.collision.empty()) return 0;
  double lowest = std::numeric_limits<double>::infinity();
  for (size_t j = 0; j < p_.collision.size(); ++j)
    lowest = std::min(lowest, (p_.collision[j] - through).dot(n) + p_.collision_softness[j]);
  return lowest;
}

// m = -tau log sum exp(-margin_j / tau): its gradient is the softmax mean of
// the margins' gradients, its Hessian their mean Hessian less their
// covariance over tau.
void SmoothScore::soft_shift(const Chart& chart, Local& m, bool derivatives) {
  double lowest = std::numeric_limits<double>::infinity();
  for (size_t j = 0; j < p_.collision.size(); ++j) {
    margin_[j] = (p_.collision[j] - chart.through).dot(chart.n) + p_.collision_softness[j];
    lowest = std::min(lowest, margin_[j]);
  }
  double sum = 0, height = 0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (size_t j = 0; j < p_.collision.size(); ++j) {
    const double above = margin_[j] - lowest;
    if (above > kSoftCutoff * tau_) continue;
    const double w = std::exp(-above / tau_);
    sum += w;
    if (!derivatives) continue;
    const Eigen::Vector3d y = p_.collision[j] - chart.through;
    const Eigen::Vector2d g(y.dot(chart.t1), y.dot(chart.t2));
    mean += w * g;
    second += w * g * g.transpose();
    height += w * y.dot(chart.n);
  }
  m.v = lowest - tau_ * std::log(sum);
  if (!derivatives) return;
  mean /= sum;
  m.g = mean;
  // d2 (y . n) = -(y . n) I in both angles (the normal stays unit)
  m.h = -(height / sum) * Eigen::Matrix2d::Identity() -
        (second / sum - mean * mean.transpose()) / tau_;
}

// F = sum w_i k(r_i), r_i = (x_i - through) . n - m: the band [-t^s_i, t^u]
// with smooth edges. The lower edge lies wholly inside the band: a vertex
// sunk past its softness is a cut and earns nothing, as in eq. 4.6.
Local SmoothScore::support(const Chart& chart, const Local& m, bool derivatives) const {
  Local f;
  Eigen::Vector2d along = Eigen::Vector2d::Zero();
  double slope = 0, bend = 0;
  const double hi = c_.supporting_distance, inv = 1.0 / ramp_, inv_lo = 1.0 / low_ramp_;
  for (size_t i = 0; i < p_.relevant.size(); ++i) {
    const Eigen::Vector3d y = p_.relevant[i] - chart.through;
    const double height = y.dot(chart.n);
    const double r = height - m.v;
    const double lo = -p_.relevant_softness[i];
    if (r <= lo || r >= hi + ramp_) continue;
    const Step a = smooth_step((r - lo) * inv_lo - 1), b = smooth_step((hi - r) * inv);
    const double w = p_.weight[i];
    f.v += w * a.v * b.v;
    if (!derivatives) continue;
    const double k1 = a.d * inv_lo * b.v - a.v * b.d * inv;
    const double k2 =
        a.dd * inv_lo * inv_lo * b.v - 2 * a.d * inv_lo * b.d * inv + a.v * b.dd * inv * inv;
    const Eigen::Vector2d dr = Eigen::Vector2d(y.dot(chart.t1), y.dot(chart.t2)) - m.g;
    along += w * k1 * dr;
    slope += w * k1;
    bend += w * k1 * height;
    f.h += w * k2 * dr * dr.transpose();
  }
  f.g = along;
  f.h += -bend * Eigen::Matrix2d::Identity() - slope * m.h;
  return f;
}

// The penalty factors of the plane turned by (a, b), its shift from the
// quadratic model of m; negative where rejected.
double SmoothScore::factor(const Chart& chart, const Local& m, double a, double b) const {
  Plane plane;
  plane.normal = chart.at(a, b);
  const Eigen::Vector2d ab(a, b);
  const double shift = m.v + m.g.dot(ab) + 0.5 * ab.dot(m.h * ab);
  plane.centre = chart.through + plane.normal * shift;
  const double parent = parent_factor(plane, ctx_, c_, kAngleRounding);
  if (parent < 0) return -1;
  double degeneration = 1.0;
  if (lock_ != nullptr && lock_->guard != nullptr) {
    const double x = 1.0 + degeneration_cosine(plane, lock_->v1, *lock_->guard) / kDegenerationFade;
    degeneration = smooth_step(2.0 * std::clamp(x, 0.0, 1.0) - 1.0).v;
    if (!(degeneration > 0)) return -1;
  }
  return degeneration * parent * reference_factor(plane.normal, p_.reference, c_, kAngleRounding);
}

// Central differences: the factors cost O(1), the support O(n). Beside a
// rejection they are taken as flat.
bool SmoothScore::factors(const Chart& chart, const Local& m, Local& g) const {
  g.v = factor(chart, m, 0, 0);
  if (g.v < 0) return false;
  const double e = kHessianStep, s = kGradientStep;
  double v[3][3], d[4];
  bool rejected = false;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      v[i][j] = i == 1 && j == 1 ? g.v : factor(chart, m, (i - 1) * e, (j - 1) * e);
      rejected |= v[i][j] < 0;
    }
  }
  const double offsets[4][2] = {{-s, 0}, {s, 0}, {0, -s}, {0, s}};
  for (int k = 0; k < 4; ++k) {
    d[k] = factor(chart, m, offsets[k][0], offsets[k][1]);
    rejected |= d[k] < 0;
  }
  if (rejected) return true;
  g.g = Eigen::Vector2d(d[1] - d[0], d[3] - d[2]) / (2 * s);
  g.h(0, 0) = (v[2][1] - 2 * v[1][1] + v[0][1]) / (e * e);
  g.h(1, 1) = (v[1][2] - 2 * v[1][1] + v[1][0]) / (e * e);
  g.h(0, 1) = g.h(1, 0) = (v[2][2] - v[2][0] - v[0][2] + v[0][0]) / (4 * e * e);
  return true;
}

}  // namespace seat
