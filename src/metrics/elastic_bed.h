// The Winkler elastic bed (Winkler 1867; docs/metrics.md, "Elastic
// bed"): the rigid body settles onto the seat as onto springs of its parts'
// stiffness, and the springs' pressure is the contact pressure a real
// (compliant) seat of this shape would put on the body.
//
//   d_i  signed distance of vertex i to the seat (positive on the body side)
//   m_i  the support direction into the body: the closest face's unit
//        normal, or the distance's gradient where the closest point is on an
//        edge or corner
//   a_i  [m_i ; r_i x m_i], r_i = x_i - centre of mass
//   xi   (t, theta), a small rigid motion of the body
//   delta_i = -d_i - a_i . xi,  p_i = k_i max(0, delta_i)
//   U(xi) = sum 1/2 k_i A_i max(0, delta_i)^2 - M g . t   (convex)
//
// Stationarity of U is exactly force and torque balance. Each pass minimises
// U by damped Newton; between passes the body is moved by the motion found
// and d_i, m_i are measured again (the distances are only linearised).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/progress.h"
#include "geometry/body_proximity.h"
#include "geometry/seat_surface_query.h"

namespace seat {

struct ElasticBedSettings {
  double band = 0.1;  // metres: the first pass's springs (<= the proximity's radius)
  // Later passes start from a pose the first pass found and move the body
  // by millimetres; only vertices that may lie inside the seat or this close
  // to it there are measured again.
  double later_band = 0.01;
  double default_stiffness = 2.5e5;     // N/m^3, where a vertex has none
  uint32_t passes = 3;                  // linearisations (re-measured distances)
  uint32_t max_newton_iterations = 50;  // per pass
  double max_translation = 0.2;         // metres: beyond, the body is not held
  double max_rotation = 0.5;            // radians: likewise
  // Coulomb's coefficient between the seat's cover and the body: the body
  // sticks where it sits while friction within it holds it there; 0 lets it
  // slide (docs/metrics.md, "Friction").
  double friction = 0.5;
  // Re-measure the springs at the final pose and report the imbalance there
  // (one more distance pass; for docs/metrics.md's figures, not the ABI).
  bool measure_final_residual = false;
};

// A body vertex the last pass found loaded, and where it presses on the
// seat: its closest seat point, on that triangle of the surface.
struct BedContact {
  uint32_t vertex = 0;
  uint32_t triangle = 0;  // SeatSurface's numbering
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double pressure = 0;  // Pa, > 0
  double area = 0;      // m^2, the vertex's
};

struct ElasticBedResult {
  uint32_t iterations = 0;  // Newton iterations over all passes
  uint32_t passes = 0;
  bool held = false;      // the last pass reached force and torque balance
  bool ran_away = false;  // stopped at max_translation / max_rotation
  // Friction could not hold the body where it sat: it slid against
  // friction at its limit, or (held false) off it, frictionless.
  bool slid = false;
  // Friction's horizontal force over the vertical load (sticking, or at the
  // limit); off friction, what sticking would have needed.
  double friction_share = 0;
  uint64_t springs = 0;                                   // springs the last pass measured
  double load = 0;                                        // N, sum of p_i A_i
  double weight_share = 0;                                // vertical part of the seat's force / M g
  double area = 0;                                        // m^2, sum of A_i where p_i > 0
  double mean_pressure = 0;                               // Pa
  double peak_pressure = 0;                               // Pa
  double sink = 0;                                        // m, the centre of mass's descent
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // of the centre of mass
  double rotation = 0;                                    // radians, total
  // Imbalance of the last linearisation at its minimiser: |F - M g up| (N)
  // and |torque about the centre of mass| (N m).
  double force_residual = 0, torque_residual = 0;
  // The same with the springs re-measured at the final pose (only with
  // measure_final_residual; otherwise 0).
  double final_force_residual = 0, final_torque_residual = 0;
  // The loaded springs of the last linearisation at its minimiser (what the
  // load, area and pressures above sum), by ascending vertex.
  std::vector<BedContact> contacts;
};

// stiffness and area: per vertex (stiffness <= 0 takes the default; a vertex
// of zero area carries nothing). weight: M g, newtons. proximity: of these
// positions to this surface, with a radius of at least settings.band.
ElasticBedResult settle_on_elastic_bed(const std::vector<Eigen::Vector3d>& positions,
                                       const std::vector<double>& stiffness,
                                       const std::vector<double>& area,
                                       const Eigen::Vector3d& centre_of_mass, double weight,
                                       const SeatSurface& surface, const BodyProximity& proximity,
                                       const ElasticBedSettings& settings,
                                       const Progress& progress);

}  // namespace seat
