// The input checks of docs/validation.md, in its order.
#include "body/validate_body.h"

#include <cinttypes>
#include <cmath>
#include <string>

#include "body/body_stats.h"
#include "body/mesh_geometry.h"
#include "body/roles.h"
#include "body/skeleton_axes.h"
#include "core/error.h"

namespace seat {
namespace {

constexpr double kMinBodySize = 0.5;  // metres (docs/validation.md)
constexpr double kMaxBodySize = 2.6;
// A given mass outside this range is not a person's (docs/validation.md).
constexpr double kMinMassKg = 1.0;
constexpr double kMaxMassKg = 1000.0;
// The measured left (skeleton_axes.h) within 60 degrees of the frame's left.
constexpr double kLeftCos = 0.5;

Eigen::Vector3d read_vec3(const ArrayView& v, uint64_t i) {
  return Eigen::Vector3d(v.f64(i, 0), v.f64(i, 1), v.f64(i, 2));
}

struct Layouts {
  bool dense_weights = true;
};

// Array descriptors first, all of them, so a structural mistake is reported
// before any value is read.
Layouts check_layouts(BodyInput& in) {
  const char* missing = !in.positions.given()       ? "positions"
                        : !in.triangles.given()     ? "triangles"
                        : !in.skin_weights.given()  ? "skin_weights"
                        : !in.joint_parents.given() ? "joint_parents"
                        : !in.joint_roles.given()   ? "joint_roles"
                        : !in.joint_heads.given()   ? "joint_heads"
                        : !in.joint_tails.given()   ? "joint_tails"
                                                    : nullptr;
  if (missing) fail(SEAT_ERR_INVALID_ARGUMENT, "%s is required (data is NULL)", missing);

  check_layout(in.positions, {kFloatTypes, 3, 3, 3, kMaxVertices});
  const uint64_t vertices = in.positions.count;
  if (in.normals.given()) {
    check_layout(in.normals, {kFloatTypes, 3, 3, 1, kMaxVertices});
    check_count_matches(in.normals, vertices, "positions.count");
  }
  check_layout(in.triangles, {kIntTypes, 3, 3, 1, kMaxTriangles});

  check_layout(in.joint_parents, {kI32Only, 1, 1, 1, kMaxJoints});
  const uint64_t joints = in.joint_parents.count;
  check_layout(in.joint_roles, {kI32Only, 1, 1, 1, kMaxJoints});
  check_count_matches(in.joint_roles, joints, "joint_parents.count");
  check_layout(in.joint_heads, {kFloatTypes, 3, 3, 1, kMaxJoints});
  check_count_matches(in.joint_heads, joints, "joint_parents.count");
  check_layout(in.joint_tails, {kFloatTypes, 3, 3, 1, kMaxJoints});
  check_count_matches(in.joint_tails, joints, "joint_parents.count");

  Layouts layouts;
  layouts.dense_weights = !in.skin_joints.given();
  if (layouts.dense_weights) {
    const int32_t j = static_cast<int32_t>(joints);
    if (in.skin_weights.components != j && in.skin_weights.components <= kMaxInfluences) {
      fail(SEAT_ERR_BAD_ARRAY_TYPE,
           "skin_joints is not given, so skin_weights needs one weight per joint (%d), but it "
           "has %d: give skin_joints, the joint of each weight, or a weight for every joint",
           j, in.skin_weights.components);
    }
    check_layout(in.skin_weights, {kFloatTypes, j, j, 1, kMaxVertices});
  } else {
    check_layout(in.skin_weights, {kFloatTypes, 1, kMaxInfluences, 1, kMaxVertices});
    const int32_t k = in.skin_weights.components;
    check_layout(in.skin_joints, {kIntTypes, k, k, 1, kMaxVertices});
    check_count_matches(in.skin_joints, vertices, "positions.count");
  }
  check_count_matches(in.skin_weights, vertices, "positions.count");
  return layouts;
}

void read_positions(const BodyInput& in, PosedBody& body) {
  check_finite(in.positions);
  // Inside, points are relative to the first vertex (docs/frames.md,
  // "Precision"): the differences of nearby doubles are exact, so a body
  // 1e7 m from the caller's origin is worked on with the digits it has at 0.
  body.frame.set_origin(read_vec3(in.positions, 0));
  body.positions.resize(in.positions.count);
  for (uint64_t i = 0; i < in.positions.count; ++i) {
    body.positions[i] = body.frame.point_in(read_vec3(in.positions, i));
  }
}

void read_given_normals(const BodyInput& in, PosedBody& body) {
  check_finite(in.normals);
  body.normals.resize(in.normals.count);
  for (uint64_t i = 0; i < in.normals.count; ++i) {
    const Eigen::Vector3d n = read_vec3(in.normals, i);
    const double length = n.norm();
    if (!(length > 1e-12)) {
      fail(SEAT_ERR_ZERO_NORMAL, "normals[%" PRIu64 "] has zero length", i);
    }
    body.normals[i] = body.frame.direction_in(n / length);
  }
}

void read_triangles(const BodyInput& in, PosedBody& body) {
  const int64_t vertices = static_cast<int64_t>(in.positions.count);
  body.triangles.resize(in.triangles.count);
  for (uint64_t t = 0; t < in.triangles.count; ++t) {
    for (int c = 0; c < 3; ++c) {
      const int64_t index = in.triangles.integer(t, c);
      if (index < 0 || index >= vertices) {
        fail(SEAT_ERR_INDEX_OUT_OF_RANGE,
             "triangles[%" PRIu64 "][%d] = %" PRId64 " is out of range: positions has %" PRId64
             " vertices",
             t, c, index, vertices);
      }
      body.triangles[t][c] = static_cast<uint32_t>(index);
    }
  }
}

void check_parents_reach_a_root(const std::vector<Joint>& joints) {
  // 0 = not seen, 1 = on the walk in progress, 2 = known to reach a root.
  std::vector<uint8_t> state(joints.size(), 0);
  for (size_t start = 0; start < joints.size(); ++start) {
    int32_t j = static_cast<int32_t>(start);
    while (j >= 0 && state[j] == 0) {
      state[j] = 1;
      j = joints[j].parent;
    }
    if (j >= 0 && state[j] == 1) {
      std::string path = std::to_string(j);
      for (int32_t k = joints[j].parent, n = 0; n < 8; k = joints[k].parent, ++n) {
        path += " -> " + std::to_string(k);
        if (k == j) break;
      }
      fail(SEAT_ERR_SKELETON_CYCLE,
           "joint_parents: joint %d is on a cycle (%s) that never reaches a root", j, path.c_str());
    }
    for (j = static_cast<int32_t>(start); j >= 0 && state[j] == 1; j = joints[j].parent) {
      state[j] = 2;
    }
  }
}

void read_skeleton(const BodyInput& in, PosedBody& body) {
  const int64_t count = static_cast<int64_t>(in.joint_parents.count);
  body.joints.resize(static_cast<size_t>(count));
  for (int64_t j = 0; j < count; ++j) {
    const int64_t parent = in.joint_parents.integer(j, 0);
    if (parent < -1 || parent >= count) {
      fail(SEAT_ERR_BAD_PARENT,
           "joint_parents[%" PRId64 "] = %" PRId64
           " is out of range: use -1 for a root or 0..%" PRId64,
           j, parent, count - 1);
    }
    if (parent == j) {
      fail(SEAT_ERR_BAD_PARENT, "joint_parents[%" PRId64 "] = %" PRId64 " is the joint itself", j,
           parent);
    }
    const int64_t role = in.joint_roles.integer(j, 0);
    if (!is_role(static_cast<int32_t>(role))) {
      fail(SEAT_ERR_BAD_ROLE,
           "joint_roles[%" PRId64 "] = %" PRId64 " is not a SEAT_ROLE_* value (0..%d)", j, role,
           SEAT_ROLE_COUNT - 1);
    }
    body.joints[j].parent = static_cast<int32_t>(parent);
    body.joints[j].role = static_cast<int32_t>(role);
  }
  check_parents_reach_a_root(body.joints);
  check_finite(in.joint_heads);
  check_finite(in.joint_tails);
  for (int64_t j = 0; j < count; ++j) {
    body.joints[j].head = body.frame.point_in(read_vec3(in.joint_heads, j));
    body.joints[j].tail = body.frame.point_in(read_vec3(in.joint_tails, j));
  }
}

// One influence of a row: its weight and, in the influence layout, its joint.
void add_influence(const BodyInput& in, bool dense, uint64_t v, int c, PosedBody& body,
                   double& row_sum) {
  const double w = in.skin_weights.f64(v, c);
  if (w < 0.0) {
    fail(SEAT_ERR_NEGATIVE_WEIGHT, "skin_weights[%" PRIu64 "][%d] = %g is negative", v, c, w);
  }
  if (w == 0.0) return;  // padding: its joint index is not read
  int64_t joint = c;
  if (!dense) {
    joint = in.skin_joints.integer(v, c);
    if (joint < 0 || joint >= static_cast<int64_t>(body.joints.size())) {
      fail(SEAT_ERR_INDEX_OUT_OF_RANGE,
           "skin_joints[%" PRIu64 "][%d] = %" PRId64
           " is out of range: the skeleton has %zu joints",
           v, c, joint, body.joints.size());
    }
  }
  row_sum += w;
  body.influences.push_back({static_cast<uint32_t>(joint), w});
}

void read_weights(const BodyInput& in, bool dense, PosedBody& body) {
  check_finite(in.skin_weights);
  const uint64_t vertices = in.skin_weights.count;
  body.influence_begin.assign(1, 0);
  body.influence_begin.reserve(vertices + 1);
  body.influences.reserve(vertices * 4);
  for (uint64_t v = 0; v < vertices; ++v) {
    double row_sum = 0.0;
    for (int c = 0; c < in.skin_weights.components; ++c) {
      add_influence(in, dense, v, c, body, row_sum);
    }
    if (!(row_sum > 0.0)) {
      fail(SEAT_ERR_ZERO_WEIGHT_SUM, "skin_weights[%" PRIu64 "] sums to zero", v);
    }
    if (!std::isfinite(row_sum)) {
      fail(SEAT_ERR_NOT_FINITE,
           "skin_weights[%" PRIu64
           "] sums to infinity (its weights overflow double "
           "precision): scale the row down, only its ratios matter",
           v);
    }
    // Rows are relative weights (documented in seat.h); the sum is kept as 1.
    for (uint64_t k = body.influence_begin.back(); k < body.influences.size(); ++k) {
      body.influences[k].weight /= row_sum;
    }
    body.influence_begin.push_back(body.influences.size());
  }
}

bool has_role(const std::vector<Joint>& joints, int32_t role) {
  for (const Joint& joint : joints) {
    const bool spine = joint.role == SEAT_ROLE_SPINE_LOWER ||
                       joint.role == SEAT_ROLE_SPINE_MIDDLE || joint.role == SEAT_ROLE_SPINE_UPPER;
    if (joint.role == role || (role == kAnySpine && spine)) return true;
  }
  return false;
}

void check_required_roles(const std::vector<Joint>& joints) {
  for (int r = 0; r < kRequiredRoleCount; ++r) {
    const int32_t role = kRequiredRoles[r];
    if (has_role(joints, role)) continue;
    if (role == kAnySpine) {
      fail(SEAT_ERR_MISSING_ROLE,
           "joint_roles: no joint has a spine role (spine_lower, spine_middle or "
           "spine_upper)");
    }
    fail(SEAT_ERR_MISSING_ROLE, "joint_roles: no joint has the required role %s", role_name(role));
  }
}

std::string unit_suggestions(double caller_size, double given_units) {
  struct Unit {
    const char* name;
    double per_metre;
  };
  static const Unit units[] = {{"metres", 1.0},
                               {"millimetres", 1000.0},
                               {"centimetres", 100.0},
                               {"inches", 1.0 / 0.0254},
                               {"feet", 1.0 / 0.3048}};
  std::string text;
  for (const Unit& u : units) {
    const double metres = caller_size / u.per_metre;
    if (u.per_metre == given_units || metres < kMinBodySize || metres > kMaxBodySize) {
      continue;
    }
    text += text.empty() ? "; the numbers look like " : ", or ";
    text += format("%s: set units_per_metre = %.6g", u.name, u.per_metre);
  }
  return text.empty() ? "; check the positions and units_per_metre" : text;
}

void check_scale(const PosedBody& body) {
  const double size = body.stats.size;
  if (size >= kMinBodySize && size <= kMaxBodySize) return;
  const double units = body.frame.units_per_metre();
  const double caller_size = size * units;
  fail(SEAT_ERR_BODY_SCALE,
       "positions: body size %.6g m (largest bounding-box extent %.6g at "
       "units_per_metre = %.6g) is outside %.1f-%.1f m%s",
       size, caller_size, units, kMinBodySize, kMaxBodySize,
       unit_suggestions(caller_size, units).c_str());
}

// Left-role joints on the body's right are a mirror image or a rotation. A
// proper rotation keeps the skeleton's handedness, so the trunk or the knees
// and toes point along other axes than the frame's: the message names the
// axes the body appears to have (docs/frames.md, "Rotated or mirrored").
void check_handedness(const PosedBody& body) {
  const SkeletonAxes axes = measure_skeleton_axes(body.joints);
  if (axes.left.y() < -kLeftCos * axes.left.norm()) return;
  const Frame& f = body.frame;
  const int32_t up = nearest_caller_axis(f, axes.up);
  if (axes.up.norm() > 0 && up != f.up_axis()) {
    fail(SEAT_ERR_ROTATED,
         "joint_heads: the body looks rotated: its up axis appears to be %s; set up_axis "
         "(it is %s) and forward_axis to the body's axes",
         axis_name(up), axis_name(f.up_axis()));
  }
  const Eigen::Vector3d level(axes.forward.x(), axes.forward.y(), 0.0);
  const int32_t forward = nearest_caller_axis(f, level);
  if (level.norm() > 0 && forward != f.forward_axis()) {
    fail(SEAT_ERR_ROTATED,
         "joint_heads: the body looks rotated: it faces %s; set forward_axis (it is %s)",
         axis_name(forward), axis_name(f.forward_axis()));
  }
  fail(SEAT_ERR_MIRRORED,
       "joint_heads: the body is mirrored: its left-role joints (thigh_l, "
       "clavicle_l, upper_arm_l) lie on its right for up_axis %s and "
       "forward_axis %s (left = up x forward). The data may come from a "
       "left-handed host, or the left/right roles may be swapped",
       axis_name(f.up_axis()), axis_name(f.forward_axis()));
}

void check_orientation(const PosedBody& body) {
  if (body.stats.volume > 0.0) return;
  const uint64_t degenerate = body.stats.degenerate_triangles, all = body.triangles.size();
  if (2 * degenerate > all) {
    fail(SEAT_ERR_INVALID_INPUT,
         "triangles: %" PRIu64 " of the %" PRIu64
         " triangles are degenerate (no area: repeated or collinear corners), so the mesh "
         "encloses no volume (%.6g m^3)",
         degenerate, all, body.stats.volume);
  }
  fail(SEAT_ERR_INVERTED_MESH,
       "triangles enclose a volume of %.6g m^3, which must be positive: they are "
       "wound clockwise seen from outside (reverse each triangle) or do not "
       "close the body",
       body.stats.volume);
}

void compute_normals(PosedBody& body) {
  body.normals = area_weighted_normal_sums(body.positions, body.triangles);
  for (size_t v = 0; v < body.normals.size(); ++v) {
    const double length = body.normals[v].norm();
    if (!(length > 0.0)) {
      fail(SEAT_ERR_ZERO_NORMAL,
           "positions[%zu] is in no triangle with an area, so its normal cannot "
           "be computed: remove the vertex or pass normals",
           v);
    }
    body.normals[v] /= length;
  }
}

// Given normals against the triangles, which check_orientation has found
// wound outwards: a normal pointing into the body at its vertex disagrees.
// Mostly disagreeing normals are flipped as a whole; a few are counted in
// the stats (docs/validation.md, "Given normals").
void check_given_normals(PosedBody& body) {
  const std::vector<Eigen::Vector3d> outward =
      area_weighted_normal_sums(body.positions, body.triangles);
  uint64_t compared = 0, inward = 0;
  for (size_t v = 0; v < outward.size(); ++v) {
    if (!(outward[v].norm() > 0.0)) continue;  // in no triangle with an area
    ++compared;
    inward += body.normals[v].dot(outward[v]) < 0.0;
  }
  if (2 * inward > compared) {
    fail(SEAT_ERR_INVERTED_MESH,
         "normals: %" PRIu64 " of %" PRIu64
         " given normals point into the body, against its outward-wound triangles: negate "
         "the normals, or leave them out to have them computed",
         inward, compared);
  }
  body.stats.inward_normals = inward;
}

}  // namespace

PosedBody validate_body(const BodyInput& input) {
  BodyInput in = input;  // check_layout resolves packed strides in place
  PosedBody body;
  body.frame = make_frame(in.up_axis, in.forward_axis, in.units_per_metre);
  if (!std::isfinite(in.mass_kg) || in.mass_kg < 0.0) {
    fail(SEAT_ERR_INVALID_ARGUMENT, "mass_kg %g must be finite and positive (0 = from the volume)",
         in.mass_kg);
  }
  if (in.mass_kg != 0.0 && (in.mass_kg < kMinMassKg || in.mass_kg > kMaxMassKg)) {
    fail(SEAT_ERR_OUT_OF_RANGE, "mass_kg %g is outside %g-%g kg (0 = from the volume)", in.mass_kg,
         kMinMassKg, kMaxMassKg);
  }
  const Layouts layouts = check_layouts(in);

  read_positions(in, body);
  if (in.normals.given()) read_given_normals(in, body);
  read_triangles(in, body);
  read_skeleton(in, body);
  read_weights(in, layouts.dense_weights, body);
  check_required_roles(body.joints);

  body.stats = compute_body_stats(body, in.mass_kg);
  check_scale(body);
  check_handedness(body);
  check_orientation(body);
  if (in.normals.given()) {
    check_given_normals(body);
  } else {
    compute_normals(body);
  }
  return body;
}

}  // namespace seat
