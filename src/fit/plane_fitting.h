// Fitting one template plane to its body vertices (thesis 4.2.2-4.2.3,
// 4.3.2, Algorithm 6.12): importance-weighted PCA with the collision shift
// (eq. 4.4, 4.5), RANSAC over importance-weighted vertex triples scored by
// the supported weight (4.6) with the reference-vector (4.7), parent-angle
// (4.8) and horizontal-intersection (4.10) penalties combined as in 4.9, and
// the fixed RANSAC of the outer columns that turns a plane about two locked
// vertices and evaluates every candidate, with the degeneration test (4.11).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/progress.h"
#include "core/random.h"
#include "fit/plane_geometry.h"

namespace seat {

// A segment's vertices, copied out contiguously for the inner loops.
struct SegmentPoints {
  std::vector<Eigen::Vector3d> relevant;   // V^R (eq. 4.1)
  std::vector<double> weight;              // w^r of each relevant vertex
  std::vector<double> relevant_softness;   // t^s of each relevant vertex
  std::vector<Eigen::Vector3d> collision;  // V^C (eq. 4.2)
  std::vector<double> collision_softness;
  Eigen::Vector3d reference = Eigen::Vector3d::UnitZ();  // eq. 4.3, towards the body
  double total_weight = 0;
};

struct FitControls {
  uint32_t iterations = 300;
  double supporting_distance = 0.02;
  double reference_penalty = 1.0;              // lambda^r
  double angle_penalty = 1.0;                  // lambda^a
  double reference_angle = 0.785398163397448;  // eq. 4.7's pi/4
  double parent_angle = 0.523598775598299;     // eq. 4.8's pi/6 and 4.10's m^alpha
  const Progress* progress = nullptr;          // a cancel point per scored candidate
};

// What a plane is penalised against (any may be absent).
struct PlaneContext {
  bool has_parent = false;  // eq. 4.8 / 4.10 and the "between the centres" test
  Plane parent;
  bool has_side = false;  // eq. 4.10 instead of 4.8
  Eigen::Vector3d side = Eigen::Vector3d::UnitY();
};

struct PlaneFit {
  Plane plane;
  double supported_weight = 0;  // w_P, eq. 4.6
  double score = -1;            // w_P^p, eq. 4.9
  int32_t method = 0;           // SEAT_FIT_*
  bool found = false;
};

// Eq. 4.4 with the normal oriented along the segment's reference and shifted
// by eq. 4.5.
PlaneFit fit_plane_pca(const SegmentPoints& points, const FitControls& controls);

// A part with too little importance to fit to: the plane with the given
// normal through the relevant vertices' centroid, shifted by eq. 4.5 so it
// touches the part (docs/template.md: PCA fails on limbs, thesis 4.2.2).
PlaneFit fit_plane_along(const SegmentPoints& points, const Eigen::Vector3d& normal,
                         const FitControls& controls);

// Algorithm 6.12, its best sample locally optimised, then a deterministic
// search of the same score over the normal that wins ties (docs/template.md,
// "Normal search"). Falls back to the PCA plane when nothing is accepted.
PlaneFit fit_plane_ransac(const SegmentPoints& points, const PlaneContext& context,
                          const FitControls& controls, Random& random);

// The degeneration test of eq. 4.11 needs the previous segment's geometry.
struct DegenerationGuard {
  bool active = false;
  Eigen::Vector3d v0;  // the previous segment's locked vertex next to v1
  Eigen::Vector3d d0;  // that segment's row line direction at v0 (outwards)
  Eigen::Vector3d previous_normal;
  Plane previous;       // the plane the candidate meets along its lower edge
  double width = 0.13;  // the border width
};

// Planes through the locked vertices a, b and each relevant vertex in turn
// (every candidate, no sampling). Candidates that push a collision vertex
// deeper than its softness or fail eq. 4.11 are rejected; with none left the
// supporting distance widens (x2, up to 3 times), and then the plane through
// a and b nearest the reference is returned.
PlaneFit fit_plane_fixed(const SegmentPoints& points, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b, const PlaneContext& context,
                         const DegenerationGuard& guard, const FitControls& controls);

// Eq. 4.11 for a candidate through the locked vertex v1 as a cosine: the
// angle between the segment joining the two rows' outer ends (over the border
// width) and the one joining their locked vertices; the test holds where it
// is >= 0 (1 without a guard).
double degeneration_cosine(const Plane& candidate, const Eigen::Vector3d& v1,
                           const DegenerationGuard& guard);

// Eq. 4.7's factor, and eq. 4.8 / 4.10's with the "between the centres"
// rejection (negative for a rejected plane). `rounding` (rad) rounds each
// angle's kink at 0 for the smooth refinement (plane_refinement.h); 0 is the
// thesis's factor.
double reference_factor(const Eigen::Vector3d& normal, const Eigen::Vector3d& reference,
                        const FitControls& controls, double rounding = 0.0);
double parent_factor(const Plane& plane, const PlaneContext& context, const FitControls& controls,
                     double rounding = 0.0);

// Eq. 4.5: moves the plane along its normal until the deepest collision
// vertex sits exactly at its softness.
void shift_out_of_collision(const SegmentPoints& points, Plane& plane);

// Eq. 4.6 over the relevant vertices.
double supported_weight(const SegmentPoints& points, const Plane& plane,
                        double supporting_distance);

}  // namespace seat
