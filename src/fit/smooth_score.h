// The smooth version of eq. 4.9's score over a plane's normal, with its
// gradient and Hessian in two tangent angles (docs/template.md, "Smooth
// search"): what plane_refinement.cpp searches and refines.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "fit/plane_fitting.h"

namespace seat {

// A value and its gradient and Hessian in two tangent angles.
struct Local {
  double v = 0;
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  Eigen::Matrix2d h = Eigen::Matrix2d::Zero();
};

// Where the score is evaluated: the normal, two tangent directions it turns
// towards, and the point the plane passes through before its shift.
struct Chart {
  Eigen::Vector3d n, t1, t2, through;
  Eigen::Vector3d at(double a, double b) const { return (n + a * t1 + b * t2).normalized(); }
};

// The chart at a normal with any tangent basis (the score's optimum does not
// depend on it).
Chart chart_at(const Eigen::Vector3d& n, const Eigen::Vector3d& through);

// A plane held on a fixed axis (the outer columns) cannot be shifted clear of
// the body: its score fades to 0 as a collision vertex sinks past its
// softness (over a tenth of the supporting distance) and as eq. 4.11's
// cosine falls below 0 (over 0.1), instead of rejecting the plane outright.
struct AxisLock {
  const DegenerationGuard* guard = nullptr;
  Eigen::Vector3d v1 = Eigen::Vector3d::Zero();  // the locked vertex eq. 4.11 turns about
};

class SmoothScore {
 public:
  // Without a lock the plane is moved along its normal onto the collision
  // vertices (eq. 4.5); with one it passes through the chart's point.
  SmoothScore(const SegmentPoints& points, const PlaneContext& context, const FitControls& controls,
              const AxisLock* lock = nullptr);

  // S = F G, F the smooth supported weight, G the penalty factors, with its
  // derivatives; false where G rejects the plane.
  bool evaluate(const Chart& chart, Local& s);
  // S alone (no derivatives); negative where rejected.
  double value(const Chart& chart);
  // The largest S a plane of this normal may reach: every weight supported.
  double bound(const Eigen::Vector3d& n) const;
  // The exact shift of eq. 4.5 along n: the least collision margin (0 without).
  double hard_shift(const Eigen::Vector3d& n, const Eigen::Vector3d& through) const;

 private:
  void soft_shift(const Chart& chart, Local& m, bool derivatives);
  Local clearance(const Chart& chart, bool derivatives) const;
  Local support(const Chart& chart, const Local& shift, bool derivatives) const;
  bool factors(const Chart& chart, const Local& shift, Local& g) const;
  double factor(const Chart& chart, const Local& shift, double a, double b) const;

  const SegmentPoints& p_;
  const PlaneContext& ctx_;
  const FitControls& c_;
  const AxisLock* lock_;
  bool shift_;
  double ramp_, low_ramp_, tau_, sink_;
  std::vector<double> margin_;
};

}  // namespace seat
