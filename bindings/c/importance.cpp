// seat_importance_*: gate the params, hand them with the body to the
// importance stage, keep the map; read-outs convert forces to caller axes.
#include <cstring>
#include <memory>

#include "bindings/c/body_handle.h"
#include "bindings/c/copy_out.h"
#include "bindings/c/guard.h"
#include "bindings/c/importance_handle.h"
#include "bindings/c/struct_gate.h"
#include "body/body_stats.h"
#include "importance/importance_map.h"

using namespace seat;

namespace {

constexpr uint32_t kKnownFlags = SEAT_IMPORTANCE_FRICTIONLESS | SEAT_IMPORTANCE_FLOOR |
                                 SEAT_IMPORTANCE_FRONT_SUPPORT | SEAT_IMPORTANCE_THROUGH_BODY;

void fill_summary(const ImportanceSummary& s, uint64_t vertices, seat_importance_summary_t& out) {
  out.iterations = s.iterations;
  out.vertex_count = vertices;
  out.candidate_vertices = s.candidate_vertices;
  out.loaded_vertices = s.loaded_vertices;
  out.peak_vertex = s.peak_vertex;
  out.peak_role = s.peak_role;
  out.body_weight_n = s.body_weight;
  out.force_residual_n = s.force_residual;
  out.torque_residual_nm = s.torque_residual;
  out.total_normal_force_n = s.total_normal_force;
  out.loaded_area_m2 = s.loaded_area;
  out.mean_pressure_pa = s.mean_pressure;
  out.peak_pressure_pa = s.peak_pressure;
  out.friction_share = s.friction_share;
  for (int r = 0; r < SEAT_ROLE_COUNT; ++r) {
    out.load_per_role_n[r] = s.load_per_role[r];
    out.vertical_load_per_role_n[r] = s.vertical_load_per_role[r];
  }
}

}  // namespace

extern "C" {

SEAT_API void seat_importance_params_init(seat_importance_params_t* params) {
  if (params == nullptr) return;
  std::memset(params, 0, sizeof *params);
  params->struct_size = sizeof *params;
  params->supported_roles = SEAT_IMPORTANCE_DEFAULT_ROLES;
  params->friction_edges = kDefaultFrictionEdges;
  params->friction_mu = kDefaultFrictionMu;
  params->support_cone_deg = kDefaultSupportConeDeg;
  params->max_iterations = kDefaultMaxIterations;
  for (int r = 0; r < SEAT_ROLE_COUNT; ++r) params->role_stiffness[r] = kDefaultStiffness;
}

SEAT_API seat_status_t seat_importance_compute(seat_context_t* ctx, const seat_body_t* body,
                                               const seat_importance_params_t* params,
                                               seat_importance_t** out) {
  if (out != nullptr) *out = nullptr;
  return capi::guarded(ctx, [&] {
    if (out == nullptr) fail(SEAT_ERR_INVALID_ARGUMENT, "out is NULL");
    if (body == nullptr) fail(SEAT_ERR_INVALID_ARGUMENT, "body is NULL");
    seat_importance_params_t p;
    seat_importance_params_init(&p);
    if (params != nullptr) {
      p = capi::gate_struct(params, sizeof(uint32_t), "seat_importance_params_t");
      if (p.flags & ~kKnownFlags) {
        fail(SEAT_ERR_INVALID_ARGUMENT,
             "seat_importance_params_t.flags 0x%x has bits this version does not know", p.flags);
      }
      if (p.reserved0 != 0) {
        fail(SEAT_ERR_INVALID_ARGUMENT, "seat_importance_params_t.reserved0 is not zero");
      }
      capi::check_reserved_zero(p.reserved, "seat_importance_params_t");
    }
    const ImportanceSettings settings = validate_importance_params(p, body->body);
    const Progress progress = capi::start_progress(ctx);
    progress.report(SEAT_STAGE_IMPORTANCE, 0.0);
    auto made = std::make_unique<seat_importance_t>();
    made->map = compute_importance_map(body->body, settings, progress);
    progress.report(SEAT_STAGE_IMPORTANCE, 1.0);
    made->frame = body->body.frame;
    made->body_fingerprint = body_fingerprint(body->body);
    *out = made.release();
  });
}

SEAT_API void seat_importance_destroy(seat_importance_t* map) { delete map; }

SEAT_API seat_status_t seat_importance_summary(const seat_importance_t* map,
                                               seat_importance_summary_t* summary) {
  if (map == nullptr || summary == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  const uint32_t size = summary->struct_size;
  constexpr uint32_t min_size = offsetof(seat_importance_summary_t, friction_share);
  if (!capi::output_struct_size_ok(size, min_size)) return SEAT_ERR_INVALID_ARGUMENT;
  seat_importance_summary_t out;
  std::memset(&out, 0, sizeof out);
  out.struct_size = size;
  fill_summary(map->map.summary, map->map.pressure.size(), out);
  capi::copy_struct_out(out, size, summary);
  return SEAT_OK;
}

SEAT_API seat_status_t seat_importance_copy_pressure(const seat_importance_t* map, double* dst,
                                                     uint64_t capacity, uint64_t* written) {
  if (map == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  return capi::copy_scalars(map->map.pressure, dst, capacity, written);
}

SEAT_API seat_status_t seat_importance_copy_importance(const seat_importance_t* map, double* dst,
                                                       uint64_t capacity, uint64_t* written) {
  if (map == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  return capi::copy_scalars(map->map.importance, dst, capacity, written);
}

SEAT_API seat_status_t seat_importance_copy_forces(const seat_importance_t* map, double* dst,
                                                   uint64_t capacity, uint64_t* written) {
  if (map == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  const Frame& f = map->frame;
  return capi::copy_vectors(
      map->map.force, [&](const Eigen::Vector3d& v) { return f.direction_out(v); }, dst, capacity,
      written);
}

}  // extern "C"
