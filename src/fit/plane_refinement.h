// The smooth search and refinement of a fitted plane (docs/template.md,
// "Smooth search"; docs/stability.md). A winner-take-all choice among
// sampled or listed planes jumps when the body changes by a hair: another
// sample wins, another candidate is listed. Here the choices only pick a
// basin; the plane is the basin's optimum of a smooth version of the same
// score (eq. 4.9), found by Newton's method to convergence, so it is a
// continuous function of the body whichever sample led there:
//   - eq. 4.6's band [-t^s, t^u] gets smooth edges (a C2 step over a fifth of
//     the supporting distance each side of each edge);
//   - eq. 4.5's shift takes a soft minimum of the collision margins
//     (log-sum-exp over a twentieth of the supporting distance) while the
//     normal is sought, and the exact minimum once it is found;
//   - the angles of eq. 4.7 and 4.8/4.10 are rounded at 0 over half a degree,
//     and the "between the centres" rejection fades over a tenth of the span.
// Basins are compared by their optimum's score, so a plane flips only where
// two optima score the same: a genuine decision.
#pragma once

#include <Eigen/Core>

#include "fit/plane_fitting.h"

namespace seat {

// The free plane (RANSAC's segments): the smooth score on a grid over the
// reference cone, the best distinct grid normals and `sampled` (the best
// sample or the PCA plane) each refined, the best optimum kept. Keeps the
// winner's method (SEAT_FIT_RANSAC for the grid's); score is the smooth one,
// supported_weight eq. 4.6's.
PlaneFit smooth_free_fit(const SegmentPoints& points, const PlaneContext& context,
                         const FitControls& controls, const PlaneFit& sampled);

// The plane turning about the axis through a and b (the fixed RANSAC of the
// outer columns): the smooth score on a lattice of angles, the best refined
// where no collision vertex lies deeper than its softness and eq. 4.11 holds
// (the optimum may lie on that boundary, found by bisection). found is false
// when no angle scores at all (the caller widens or falls back).
PlaneFit smooth_fixed_fit(const SegmentPoints& points, const Eigen::Vector3d& a,
                          const Eigen::Vector3d& b, const PlaneContext& context,
                          const DegenerationGuard& guard, const FitControls& controls);

}  // namespace seat
