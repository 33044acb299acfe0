// seat_body_*: gate the desc, hand it to the validation module, keep the
// result; read-outs convert back to the caller's units and axes.
#include <algorithm>
#include <cstring>
#include <memory>

#include "bindings/c/body_handle.h"
#include "bindings/c/copy_out.h"
#include "bindings/c/guard.h"
#include "bindings/c/struct_gate.h"
#include "body/validate_body.h"

using namespace seat;

namespace {

BodyInput to_input(const seat_body_desc_t& d) {
  BodyInput in;
  in.positions = make_view("positions", d.positions);
  in.normals = make_view("normals", d.normals);
  in.triangles = make_view("triangles", d.triangles);
  in.skin_weights = make_view("skin_weights", d.skin_weights);
  in.skin_joints = make_view("skin_joints", d.skin_joints);
  in.joint_parents = make_view("joint_parents", d.joint_parents);
  in.joint_roles = make_view("joint_roles", d.joint_roles);
  in.joint_heads = make_view("joint_heads", d.joint_heads);
  in.joint_tails = make_view("joint_tails", d.joint_tails);
  in.units_per_metre = d.units_per_metre;
  in.up_axis = d.up_axis;
  in.forward_axis = d.forward_axis;
  in.mass_kg = d.mass_kg;
  return in;
}

using capi::put3;

}  // namespace

extern "C" {

SEAT_API void seat_body_desc_init(seat_body_desc_t* desc) {
  if (desc == nullptr) return;
  std::memset(desc, 0, sizeof *desc);
  desc->struct_size = sizeof *desc;
  desc->units_per_metre = 1.0;
  desc->up_axis = SEAT_AXIS_POS_Z;
  desc->forward_axis = SEAT_AXIS_NEG_X;
}

SEAT_API seat_status_t seat_body_create(seat_context_t* ctx, const seat_body_desc_t* desc,
                                        seat_body_t** out) {
  if (out != nullptr) *out = nullptr;
  return capi::guarded(ctx, [&] {
    if (out == nullptr) fail(SEAT_ERR_INVALID_ARGUMENT, "out is NULL");
    const seat_body_desc_t d = capi::gate_struct(desc, SEAT_BODY_DESC_MIN_SIZE, "seat_body_desc_t");
    capi::check_flags_zero(d.flags, "seat_body_desc_t");
    capi::check_reserved_zero(d.reserved, "seat_body_desc_t");
    auto made = std::make_unique<seat_body_t>();
    made->body = validate_body(to_input(d));
    *out = made.release();
  });
}

SEAT_API void seat_body_destroy(seat_body_t* body) { delete body; }

SEAT_API seat_status_t seat_body_stats(const seat_body_t* body, seat_body_stats_t* stats) {
  if (body == nullptr || stats == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  const uint32_t size = stats->struct_size;
  constexpr uint32_t min_size = offsetof(seat_body_stats_t, bbox_min);
  if (!capi::output_struct_size_ok(size, min_size)) return SEAT_ERR_INVALID_ARGUMENT;

  const PosedBody& b = body->body;
  const BodyStats& s = b.stats;
  const Frame& f = b.frame;
  const double u = f.units_per_metre();
  seat_body_stats_t out;
  std::memset(&out, 0, sizeof out);
  out.struct_size = size;
  out.joint_count = static_cast<uint32_t>(b.joints.size());
  out.vertex_count = b.positions.size();
  out.triangle_count = b.triangles.size();
  out.degenerate_triangle_count = s.degenerate_triangles;
  out.height = s.height * u;
  out.size = s.size * u;
  out.surface_area = s.area * u * u;
  out.volume = s.volume * u * u * u;
  put3(out.centre_of_mass, f.point_out(s.centre_of_mass));
  out.mass_kg = s.mass_kg;
  // The axes are signed permutations, so the box stays axis-aligned; a
  // negated axis swaps its min and max.
  const Eigen::Vector3d a = f.point_out(s.bbox_min), c = f.point_out(s.bbox_max);
  put3(out.bbox_min, a.cwiseMin(c));
  put3(out.bbox_max, a.cwiseMax(c));
  for (int r = 0; r < SEAT_ROLE_COUNT; ++r) out.role_vertex_count[r] = s.role_vertices[r];
  out.inward_normal_count = s.inward_normals;
  for (size_t v = 0; v + 1 < b.influence_begin.size(); ++v) {
    const uint64_t n = b.influence_begin[v + 1] - b.influence_begin[v];
    out.max_influences = std::max(out.max_influences, static_cast<uint32_t>(n));
  }

  capi::copy_struct_out(out, size, stats);
  return SEAT_OK;
}

SEAT_API seat_status_t seat_body_copy_positions(const seat_body_t* body, double* dst,
                                                uint64_t capacity, uint64_t* written) {
  if (body == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  return capi::copy_points(body->body.positions, body->body.frame, dst, capacity, written);
}

SEAT_API seat_status_t seat_body_copy_normals(const seat_body_t* body, double* dst,
                                              uint64_t capacity, uint64_t* written) {
  if (body == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  const Frame& f = body->body.frame;
  return capi::copy_vectors(
      body->body.normals, [&](const Eigen::Vector3d& n) { return f.direction_out(n); }, dst,
      capacity, written);
}

SEAT_API seat_status_t seat_body_copy_triangles(const seat_body_t* body, uint32_t* dst,
                                                uint64_t capacity, uint64_t* written) {
  if (body == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  return capi::copy_triples(body->body.triangles, dst, capacity, written);
}

}  // extern "C"

extern "C" {

SEAT_API seat_status_t seat_body_copy_joints(const seat_body_t* body, seat_joint_t* dst,
                                             uint64_t capacity, uint64_t* written) {
  if (body == nullptr) return SEAT_ERR_INVALID_ARGUMENT;
  const PosedBody& b = body->body;
  const seat_status_t status = capi::copy_out_size(b.joints.size(), dst, capacity, written);
  if (status != SEAT_OK || dst == nullptr) return status;
  for (size_t j = 0; j < b.joints.size(); ++j) {
    dst[j].parent = b.joints[j].parent;
    dst[j].role = b.joints[j].role;
    put3(dst[j].head, b.frame.point_out(b.joints[j].head));
    put3(dst[j].tail, b.frame.point_out(b.joints[j].tail));
  }
  return SEAT_OK;
}

SEAT_API seat_status_t seat_body_copy_influences(const seat_body_t* body, uint32_t influences,
                                                 int32_t* joints, double* weights,
                                                 uint64_t capacity, uint64_t* written) {
  if (body == nullptr || influences == 0 || (joints == nullptr) != (weights == nullptr)) {
    return SEAT_ERR_INVALID_ARGUMENT;
  }
  const PosedBody& b = body->body;
  const size_t vertices = b.positions.size();
  const seat_status_t status = capi::copy_out_size(vertices, joints, capacity, written);
  if (status != SEAT_OK || joints == nullptr) return status;
  for (size_t v = 0; v < vertices; ++v) {
    if (b.influence_begin[v + 1] - b.influence_begin[v] > influences)
      return SEAT_ERR_BUFFER_TOO_SMALL;
  }
  std::vector<Influence> row;
  for (size_t v = 0; v < vertices; ++v) {
    row.assign(b.influences.begin() + b.influence_begin[v],
               b.influences.begin() + b.influence_begin[v + 1]);
    // Largest first; equal weights by joint index, so the order is deterministic.
    std::sort(row.begin(), row.end(), [](const Influence& x, const Influence& y) {
      return x.weight != y.weight ? x.weight > y.weight : x.joint < y.joint;
    });
    for (uint32_t k = 0; k < influences; ++k) {
      joints[v * influences + k] = k < row.size() ? static_cast<int32_t>(row[k].joint) : -1;
      weights[v * influences + k] = k < row.size() ? row[k].weight : 0.0;
    }
  }
  return SEAT_OK;
}

}  // extern "C"
