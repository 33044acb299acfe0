// evaluate_seat (issue 5, point 7; docs/metrics.md): checks that the stages
// handed over consistent data, then runs each metric on it.
#include "metrics/seat_metrics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "body/body_stats.h"
#include "body/mesh_geometry.h"
#include "core/error.h"
#include "geometry/body_proximity.h"
#include "geometry/seat_surface_query.h"
#include "grid/extra_faces.h"
#include "grid/grid_surface.h"
#include "grid/grid_validity.h"
#include "metrics/elastic_bed.h"
#include "metrics/seat_penetration.h"
#include "metrics/total_support.h"

namespace seat {
namespace {

// Body vertices farther than this from the seat neither touch the elastic
// bed nor (for an open grid) count as inside it: algorithms.md 6.3's band.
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

// The barycentric coordinates of p's projection onto triangle (a, b, c),
// clamped into it (its closest point's, near enough for spreading a force).
std::array<double, 3> barycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d00 = ab.dot(ab), d01 = ab.dot(ac), d11 = ac.dot(ac);
  const double d20 = ap.dot(ab), d21 = ap.dot(ac), det = d00 * d11 - d01 * d01;
  if (!(det > 0)) return {1.0, 0.0, 0.0};
  double v = std::clamp((d11 * d20 - d01 * d21) / det, 0.0, 1.0);
  double w = std::clamp((d00 * d21 - d01 * d20) / det, 0.0, 1.0);
  if (v + w > 1) {
    const double s = v + w;
    v /= s;
    w /= s;
  }
  return {1 - v - w, v, w};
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

// What the metrics read, checked and with the empty arrays filled in.
struct MetricInputs {
  std::vector<double> softness, area, stiffness;
  double weight = 0;
};

MetricInputs metric_inputs(const PosedBody& body, const ImportanceMap& map,
                           const MetricsSettings& settings) {
  const size_t n = body.positions.size();
  check_per_vertex(settings.softness.size(), n, "softness");
  check_per_vertex(map.importance.size(), n, "importance");
  check_per_vertex(map.force.size(), n, "force");
  check_per_vertex(map.vertex_area.size(), n, "vertex_area");
  check_per_vertex(map.vertex_stiffness.size(), n, "vertex_stiffness");
  MetricInputs in;
  in.softness = settings.softness.empty() ? std::vector<double>(n, 0.0) : settings.softness;
  in.area =
      map.vertex_area.empty() ? vertex_areas(body.positions, body.triangles) : map.vertex_area;
  in.stiffness = map.vertex_stiffness.empty() ? std::vector<double>(n, 0.0) : map.vertex_stiffness;
  // The map's M g; a map without one (built by hand) falls back to the
  // body's mass, so the shares stay meaningful.
  in.weight = map.summary.body_weight > 0 ? map.summary.body_weight : body.stats.mass_kg * kGravity;
  return in;
}

// The faces outside the grid (the initial model's armrests) are open
// sheets measured on their own; a vertex they support or cut counts once.
struct SheetMeasure {
  std::vector<uint8_t> supported, cut;
  PenetrationMeasure penetration;
};

SheetMeasure measure_sheets(const PosedBody& body, const ImportanceMap& map, const SeatGrid& owner,
                            const MetricInputs& in, const MetricsSettings& settings) {
  const size_t n = body.positions.size();
  SheetMeasure out;
  out.supported.assign(owner.detached.empty() ? 0 : n, 0);
  out.cut.assign(owner.detached.empty() ? 0 : n, 0);
  for (const DetachedArmrest& a : owner.detached) {
    const SeatGrid sheet = detached_sheet(owner, a);
    const SupportMeasure s =
        measure_total_support(body, map.importance, map.force, in.weight, sheet,
                              settings.supporting_distance, in.softness);
    for (size_t v = 0; v < n; ++v) out.supported[v] |= s.supported[v];
    const SeatSurface sheet_surface(grid_surface(sheet));
    const BodyProximity sheet_proximity(sheet_surface, body.positions, kBand, 0.0);
    const PenetrationMeasure p =
        measure_penetration(body.positions, in.softness, sheet_surface, sheet_proximity, &out.cut);
    out.penetration.penetrating_vertices += p.penetrating_vertices;
    out.penetration.penetration = std::max(out.penetration.penetration, p.penetration);
  }
  return out;
}

// The bed's pressure spread onto the seat: each loaded vertex's force goes to
// the corners of its closest seat triangle by barycentric weight, over the
// corners' areas (a third of each incident triangle's).
std::vector<double> seat_pressure(const SeatGrid& mesh, const BodyProximity& proximity,
                                  const std::vector<double>& pressure,
                                  const std::vector<double>& area,
                                  const std::vector<Eigen::Vector3d>& positions) {
  std::vector<double> force(mesh.vertices.size(), 0.0), corner_area(mesh.vertices.size(), 0.0);
  for (uint32_t r = 0; r < mesh.rows; ++r)
    for (uint32_t c = 0; c < mesh.cols; ++c) {
      const std::array<uint32_t, 4> q = mesh.quad(r, c);
      for (const std::array<uint32_t, 3>& t :
           {std::array<uint32_t, 3>{q[0], q[1], q[2]}, std::array<uint32_t, 3>{q[0], q[2], q[3]}}) {
        const double a = 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                   .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]])
                                   .norm();
        for (uint32_t k : t) corner_area[k] += a / 3;
      }
    }
  for (size_t v = 0; v < pressure.size(); ++v) {
    if (!(pressure[v] > 0) || !proximity.found(v)) continue;
    const uint32_t t = proximity.triangle(v), quad = t / 2;
    const std::array<uint32_t, 4> q = mesh.quad(quad / mesh.cols, quad % mesh.cols);
    const std::array<uint32_t, 3> tri = t % 2 == 0 ? std::array<uint32_t, 3>{q[0], q[1], q[2]}
                                                   : std::array<uint32_t, 3>{q[0], q[2], q[3]};
    const std::array<double, 3> b = barycentric(positions[v], mesh.vertices[tri[0]],
                                                mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
    for (int k = 0; k < 3; ++k) force[tri[k]] += b[k] * pressure[v] * area[v];
  }
  for (size_t k = 0; k < force.size(); ++k)
    force[k] = corner_area[k] > 0 ? force[k] / corner_area[k] : 0.0;
  return force;
}

void bed_into(const PosedBody& body, const MetricInputs& in, const SeatGrid& mesh,
              const SeatSurface& surface, const BodyProximity& proximity, SeatMetrics& m) {
  ElasticBedSettings bed_settings;
  bed_settings.band = kBand;
  ElasticBedResult bed =
      settle_on_elastic_bed(body.positions, in.stiffness, in.area, body.stats.centre_of_mass,
                            in.weight, surface, proximity, bed_settings);
  m.contact_iterations = bed.iterations;
  m.contact_load = bed.load;
  m.contact_weight_share = bed.weight_share;
  m.contact_area = bed.area;
  m.contact_mean_pressure = bed.mean_pressure;
  m.contact_peak_pressure = bed.peak_pressure;
  m.contact_sink = bed.sink;
  if (bed.pressure.size() == body.positions.size() && bed.load > 0) {
    for (size_t v = 0; v < bed.pressure.size(); ++v)
      m.load_share[load_group_of(body, v)] += bed.pressure[v] * in.area[v] / bed.load;
    m.seat_pressure = seat_pressure(mesh, proximity, bed.pressure, in.area, body.positions);
  }
  m.contact_pressure = std::move(bed.pressure);
}

// Everything but the validity: TS, penetration and the bed of `mesh`, and
// the sheets of `owner`'s faces outside the grid.
void measure_into(const PosedBody& body, const ImportanceMap& map, const SeatGrid& mesh,
                  const SeatGrid& owner, const MetricsSettings& settings, SeatMetrics& m) {
  const MetricInputs in = metric_inputs(body, map, settings);
  const bool detached = !owner.detached.empty();
  SheetMeasure sheets = measure_sheets(body, map, owner, in, settings);
  const SeatSurface surface(grid_surface(mesh));
  const BodyProximity proximity(surface, body.positions, kBand, kMotionMargin);
  // Zero-area triangles take no part in the distances, so the bounds would
  // not cover their faces.
  const std::vector<double>* bounds =
      surface.has_degenerate_triangles() || surface.empty() ? nullptr : &proximity.distances();
  SupportMeasure support = measure_total_support(body, map.importance, map.force, in.weight, mesh,
                                                 settings.supporting_distance, in.softness, bounds,
                                                 surface.empty() ? nullptr : &proximity.triangles(),
                                                 detached ? &sheets.supported : nullptr);
  m.supported_vertices = support.supported_vertices;
  m.supported = std::move(support.supported);
  m.total_support = support.total_support;
  m.total_importance = support.total_importance;
  m.supported_weight_share = support.supported_weight_share;
  m.supported_force_share = support.supported_force_share;
  std::vector<uint8_t> own_cut(body.positions.size(), 0);
  const PenetrationMeasure penetration =
      measure_penetration(body.positions, in.softness, surface, proximity, &own_cut);
  for (uint32_t v = 0; v < own_cut.size(); ++v)
    if (own_cut[v]) m.cut_vertices.push_back(v);
  // A vertex the sheets cut already counts once.
  uint64_t own = penetration.penetrating_vertices;
  if (detached)
    for (uint32_t v : m.cut_vertices) own -= sheets.cut[v] ? 1 : 0;
  m.penetrating_vertices = own + sheets.penetration.penetrating_vertices;
  m.penetration = std::max(penetration.penetration, sheets.penetration.penetration);
  m.face_cuts = cuts_by_face(proximity, in.softness, mesh.faces.size());
  bed_into(body, in, mesh, surface, proximity, m);
}

void validity_into(const GridValidity& validity, SeatMetrics& m) {
  m.validity = validity.validity;
  m.self_intersecting_faces = validity.self_intersecting_faces;
  m.non_convex_faces = validity.non_convex_faces;
  m.short_edges = validity.short_edges;
  m.min_edge_length = validity.min_edge_length;
  m.broken_faces = validity.broken_faces;
}

}  // namespace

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

SeatMetrics evaluate_seat(const PosedBody& body, const ImportanceMap& map, const SeatGrid& grid,
                          const MetricsSettings& settings) {
  check_grid(grid);
  SeatMetrics m;
  validity_into(check_grid_validity(grid, settings.min_edge_length), m);
  measure_into(body, map, grid, grid, settings, m);
  return m;
}

SeatMetrics evaluate_surface(const PosedBody& body, const ImportanceMap& map,
                             const SmoothSurface& surface, const SeatGrid& control,
                             const MetricsSettings& settings) {
  check_grid(surface.mesh);
  check_grid(control);
  SeatMetrics m;
  validity_into(check_surface_validity(surface.mesh, kSurfaceMinEdgeLength), m);
  measure_into(body, map, surface.mesh, control, settings, m);
  return m;
}

}  // namespace seat
