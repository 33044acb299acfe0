// Metrics of a fitted seat (thesis 7.1.1; docs/metrics.md):
// total support, supported share of the body weight, penetration beyond the
// softness, the elastic-bed contact pressure and the grid's validity.
// Internal frame and SI units.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "body/posed_body.h"
#include "core/progress.h"
#include "geometry/body_proximity.h"
#include "grid/grid_validity.h"
#include "grid/seat_grid.h"
#include "grid/smooth_surface.h"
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

  // The surface's quads that intersect, fold, turn non-convex or have a
  // short edge (evaluate_surface only): where a refit must change it.
  std::vector<uint32_t> broken_faces;

  uint64_t penetrating_vertices = 0;   // inside the seat deeper than their softness
  std::vector<uint32_t> cut_vertices;  // which (the seat's own surface), ascending
  double penetration = 0;              // the deepest, beyond the softness, metres
  FaceCuts face_cuts;                  // where: per face, within the band (for the repair)

  uint32_t contact_iterations = 0;
  double contact_load = 0;           // N, the force the seat carries
  double contact_weight_share = 0;   // its vertical part / M g
  double contact_area = 0;           // m^2
  double contact_mean_pressure = 0;  // Pa
  double contact_peak_pressure = 0;  // Pa
  double contact_sink = 0;           // m, the body's settling into the springs
  bool contact_held = false;         // the bed balanced the body without it running away
  // The bed's load by body part (SEAT_LOAD_*), shares of contact_load: a
  // vertex counts to the part of its largest skinning weight.
  std::array<double, SEAT_LOAD_GROUP_COUNT> load_share{};
  // docs/metrics.md, "Contact pressure per vertex": Pa per body vertex;
  // splatted onto the vertices of the mesh measured (the smooth surface's in
  // evaluate_surface, else the grid's); and onto the control grid's.
  std::vector<double> contact_pressure;
  std::vector<double> surface_contact_pressure;
  std::vector<double> grid_contact_pressure;
};

// The seat grid, with its validity as seat.h defines it and its faces
// outside the grid. progress:
// cancel points in the passes over the body (docs/cancel.md).
// validity (optional): the grid's, checked at settings.min_edge_length
// already (the optimisation checks the grid it hands back).
SeatMetrics evaluate_seat(const PosedBody& body, const ImportanceMap& map, const SeatGrid& grid,
                          const MetricsSettings& settings, const Progress& progress,
                          const GridValidity* validity = nullptr);

// The smooth surface (docs/subdivide.md), measured by the same code as the
// grid, with the surface's stricter validity; control: the control mesh,
// whose faces outside the grid (the initial model's armrests) are measured
// with it.
// A surface's triangles and the body's proximity to them (the metrics'
// costliest set-up): what guard_surface measured a candidate on, kept for
// evaluate_surface of the same surface.
struct SurfaceScene {
  SurfaceScene(const SeatGrid& mesh, const PosedBody& body, const Progress& progress);
  SurfaceScene(const SurfaceScene&) = delete;
  SurfaceScene& operator=(const SurfaceScene&) = delete;
  const SeatSurface surface;
  const BodyProximity proximity;  // refers to surface
};

// guarded (optional): guard_surface's metrics of this same surface, whose
// validity is taken instead of tested again; scene (optional): the scene it
// measured them on, reused.
SeatMetrics evaluate_surface(const PosedBody& body, const ImportanceMap& map,
                             const SmoothSurface& surface, const SeatGrid& control,
                             const MetricsSettings& settings, const Progress& progress,
                             const SeatMetrics* guarded = nullptr,
                             const SurfaceScene* scene = nullptr);

// What the weighted fitting's guard asks of a candidate surface
// (docs/subdivide.md, "Never a broken surface"): evaluate_surface's
// validity and penetration (with cut_vertices and broken_faces), by the
// same code, and nothing else (no support, no elastic bed).
// keep (optional): receives the scene it measured on.
SeatMetrics guard_surface(const PosedBody& body, const ImportanceMap& map,
                          const SmoothSurface& surface, const SeatGrid& control,
                          const MetricsSettings& settings, const Progress& progress,
                          std::unique_ptr<SurfaceScene>* keep = nullptr);

// SEAT_LOAD_* of body vertex v's largest skinning weight.
int32_t load_group_of(const PosedBody& body, size_t v);

}  // namespace seat
