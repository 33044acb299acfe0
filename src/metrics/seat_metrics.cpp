// evaluate_seat (thesis 7.1.1; docs/metrics.md): checks that the stages
// handed over consistent data, then runs each metric on it.
#include "metrics/seat_metrics.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "body/body_stats.h"
#include "body/mesh_geometry.h"
#include "core/checked_fill.h"
#include "core/error.h"
#include "geometry/body_proximity.h"
#include "geometry/seat_surface_query.h"
#include "grid/extra_faces.h"
#include "grid/grid_surface.h"
#include "grid/grid_validity.h"
#include "metrics/contact_pressure.h"
#include "metrics/elastic_bed.h"
#include "metrics/seat_penetration.h"
#include "metrics/total_support.h"

namespace seat {
namespace {

// Body vertices farther than this from the seat neither touch the elastic
// bed nor (for an open grid) count as inside it (docs/metrics.md, "Elastic
// bed").
constexpr double kBand = 0.1;
// The bed's later passes find distances through the proximity's cell lists
// while the body has moved less than this from where it started.
constexpr double kMotionMargin = 0.02;

// The fit and the importance stage are ours, so a mismatch is a library bug,
// not bad input. An empty per-vertex array is allowed and means "not known".
void check_per_vertex(size_t size, size_t vertices, const char* name) {
  if (size != 0 && size != vertices)
    fail(SEAT_ERR_INTERNAL, "evaluate_seat: %s has %zu entries for %zu body vertices", name, size,
         vertices);
}

void check_grid(const SeatGrid& grid) {
  const uint64_t vertices = (uint64_t{grid.rows} + 1) * (uint64_t{grid.cols} + 1);
  if (grid.vertices.size() != vertices || grid.faces.size() != uint64_t{grid.rows} * grid.cols)
    fail(SEAT_ERR_INTERNAL, "evaluate_seat: a %u x %u grid with %zu vertices and %zu faces",
         grid.rows, grid.cols, grid.vertices.size(), grid.faces.size());
  for (size_t v = 0; v < grid.vertices.size(); ++v)
    if (!grid.vertices[v].allFinite())
      fail(SEAT_ERR_INTERNAL, "evaluate_seat: seat grid vertex %zu is not finite", v);
  for (size_t i = 0; i < grid.detached.size(); ++i) {
    const DetachedArmrest& a = grid.detached[i];
    bool ok = a.plane >= 0 && static_cast<size_t>(a.plane) < grid.planes.size();
    for (uint32_t v : a.seat_edge) ok = ok && v < grid.vertices.size();
    for (const Eigen::Vector3d& c : a.corners) ok = ok && c.allFinite();
    if (!ok) fail(SEAT_ERR_INTERNAL, "evaluate_seat: detached armrest %zu is malformed", i);
  }
}

void check_vertex_inputs(const PosedBody& body, const ImportanceMap& map,
                         const MetricsSettings& settings) {
  const size_t n = body.positions.size();
  check_per_vertex(settings.softness.size(), n, "softness");
  check_per_vertex(map.importance.size(), n, "importance");
  check_per_vertex(map.force.size(), n, "force");
  check_per_vertex(map.vertex_area.size(), n, "vertex_area");
  check_per_vertex(map.vertex_stiffness.size(), n, "vertex_stiffness");
}

// Per-vertex inputs with their defaults filled in: an empty array means "not
// known". The inputs themselves, not copies: fresh memory costs cancel
// latency (docs/cancel.md); only a missing array gets its own.
struct VertexInputs {
  VertexInputs(const PosedBody& body, const ImportanceMap& map, const MetricsSettings& settings,
               const Progress& progress)
      : zero(settings.softness.empty() || map.vertex_stiffness.empty()
                 ? filled_checked(body.positions.size(), 0.0, progress)
                 : std::vector<double>()),
        own_area(map.vertex_area.empty() ? vertex_areas(body.positions, body.triangles, progress)
                                         : std::vector<double>()),
        softness(settings.softness.empty() ? zero : settings.softness),
        area(map.vertex_area.empty() ? own_area : map.vertex_area),
        stiffness(map.vertex_stiffness.empty() ? zero : map.vertex_stiffness),
        // The map's M g; a map without one (built by hand) falls back to
        // the body's mass, so the shares stay meaningful.
        weight(map.summary.body_weight > 0 ? map.summary.body_weight
                                           : body.stats.mass_kg * kGravity) {}
  VertexInputs(const VertexInputs&) = delete;
  VertexInputs& operator=(const VertexInputs&) = delete;

  const std::vector<double> zero, own_area;  // storage for the defaults
  const std::vector<double>& softness;
  const std::vector<double>& area;
  const std::vector<double>& stiffness;
  const double weight;  // M g, newtons
};

void record_validity(const GridValidity& validity, SeatMetrics& m) {
  m.validity = validity.validity;
  m.self_intersecting_faces = validity.self_intersecting_faces;
  m.non_convex_faces = validity.non_convex_faces;
  m.short_edges = validity.short_edges;
  m.min_edge_length = validity.min_edge_length;
  m.self_intersecting_triangle_pairs = validity.self_intersecting_triangle_pairs;
  m.max_planarity = validity.max_planarity;
  m.max_support_planarity = validity.max_support_planarity;
  m.intersecting_faces = validity.intersecting;
  m.broken_faces = validity.broken_faces;
}

// The faces outside the grid (the initial model's armrests) are open sheets
// measured on their own; a vertex they support or cut counts once.
struct SheetMeasures {
  std::vector<uint8_t> supported, cut;  // per body vertex; empty without sheets
  PenetrationMeasure penetration;
};

SheetMeasures measure_sheets(const PosedBody& body, const ImportanceMap& map, const SeatGrid& grid,
                             const VertexInputs& in, double supporting_distance,
                             const Progress& progress) {
  SheetMeasures out;
  if (grid.detached.empty()) return out;
  const size_t n = body.positions.size();
  out.supported.assign(n, 0);
  out.cut.assign(n, 0);
  for (const DetachedArmrest& a : grid.detached) {
    const SeatGrid sheet = detached_sheet(grid, a);
    const SupportMeasure s =
        measure_total_support(body, map.importance, map.force, in.weight, sheet,
                              supporting_distance, in.softness, progress);
    for (size_t v = 0; v < n; ++v) out.supported[v] |= s.supported[v];
    const SeatSurface sheet_surface(grid_surface(sheet));
    const BodyProximity sheet_proximity(sheet_surface, body.positions, kBand, 0.0, progress);
    const PenetrationMeasure p = measure_penetration(body.positions, in.softness, sheet_surface,
                                                     sheet_proximity, progress, &out.cut);
    out.penetration.penetrating_vertices += p.penetrating_vertices;
    out.penetration.penetration = std::max(out.penetration.penetration, p.penetration);
  }
  return out;
}

void record_support(SupportMeasure support, SeatMetrics& m) {
  m.supported_vertices = support.supported_vertices;
  m.supported = std::move(support.supported);
  m.total_support = support.total_support;
  m.total_importance = support.total_importance;
  m.supported_weight_share = support.supported_weight_share;
  m.supported_force_share = support.supported_force_share;
}

// Each contact moved from the measured surface onto the control grid: the
// control face a surface quad lies on, the closer of its two triangles.
std::vector<BedContact> onto_control(const std::vector<BedContact>& contacts,
                                     const SmoothSurface& surface, const SeatSurface& control) {
  std::vector<BedContact> out = contacts;
  for (BedContact& c : out) {
    const uint32_t face = surface.control_face[c.triangle / 2];
    const SurfaceHit a = control.closest_on(c.point, 2 * face);
    const SurfaceHit b = control.closest_on(c.point, 2 * face + 1);
    const SurfaceHit& hit = b.squared_distance < a.squared_distance ? b : a;
    c.triangle = hit.triangle;
    c.point = hit.point;
  }
  return out;
}

void record_contact(const PosedBody& body, const ElasticBedResult& bed, const Progress& progress,
                    SeatMetrics& m) {
  m.contact_iterations = bed.iterations;
  m.contact_load = bed.load;
  m.contact_weight_share = bed.weight_share;
  m.contact_area = bed.area;
  m.contact_mean_pressure = bed.mean_pressure;
  m.contact_peak_pressure = bed.peak_pressure;
  m.contact_sink = bed.sink;
  m.contact_held = bed.held && !bed.ran_away;
  if (bed.load > 0)
    for (const BedContact& c : bed.contacts)
      m.load_share[load_group_of(body, c.vertex)] += c.pressure * c.area / bed.load;
  m.contact_pressure = body_contact_pressure(bed.contacts, body.positions.size(), progress);
}

// The penetration into `mesh` and into the sheets: each cut vertex once.
void record_penetration(const PosedBody& body, const VertexInputs& in, const SeatGrid& mesh,
                        const SeatSurface& surface, const BodyProximity& proximity,
                        const SheetMeasures& sheets, bool detached, const Progress& progress,
                        SeatMetrics& m) {
  std::vector<uint8_t> own_cut(body.positions.size(), 0);
  const PenetrationMeasure penetration =
      measure_penetration(body.positions, in.softness, surface, proximity, progress, &own_cut);
  for (uint32_t v = 0; v < own_cut.size(); ++v)
    if (own_cut[v]) m.cut_vertices.push_back(v);
  uint64_t own = penetration.penetrating_vertices;  // a vertex the sheets cut counts once
  if (detached)
    for (uint32_t v : m.cut_vertices) own -= sheets.cut[v] ? 1 : 0;
  m.penetrating_vertices = own + sheets.penetration.penetrating_vertices;
  m.penetration = std::max(penetration.penetration, sheets.penetration.penetration);
  m.face_cuts = cuts_by_face(proximity, in.softness, mesh.faces.size());
}

// TS, penetration and, unless only_cuts, the bed of `mesh`, and the sheets
// of `owner`'s faces outside the grid; the bed's contacts for the pressures.
// scene: mesh's, or null to build it here.
std::vector<BedContact> measure_into(const PosedBody& body, const ImportanceMap& map,
                                     const SeatGrid& mesh, const SeatGrid& owner,
                                     const MetricsSettings& settings, const Progress& progress,
                                     bool only_cuts, const SurfaceScene& scene, SeatMetrics& m) {
  const VertexInputs in(body, map, settings, progress);
  SheetMeasures sheets =
      measure_sheets(body, map, owner, in, settings.supporting_distance, progress);
  const bool detached = !owner.detached.empty();
  const SeatSurface& surface = scene.surface;
  const BodyProximity& proximity = scene.proximity;
  record_penetration(body, in, mesh, surface, proximity, sheets, detached, progress, m);
  if (only_cuts) return {};
  // Zero-area triangles take no part in the distances, so the bounds would
  // not cover their faces.
  SupportHints hints;
  hints.distance_lower_bound =
      surface.has_degenerate_triangles() || surface.empty() ? nullptr : &proximity.distances();
  hints.closest_triangle = surface.empty() ? nullptr : &proximity.triangles();
  hints.supported_elsewhere = detached ? &sheets.supported : nullptr;
  record_support(measure_total_support(body, map.importance, map.force, in.weight, mesh,
                                       settings.supporting_distance, in.softness, progress, hints),
                 m);
  ElasticBedSettings bed_settings;
  bed_settings.band = kBand;
  ElasticBedResult bed =
      settle_on_elastic_bed(body.positions, in.stiffness, in.area, body.stats.centre_of_mass,
                            in.weight, surface, proximity, bed_settings, progress);
  record_contact(body, bed, progress, m);
  m.surface_contact_pressure =
      splat_contact_pressure(bed.contacts, surface, mesh.vertices.size(), progress);
  return std::move(bed.contacts);
}

void check_surface_inputs(const PosedBody& body, const ImportanceMap& map,
                          const SmoothSurface& surface, const SeatGrid& control,
                          const MetricsSettings& settings) {
  check_grid(surface.mesh);
  check_grid(control);
  check_vertex_inputs(body, map, settings);
  if (surface.control_face.size() != surface.mesh.faces.size())
    fail(SEAT_ERR_INTERNAL, "evaluate_surface: %zu control faces for %zu faces",
         surface.control_face.size(), surface.mesh.faces.size());
}

// The validity fields of the guard's metrics of the same surface.
void copy_validity(const SeatMetrics& from, SeatMetrics& m) {
  m.validity = from.validity;
  m.self_intersecting_faces = from.self_intersecting_faces;
  m.non_convex_faces = from.non_convex_faces;
  m.short_edges = from.short_edges;
  m.min_edge_length = from.min_edge_length;
  m.self_intersecting_triangle_pairs = from.self_intersecting_triangle_pairs;
  m.max_planarity = from.max_planarity;
  m.max_support_planarity = from.max_support_planarity;
  m.intersecting_faces = from.intersecting_faces;
  m.broken_faces = from.broken_faces;
}

}  // namespace

SurfaceScene::SurfaceScene(const SeatGrid& mesh, const PosedBody& body, const Progress& progress)
    : surface(grid_surface(mesh)),
      proximity(surface, body.positions, kBand, kMotionMargin, progress) {}

int32_t load_group_of(const PosedBody& body, size_t v) {
  switch (dominant_role(body, v)) {
    case SEAT_ROLE_PELVIS:
    case SEAT_ROLE_THIGH_L:
    case SEAT_ROLE_THIGH_R:
      return SEAT_LOAD_SEAT_PAN;
    case SEAT_ROLE_SPINE_LOWER:
    case SEAT_ROLE_SPINE_MIDDLE:
    case SEAT_ROLE_SPINE_UPPER:
    case SEAT_ROLE_CLAVICLE_L:
    case SEAT_ROLE_CLAVICLE_R:
      return SEAT_LOAD_BACK;
    case SEAT_ROLE_FOOT_L:
    case SEAT_ROLE_FOOT_R:
    case SEAT_ROLE_TOES_L:
    case SEAT_ROLE_TOES_R:
      return SEAT_LOAD_FEET;
    case SEAT_ROLE_SHIN_L:
    case SEAT_ROLE_SHIN_R:
      return SEAT_LOAD_SHINS;
    case SEAT_ROLE_UPPER_ARM_L:
    case SEAT_ROLE_UPPER_ARM_R:
    case SEAT_ROLE_FOREARM_L:
    case SEAT_ROLE_FOREARM_R:
      return SEAT_LOAD_ARMS;
    default:
      return SEAT_LOAD_OTHER;
  }
}

// The metrics in the order of docs/metrics.md: validity, total support and
// the share of body weight, penetration, the elastic bed.
SeatMetrics evaluate_seat(const PosedBody& body, const ImportanceMap& map, const SeatGrid& grid,
                          const MetricsSettings& settings, const Progress& progress,
                          const GridValidity* validity) {
  check_grid(grid);
  check_vertex_inputs(body, map, settings);
  SeatMetrics m;
  record_validity(validity != nullptr
                      ? *validity
                      : check_grid_validity(grid, settings.min_edge_length, &progress),
                  m);
  const SurfaceScene scene(grid, body, progress);
  measure_into(body, map, grid, grid, settings, progress, false, scene, m);
  m.grid_contact_pressure = m.surface_contact_pressure;
  return m;
}

SeatMetrics evaluate_surface(const PosedBody& body, const ImportanceMap& map,
                             const SmoothSurface& surface, const SeatGrid& control,
                             const MetricsSettings& settings, const Progress& progress,
                             const SeatMetrics* guarded, const SurfaceScene* scene) {
  check_surface_inputs(body, map, surface, control, settings);
  SeatMetrics m;
  if (guarded != nullptr) {
    copy_validity(*guarded, m);
  } else {
    record_validity(check_surface_validity(surface.mesh, kSurfaceMinEdgeLength, &progress), m);
  }
  std::unique_ptr<SurfaceScene> own;
  if (scene == nullptr) own = std::make_unique<SurfaceScene>(surface.mesh, body, progress);
  const std::vector<BedContact> contacts = measure_into(body, map, surface.mesh, control, settings,
                                                        progress, false, scene ? *scene : *own, m);
  const SeatSurface on_control(grid_surface(control));
  m.grid_contact_pressure = splat_contact_pressure(onto_control(contacts, surface, on_control),
                                                   on_control, control.vertices.size(), progress);
  return m;
}

SeatMetrics guard_surface(const PosedBody& body, const ImportanceMap& map,
                          const SmoothSurface& surface, const SeatGrid& control,
                          const MetricsSettings& settings, const Progress& progress,
                          std::unique_ptr<SurfaceScene>* keep) {
  check_surface_inputs(body, map, surface, control, settings);
  SeatMetrics m;
  record_validity(check_surface_validity(surface.mesh, kSurfaceMinEdgeLength, &progress), m);
  auto scene = std::make_unique<SurfaceScene>(surface.mesh, body, progress);
  measure_into(body, map, surface.mesh, control, settings, progress, true, *scene, m);
  if (keep != nullptr) *keep = std::move(scene);
  return m;
}

}  // namespace seat
