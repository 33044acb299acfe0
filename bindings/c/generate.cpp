// seat_generate and seat_result_*: gate the params, check the importance map
// belongs to the body, run the pipeline, keep the result; read-outs convert
// to the caller's axes and units.
#include <algorithm>
#include <cstring>
#include <memory>

#include "bindings/c/body_handle.h"
#include "bindings/c/context.h"
#include "bindings/c/copy_out.h"
#include "bindings/c/guard.h"
#include "bindings/c/importance_handle.h"
#include "bindings/c/result_handle.h"
#include "bindings/c/struct_gate.h"
#include "body/body_stats.h"
#include "fit/armrests.h"
#include "fit/fit_settings.h"
#include "grid/extra_faces.h"
#include "importance/importance_settings.h"
#include "optimize/optimize_params.h"
#include "pipeline/fallback_ladder.h"
#include "pipeline/generate_seat.h"
#include "subdivide/subdivide_params.h"

using namespace seat;

namespace {

// The map the caller gave, checked to be this body's, or nullptr for the
// pipeline's default one.
const ImportanceMap* host_map(const seat_body_t* body, const seat_importance_t* given) {
  if (given == nullptr) return nullptr;
  if (given->body_fingerprint != body_fingerprint(body->body)) {
    fail(SEAT_ERR_INVALID_ARGUMENT,
         "importance was computed on a different body (or another pose of it)");
  }
  return &given->map;
}

// One settings struct per stage, each checked against the body; the
// importance map's (its defaults) only when the pipeline computes the map.
SeatSettings seat_settings(const seat_generate_params_t& p, const PosedBody& body,
                           bool default_map) {
  SeatSettings s;
  s.fit = validate_generate_params(p, body);
  s.optimize = validate_optimize_params(p, body, s.fit.min_edge_length);
  s.metrics = metrics_settings_for(body, s.fit);
  s.subdivide = validate_subdivide_params(p, s.fit.supporting_distance, s.metrics.softness);
  if (default_map) {
    seat_importance_params_t ip;
    seat_importance_params_init(&ip);
    s.importance = validate_importance_params(ip, body);
  }
  return s;
}

seat_status_t copy_faces_out(const std::vector<GridFace>& faces, seat_face_t* dst,
                             uint64_t capacity, uint64_t* written) {
  const seat_status_t status = capi::copy_out_size(faces.size(), dst, capacity, written);
  if (status != SEAT_OK || dst == nullptr) return status;
  for (size_t i = 0; i < faces.size(); ++i) {
    dst[i].kind = faces[i].kind;
    dst[i].part = faces[i].part;
    dst[i].plane = faces[i].plane;
    dst[i].column = faces[i].column;
  }
  return SEAT_OK;
}

seat_status_t copy_grid_quads(const SeatGrid& g, uint32_t* dst, uint64_t capacity,
                              uint64_t* written) {
  const uint64_t needed = 4ull * g.rows * g.cols;
  const seat_status_t status = capi::copy_out_size(needed, dst, capacity, written);
  if (status != SEAT_OK || dst == nullptr) return status;
  for (uint32_t r = 0; r < g.rows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) {
      const std::array<uint32_t, 4> q = g.quad(r, c);
      std::memcpy(dst + 4ull * (r * g.cols + c), q.data(), sizeof q);
    }
  }
  return SEAT_OK;
}

seat_status_t copy_flags(const std::vector<uint8_t>& flags, uint8_t* dst, uint64_t capacity,
                         uint64_t* written) {
  const seat_status_t status = capi::copy_out_size(flags.size(), dst, capacity, written);
  if (status != SEAT_OK || dst == nullptr) return status;
  std::memcpy(dst, flags.data(), flags.size());
  return SEAT_OK;
}

void fill_metrics(const GeneratedSeat& g, seat_metrics_t& out) {
  const SeatMetrics& m = g.metrics;
  out.validity = m.validity;
  out.structure = g.grid.structure;
  out.rows = g.grid.fitted_rows;
  out.supported_vertices = m.supported_vertices;
  out.penetrating_vertices = m.penetrating_vertices;
  out.self_intersecting_faces = m.self_intersecting_faces;
  out.non_convex_faces = m.non_convex_faces;
  out.short_edges = m.short_edges;
  out.contact_iterations = m.contact_iterations;
  out.total_support = m.total_support;
  out.total_importance = m.total_importance;
  out.support_fraction = m.total_importance > 0 ? m.total_support / m.total_importance : 0.0;
  out.supported_weight_share = m.supported_weight_share;
  out.supported_force_share = m.supported_force_share;
  out.penetration_m = m.penetration;
  out.min_edge_length_m = m.min_edge_length;
  out.contact_load_n = m.contact_load;
  out.contact_weight_share = m.contact_weight_share;
  out.contact_area_m2 = m.contact_area;
  out.contact_mean_pressure_pa = m.contact_mean_pressure;
  out.contact_peak_pressure_pa = m.contact_peak_pressure;
  out.contact_sink_m = m.contact_sink;
  out.contact_held = m.contact_held ? 1 : 0;
  out.fit_seconds = g.fit_seconds;
  out.metrics_seconds = g.metrics_seconds;
  const OptimizeReport& o = g.optimize;
  out.optimize_status = o.status;
  out.optimize_iterations = o.iterations;
  out.visual_error_before = o.visual_error_before;
  out.visual_error_after = o.visual_error_after;
  out.total_support_before = o.total_support_before;
  out.supported_weight_share_before = o.supported_weight_share_before;
  out.optimize_kept_share = o.kept_share;
  out.edge_shortfall_m = o.violations.min_edge_shortfall;
  out.base_height_violation_m = o.violations.base_height_violation;
  out.base_lift_m = o.violations.base_lift;
  out.rectangle_deviation_m = o.violations.rectangle_deviation;
  out.order_violations = o.violations.order_violations;
  out.optimize_seconds = o.seconds;
  out.fit_step = g.fit_step;
  out.armrest_left = g.armrests[0];
  out.armrest_right = g.armrests[1];
  out.self_intersecting_triangle_pairs = m.self_intersecting_triangle_pairs;
  out.max_planarity = m.max_planarity;
  out.max_support_planarity = m.max_support_planarity;
  const SurfaceReport& w = g.smooth;
  out.surface_status = w.status;
  out.surface_iterations = w.iterations;
  out.surface_refits = w.refits;
  out.surface_distance_before_m = w.distance_before;
  out.surface_distance_after_m = w.distance_after;
  for (int k = 0; k < SEAT_LOAD_GROUP_COUNT; ++k) out.contact_load_share[k] = m.load_share[k];
  const SeatMetrics& c = w.control_metrics;
  out.control_total_support = c.total_support;
  out.control_supported_weight_share = c.supported_weight_share;
  out.control_penetration_m = c.penetration;
  out.control_penetrating_vertices = c.penetrating_vertices;
  out.control_validity = c.validity;
  out.control_self_intersecting_faces = c.self_intersecting_faces;
  out.control_contact_load_n = c.contact_load;
  out.control_contact_area_m2 = c.contact_area;
  out.control_contact_mean_pressure_pa = c.contact_mean_pressure;
  out.control_contact_peak_pressure_pa = c.contact_peak_pressure;
  out.control_contact_sink_m = c.contact_sink;
  for (int k = 0; k < SEAT_LOAD_GROUP_COUNT; ++k)
    out.control_contact_load_share[k] = c.load_share[k];
  out.surface_seconds = w.seconds;
  out.control_max_planarity = c.max_planarity;
  out.control_max_support_planarity = c.max_support_planarity;
  out.surface_first_validity = w.first_validity;
  out.surface_first_self_intersecting_triangle_pairs = w.first_triangle_pairs;
  out.surface_first_penetrating_vertices = w.first_penetrating_vertices;
  out.surface_first_penetration_m = w.first_penetration;
}

}  // namespace

extern "C" {

SEAT_API void seat_generate_params_init(seat_generate_params_t* params) {
  if (params == nullptr) return;
  std::memset(params, 0, sizeof *params);
  params->struct_size = sizeof *params;
  params->ransac_iterations = kDefaultRansacIterations;
  params->skin_threshold = kDefaultSkinThreshold;
  params->importance_threshold = kDefaultImportanceThreshold;
  params->reference_penalty = 1.0;
  params->angle_penalty = 1.0;
  params->reference_angle_deg = kDefaultReferenceAngleDeg;
  params->parent_angle_deg = kDefaultParentAngleDeg;
  params->inner_width_fraction = kDefaultInnerWidthFraction;
  params->back_row_share = kDefaultBackRowShare;
  params->smoothing_factor = kDefaultSmoothingFactor;
  params->data_factor = kDefaultDataFactor;
  params->laplacian_factor = 1.0;
  params->regular_angle_factor = 1.0;
  params->max_angle_factor = 1.0;
  params->vertex_distance_factor = 1.0;
  params->plane_distance_factor = 1.0;
  params->optimize_iterations = kDefaultOptimizeIterations;
  params->subdivision_levels = kDefaultSubdivisionLevels;
  params->fit_iterations = kDefaultFitIterations;
  params->fit_smoothing = kDefaultFitSmoothing;
  params->fit_point_weight = kDefaultPointWeight;
  params->fit_plane_weight = kDefaultPlaneWeight;
  params->fit_penetration_weight = kDefaultPenetrationWeight;
  params->fit_pull_weight = kDefaultPullWeight;
}

SEAT_API seat_status_t seat_generate(seat_context_t* ctx, const seat_body_t* body,
                                     const seat_importance_t* importance,
                                     const seat_generate_params_t* params, seat_result_t** out) {
  if (out != nullptr) *out = nullptr;
  return capi::guarded(ctx, [&] {
    if (out == nullptr) fail(SEAT_ERR_INVALID_ARGUMENT, "out is NULL");
    if (body == nullptr) fail(SEAT_ERR_INVALID_ARGUMENT, "body is NULL");
    seat_generate_params_t p;
    seat_generate_params_init(&p);
    if (params != nullptr) {
      p = capi::gate_struct(params, sizeof(uint32_t), "seat_generate_params_t");
      capi::check_reserved_zero(p.reserved, "seat_generate_params_t");
      if (p.reserved_0_5 != 0) {
        fail(SEAT_ERR_INVALID_ARGUMENT, "seat_generate_params_t.reserved_0_5 is not zero");
      }
    }
    SeatSettings settings = seat_settings(p, body->body, importance == nullptr);
    if (ctx != nullptr) {
      if (ctx->fit_cache == nullptr) ctx->fit_cache = std::make_unique<FitCache>();
      settings.subdivide.cache = ctx->fit_cache.get();
    }
    const ImportanceMap* given = host_map(body, importance);
    const Progress progress = capi::start_progress(ctx);
    auto made = std::make_unique<seat_result_t>();
    made->seat = generate_seat(body->body, given, settings, progress);
    made->frame = body->body.frame;
    made->extra = extra_faces(made->seat.grid);
    // A request that came after the metrics' last report still cancels
    // while the seat is not handed out (docs/cancel.md).
    progress.check();
    *out = made.release();
  });
}

SEAT_API void seat_result_destroy(seat_result_t* result) { delete result; }

SEAT_API seat_status_t seat_result_grid_dims(const seat_result_t* result, uint32_t* rows,
                                             uint32_t* cols) {
  if (result == nullptr || rows == nullptr || cols == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  *rows = result->seat.grid.rows;
  *cols = result->seat.grid.cols;
  return SEAT_OK;
}

SEAT_API seat_status_t seat_result_copy_vertices(const seat_result_t* result, double* dst,
                                                 uint64_t capacity, uint64_t* written) {
  if (result == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  return capi::copy_points(result->seat.grid.vertices, result->frame, dst, capacity, written);
}

SEAT_API seat_status_t seat_result_copy_quads(const seat_result_t* result, uint32_t* dst,
                                              uint64_t capacity, uint64_t* written) {
  if (result == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  return copy_grid_quads(result->seat.grid, dst, capacity, written);
}

SEAT_API seat_status_t seat_result_copy_faces(const seat_result_t* result, seat_face_t* dst,
                                              uint64_t capacity, uint64_t* written) {
  if (result == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  return copy_faces_out(result->seat.grid.faces, dst, capacity, written);
}

SEAT_API seat_status_t seat_result_copy_extra_vertices(const seat_result_t* result, double* dst,
                                                       uint64_t capacity, uint64_t* written) {
  if (result == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  return capi::copy_points(result->extra.vertices, result->frame, dst, capacity, written);
}

SEAT_API seat_status_t seat_result_copy_extra_quads(const seat_result_t* result, uint32_t* dst,
                                                    uint64_t capacity, uint64_t* written) {
  if (result == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  const std::vector<std::array<uint32_t, 4>>& quads = result->extra.quads;
  const seat_status_t status = capi::copy_out_size(4ull * quads.size(), dst, capacity, written);
  if (status != SEAT_OK || dst == nullptr) return status;
  for (size_t i = 0; i < quads.size(); ++i)
    std::memcpy(dst + 4 * i, quads[i].data(), sizeof quads[i]);
  return SEAT_OK;
}

SEAT_API seat_status_t seat_result_copy_extra_faces(const seat_result_t* result, seat_face_t* dst,
                                                    uint64_t capacity, uint64_t* written) {
  if (result == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  return copy_faces_out(result->extra.faces, dst, capacity, written);
}

SEAT_API seat_status_t seat_result_copy_planes(const seat_result_t* result, seat_plane_t* dst,
                                               uint64_t capacity, uint64_t* written) {
  if (result == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  const std::vector<FittedPlane>& planes = result->seat.grid.planes;
  const seat_status_t status = capi::copy_out_size(planes.size(), dst, capacity, written);
  if (status != SEAT_OK || dst == nullptr) return status;
  const Frame& f = result->frame;
  for (size_t i = 0; i < planes.size(); ++i) {
    const FittedPlane& p = planes[i];
    seat_plane_t out;
    std::memset(&out, 0, sizeof out);
    const Eigen::Vector3d c = f.point_out(p.centre), n = f.direction_out(p.normal);
    for (int k = 0; k < 3; ++k) {
      out.centre[k] = c[k];
      out.normal[k] = n[k];
    }
    out.part = p.part;
    out.column = p.column;
    out.method = p.method;
    out.supported_weight = p.supported_weight;
    dst[i] = out;
  }
  return SEAT_OK;
}

SEAT_API seat_status_t seat_result_surface_dims(const seat_result_t* result, uint32_t* rows,
                                                uint32_t* cols) {
  if (result == nullptr || rows == nullptr || cols == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  *rows = result->seat.surface.mesh.rows;
  *cols = result->seat.surface.mesh.cols;
  return SEAT_OK;
}

SEAT_API seat_status_t seat_result_copy_surface_vertices(const seat_result_t* result, double* dst,
                                                         uint64_t capacity, uint64_t* written) {
  if (result == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  const Frame& f = result->frame;
  return capi::copy_vectors(
      result->seat.surface.mesh.vertices, [&f](const Eigen::Vector3d& v) { return f.point_out(v); },
      dst, capacity, written);
}

SEAT_API seat_status_t seat_result_copy_surface_normals(const seat_result_t* result, double* dst,
                                                        uint64_t capacity, uint64_t* written) {
  if (result == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  const Frame& f = result->frame;
  return capi::copy_vectors(
      result->seat.surface.normals, [&f](const Eigen::Vector3d& n) { return f.direction_out(n); },
      dst, capacity, written);
}

SEAT_API seat_status_t seat_result_copy_surface_quads(const seat_result_t* result, uint32_t* dst,
                                                      uint64_t capacity, uint64_t* written) {
  if (result == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  return copy_grid_quads(result->seat.surface.mesh, dst, capacity, written);
}

SEAT_API seat_status_t seat_result_copy_surface_control_faces(const seat_result_t* result,
                                                              uint32_t* dst, uint64_t capacity,
                                                              uint64_t* written) {
  if (result == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  const std::vector<uint32_t>& faces = result->seat.surface.control_face;
  const seat_status_t status = capi::copy_out_size(faces.size(), dst, capacity, written);
  if (status != SEAT_OK || dst == nullptr) return status;
  std::memcpy(dst, faces.data(), faces.size() * sizeof(uint32_t));
  return SEAT_OK;
}

SEAT_API seat_status_t seat_result_copy_surface_locked(const seat_result_t* result, uint8_t* dst,
                                                       uint64_t capacity, uint64_t* written) {
  if (result == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  return copy_flags(result->seat.surface.locked, dst, capacity, written);
}

SEAT_API seat_status_t seat_result_copy_locked(const seat_result_t* result, uint8_t* dst,
                                               uint64_t capacity, uint64_t* written) {
  if (result == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  return copy_flags(result->seat.grid_locked, dst, capacity, written);
}

SEAT_API seat_status_t seat_result_copy_surface_pressure(const seat_result_t* result, double* dst,
                                                         uint64_t capacity, uint64_t* written) {
  if (result == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  return capi::copy_scalars(result->seat.metrics.surface_contact_pressure, dst, capacity, written);
}

SEAT_API seat_status_t seat_result_copy_body_contact_pressure(const seat_result_t* result,
                                                              double* dst, uint64_t capacity,
                                                              uint64_t* written) {
  if (result == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  return capi::copy_scalars(result->seat.metrics.contact_pressure, dst, capacity, written);
}

SEAT_API seat_status_t seat_result_copy_seat_contact_pressure(const seat_result_t* result,
                                                              double* dst, uint64_t capacity,
                                                              uint64_t* written) {
  if (result == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  const std::vector<double>& grid = result->seat.metrics.grid_contact_pressure;
  const size_t extra = result->extra.vertices.size();
  const seat_status_t status = capi::copy_out_size(grid.size() + extra, dst, capacity, written);
  if (status != SEAT_OK || dst == nullptr) return status;
  std::memcpy(dst, grid.data(), grid.size() * sizeof(double));
  std::fill(dst + grid.size(), dst + grid.size() + extra, 0.0);  // the bed rests on the grid
  return SEAT_OK;
}

SEAT_API seat_status_t seat_result_metrics(const seat_result_t* result, seat_metrics_t* metrics) {
  if (result == nullptr || metrics == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  const uint32_t size = metrics->struct_size;
  constexpr uint32_t min_size = offsetof(seat_metrics_t, total_support);
  if (!capi::output_struct_size_ok(size, min_size)) return SEAT_ERR_INVALID_ARGUMENT;
  seat_metrics_t out;
  std::memset(&out, 0, sizeof out);
  out.struct_size = size;
  fill_metrics(result->seat, out);
  capi::copy_struct_out(out, size, metrics);
  return SEAT_OK;
}

SEAT_API const char* seat_fit_step_name(int32_t step) { return fit_step_name(step); }

SEAT_API const char* seat_armrest_reason_name(int32_t reason) {
  return armrest_reason_name(reason);
}

}  // extern "C"
