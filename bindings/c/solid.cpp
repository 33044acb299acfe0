// seat_solid_*: gate the params, build the solid from the result (the core's
// src/solid/), read it out in the caller's axes and units.
#include <cstring>
#include <memory>

#include "bindings/c/copy_out.h"
#include "bindings/c/guard.h"
#include "bindings/c/result_handle.h"
#include "bindings/c/struct_gate.h"
#include "solid/seat_solid.h"
#include "solid/solid_params.h"

using namespace seat;

struct seat_solid {
  SeatSolid solid;
  Frame frame;
};

namespace {

// What the solid thickens: the smooth surface where the weighted fitting
// handed one out (docs/subdivide.md), else the grid and its faces outside it.
const seat::SeatGrid& solid_source(const seat_result_t* result) {
  const uint32_t st = result->seat.smooth.status;
  const bool smooth =
      st == SEAT_SURFACE_FITTED || st == SEAT_SURFACE_REFITTED || st == SEAT_SURFACE_LIMIT;
  return smooth ? result->seat.surface.mesh : result->seat.grid;
}

}  // namespace

extern "C" {

SEAT_API void seat_solid_params_init(seat_solid_params_t* params) {
  if (params == nullptr) return;
  std::memset(params, 0, sizeof *params);
  params->struct_size = sizeof *params;
}

SEAT_API seat_status_t seat_solid_create(seat_context_t* ctx, const seat_result_t* result,
                                         const seat_solid_params_t* params, seat_solid_t** out) {
  if (out != nullptr) *out = nullptr;
  return capi::guarded(ctx, [&] {
    if (out == nullptr) fail(SEAT_ERR_INVALID_ARGUMENT, "out is NULL");
    if (result == nullptr) fail(SEAT_ERR_INVALID_ARGUMENT, "result is NULL");
    const seat_solid_params_t p =
        capi::params_or_defaults(params, seat_solid_params_init,
                                 offsetof(seat_solid_params_t, reserved), "seat_solid_params_t");
    capi::check_flags_zero(p.flags, "seat_solid_params_t");
    capi::check_reserved_zero(p.reserved, "seat_solid_params_t");
    const double thickness = validate_solid_params(p, result->frame);
    auto made = std::make_unique<seat_solid_t>();
    made->solid = make_seat_solid(solid_source(result), thickness, result->frame.units_per_metre());
    made->frame = result->frame;
    *out = made.release();
  });
}

SEAT_API void seat_solid_destroy(seat_solid_t* solid) { delete solid; }

SEAT_API seat_status_t seat_solid_max_thickness(seat_context_t* ctx, const seat_result_t* result,
                                                double* thickness) {
  if (thickness != nullptr) *thickness = 0;
  return capi::guarded(ctx, [&] {
    if (result == nullptr) fail(SEAT_ERR_INVALID_ARGUMENT, "result is NULL");
    if (thickness == nullptr) fail(SEAT_ERR_INVALID_ARGUMENT, "thickness is NULL");
    const double u = result->frame.units_per_metre();
    *thickness = largest_solid_thickness(solid_source(result), u) * u;
  });
}

SEAT_API seat_status_t seat_solid_stats(const seat_solid_t* solid, seat_solid_stats_t* stats) {
  if (solid == nullptr || stats == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  const uint32_t size = stats->struct_size;
  if (size < offsetof(seat_solid_stats_t, bbox_min)) return SEAT_ERR_INVALID_ARGUMENT;
  const SeatSolid& s = solid->solid;
  const Frame& f = solid->frame;
  const double u = f.units_per_metre();
  seat_solid_stats_t out;
  std::memset(&out, 0, sizeof out);
  out.struct_size = size;
  out.faces_left_out = s.faces_left_out;
  out.vertex_count = s.mesh.vertices.size();
  out.triangle_count = s.mesh.triangles.size();
  out.thickness = s.thickness * u;
  out.volume = s.volume * u * u * u;
  // A negated axis swaps the box's min and max (as seat_body_stats).
  const Eigen::Vector3d a = f.point_out(s.box.lo), c = f.point_out(s.box.hi);
  capi::put3(out.bbox_min, a.cwiseMin(c));
  capi::put3(out.bbox_max, a.cwiseMax(c));
  capi::copy_struct_out(out, size, stats);
  return SEAT_OK;
}

SEAT_API seat_status_t seat_solid_copy_vertices(const seat_solid_t* solid, double* dst,
                                                uint64_t capacity, uint64_t* written) {
  if (solid == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  return capi::copy_points(solid->solid.mesh.vertices, solid->frame, dst, capacity, written);
}

SEAT_API seat_status_t seat_solid_copy_triangles(const seat_solid_t* solid, uint32_t* dst,
                                                 uint64_t capacity, uint64_t* written) {
  if (solid == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  return capi::copy_triples(solid->solid.mesh.triangles, dst, capacity, written);
}

}  // extern "C"
