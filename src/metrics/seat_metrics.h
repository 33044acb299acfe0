// Metrics of a fitted seat (thesis 7.1.1; docs/metrics.md):
// total support, supported share of the body weight, penetration beyond the
// softness, the elastic-bed contact pressure and the grid's validity.
// Internal frame and SI units.
#pragma once

#include <cstdint>
#include <vector>

#include "body/posed_body.h"
#include "core/progress.h"
#include "geometry/body_proximity.h"
#include "grid/seat_grid.h"
#include "importance/importance_map.h"

namespace seat {

struct MetricsSettings {
  double supporting_distance = 0.02;  // t^u, metres
  std::vector<double> softness;       // t^s per body vertex, metres
  double min_edge_length = 0.01;      // metres
};

struct SeatMetrics {
  uint32_t validity = 0;  // SEAT_INVALID_* bits
  uint32_t self_intersecting_faces = 0;
  uint32_t non_convex_faces = 0;
  uint32_t short_edges = 0;
  double min_edge_length = 0;                     // the shortest edge, metres
  uint32_t self_intersecting_triangle_pairs = 0;  // over both splits of every quad
  double max_planarity = 0;                 // the least planar quad (grid/triangulated_validity.h)
  double max_support_planarity = 0;         // ... of the supporting faces
  std::vector<uint8_t> intersecting_faces;  // per face: 1 when it intersects another

  uint64_t supported_vertices = 0;
  std::vector<uint8_t> supported;  // per body vertex: 1 when TS counts it
  double total_support = 0;        // TS
  double total_importance = 0;
  double supported_weight_share = 0;  // sum of F_z at supported vertices / M g
  double supported_force_share = 0;   // sum of |F| at supported vertices / sum |F|

  uint64_t penetrating_vertices = 0;  // inside the seat deeper than their softness
  double penetration = 0;             // the deepest, beyond the softness, metres
  FaceCuts face_cuts;                 // where: per face, within the band (for the repair)

  uint32_t contact_iterations = 0;
  double contact_load = 0;           // N, the force the seat carries
  double contact_weight_share = 0;   // its vertical part / M g
  double contact_area = 0;           // m^2
  double contact_mean_pressure = 0;  // Pa
  double contact_peak_pressure = 0;  // Pa
  double contact_sink = 0;           // m, the body's settling into the springs
  bool contact_held = false;         // the bed balanced the body without it running away
  // docs/metrics.md, "Contact pressure per vertex": Pa per body vertex, and
  // splatted onto the grid's vertices (the bed rests the body on the grid).
  std::vector<double> contact_pressure;
  std::vector<double> grid_contact_pressure;
};

// progress: cancel points in the passes over the body (docs/cancel.md).
SeatMetrics evaluate_seat(const PosedBody& body, const ImportanceMap& map, const SeatGrid& grid,
                          const MetricsSettings& settings, const Progress& progress);

}  // namespace seat
