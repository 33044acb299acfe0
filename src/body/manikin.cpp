// The parametric manikin: capsules calibrated to de Leva 1996 masses (docs/manikin.md).
#include "body/manikin.h"

#include <cmath>

#include "body/body_stats.h"
#include "body/manikin_surface.h"
#include "body/mesh_geometry.h"
#include "body/pose_library.h"
#include "body/rotation_input.h"
#include "body/validate_body.h"
#include "core/error.h"
#include "core/frame.h"

namespace seat {
namespace {

using Eigen::Vector3d;

struct Resolved {
  double female, stature, mass;
  int32_t pose, target_vertices;
};

void check_range(const char* field, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    fail(SEAT_ERR_OUT_OF_RANGE, "%s %g is outside %g-%g", field, value, lo, hi);
  }
}

Resolved resolve(const ManikinInput& in) {
  Resolved r;
  r.female = in.female;
  r.stature = in.stature_m == 0 ? SEAT_MANIKIN_STATURE_DEFAULT_M : in.stature_m;
  r.mass = in.mass_kg == 0 ? SEAT_MANIKIN_MASS_DEFAULT_KG : in.mass_kg;
  r.pose = in.pose;
  r.target_vertices = in.target_vertices == 0 ? SEAT_MANIKIN_VERTICES_DEFAULT : in.target_vertices;
  check_range("female", r.female, 0.0, 1.0);
  check_range("stature_m", r.stature, SEAT_MANIKIN_STATURE_MIN_M, SEAT_MANIKIN_STATURE_MAX_M);
  check_range("mass_kg", r.mass, SEAT_MANIKIN_MASS_MIN_KG, SEAT_MANIKIN_MASS_MAX_KG);
  check_range("target_vertices", r.target_vertices, SEAT_MANIKIN_VERTICES_MIN,
              SEAT_MANIKIN_VERTICES_MAX);
  if (r.pose < 0 || r.pose >= SEAT_POSE_COUNT) {
    fail(SEAT_ERR_OUT_OF_RANGE, "pose %d is not a SEAT_POSE_* value (0..%d)", r.pose,
         SEAT_POSE_COUNT - 1);
  }
  return r;
}

// The optional bone_directions: one direction per role (caller axes), or
// none when the array is not given.
std::vector<Vector3d> read_bone_directions(ArrayView view) {
  std::vector<Vector3d> rows;
  if (!view.given()) return rows;
  check_layout(view, {kFloatTypes, 3, 3, SEAT_ROLE_COUNT, SEAT_ROLE_COUNT});
  check_finite(view);
  for (uint64_t r = 0; r < view.count; ++r)
    rows.emplace_back(view.f64(r, 0), view.f64(r, 1), view.f64(r, 2));
  return rows;
}

// Group scales so each de Leva group's capsules hold its share of the volume
// (fixed-point: a group's volume grows about as the square of its radii).
std::array<double, kGroupCount> fit_group_scales(const Anthropometry& a) {
  std::array<double, kGroupCount> scale;
  scale.fill(1.0);
  const Anthropometry::MassFractions& f = a.mass_fraction;
  // Limb groups hold both sides.
  const double fraction[kGroupCount] = {f.head_neck, f.trunk,     2 * f.upper_arm, 2 * f.forearm,
                                        2 * f.hand,  2 * f.thigh, 2 * f.shank,     2 * f.foot};
  const double total = a.mass / kBodyDensity;
  for (int iteration = 0; iteration < 6; ++iteration) {
    const ManikinModel model = build_manikin_model(a, scale);
    std::array<double, kGroupCount> volume{};
    for (const Capsule& c : model.capsules) volume[c.group] += capsule_volume(c);
    for (int g = 0; g < kGroupCount; ++g) scale[g] *= std::sqrt(fraction[g] * total / volume[g]);
  }
  return scale;
}

struct Calibrated {
  ManikinModel model;
  double spacing;
};

// Then the union's real volume (overlaps, blends) in the standing pose is
// brought to mass / density by a common factor. The union's volume grows
// about as the radii to the power 1.93 (measured over the range of body
// shapes: caps and overlaps grow more slowly than cross-sections), so each
// correction uses that exponent: a first one measured on a coarser grid (half
// the cost), a second at the final spacing that removes what is left (1-2 %
// for very heavy bodies, whose overlaps grow faster).
Calibrated calibrate(const Anthropometry& a, int target_vertices, SurfaceWorkspace& work) {
  constexpr double kVolumeExponent = 1.93;
  std::array<double, kGroupCount> scale = fit_group_scales(a);
  const double target = a.mass / kBodyDensity;
  const size_t joints = build_manikin_model(a, scale).joints.size();
  const std::vector<Eigen::Quaterniond> rest(joints, Eigen::Quaterniond::Identity());
  auto standing = [&](double spacing) {
    const ManikinModel model = build_manikin_model(a, scale);
    return measure_manikin_surface(model, forward_kinematics(rest_skeleton(model), rest), spacing,
                                   work);
  };
  // The vertex count grows as area / spacing^2, and the area about linearly
  // with the radius scale.
  auto spacing_for_target = [&](double spacing, const SurfaceMeasure& m, double radius_factor) {
    return spacing * std::sqrt(static_cast<double>(m.vertices) * radius_factor / target_vertices);
  };
  const double coarse = 0.04 * a.stature;
  double spacing = spacing_for_target(coarse, standing(coarse), 1.0);
  for (const double coarseness : {1.5, 1.0}) {
    const SurfaceMeasure m = standing(spacing * coarseness);
    const double factor = std::pow(target / m.volume, 1.0 / kVolumeExponent);
    for (double& s : scale) s *= factor;
    if (coarseness == 1.0) spacing = spacing_for_target(spacing, m, factor);
  }
  return {build_manikin_model(a, scale), spacing};
}

std::vector<Eigen::Quaterniond> local_rotations(const ManikinModel& model, const Resolved& r,
                                                const ManikinInput& in, const Frame& frame) {
  std::vector<Eigen::Quaterniond> local = pose_rotations(model, r.pose);
  if (in.joint_rotations.given()) {
    const std::vector<Eigen::Matrix3d> rotations =
        read_rotations(in.joint_rotations, SEAT_ROLE_COUNT, frame);
    for (int32_t role = 1; role < SEAT_ROLE_COUNT; ++role) {
      local[joint_of_role(model, role)] = Eigen::Quaterniond(rotations[role]);
    }
  }
  const std::vector<Vector3d> directions = read_bone_directions(in.bone_directions);
  if (!directions.empty()) {
    std::vector<Vector3d> aim(model.joints.size(), Vector3d::Zero());
    for (size_t role = 1; role < directions.size(); ++role) {
      const Vector3d& d = directions[role];
      if (d.squaredNorm() > 0)
        aim[joint_of_role(model, static_cast<int32_t>(role))] = frame.direction_in(d);
    }
    aim_bones(rest_skeleton(model), aim, local);
  }
  return local;
}

// Hip-joint centre at x = y = 0, lowest point on the floor.
void place(ManikinMesh& mesh, SkeletonPosed& pose, const ManikinModel& model) {
  const Vector3d hips = 0.5 * (pose.head[joint_of_role(model, SEAT_ROLE_THIGH_L)] +
                               pose.head[joint_of_role(model, SEAT_ROLE_THIGH_R)]);
  double lowest = HUGE_VAL;
  for (const Vector3d& p : mesh.positions) lowest = std::min(lowest, p.z());
  const Vector3d shift(-hips.x(), -hips.y(), -lowest);
  for (Vector3d& p : mesh.positions) p += shift;
  for (size_t j = 0; j < pose.head.size(); ++j) {
    pose.head[j] += shift;
    pose.tail[j] += shift;
  }
}

// The generated arrays go through the same validation as any host's body.
PosedBody to_body(const ManikinMesh& mesh, const SkeletonPosed& pose, const ManikinModel& model,
                  double mass) {
  std::vector<int32_t> parents, roles;
  for (const RestJoint& j : model.joints) {
    parents.push_back(j.parent);
    roles.push_back(j.role);
  }
  std::vector<float> weights;
  for (const auto& row : mesh.weights) {
    for (double w : row) weights.push_back(static_cast<float>(w));
  }
  BodyInput in;
  const uint64_t v = mesh.positions.size(), j = parents.size();
  in.positions =
      internal_view("positions", mesh.positions.data(), v, sizeof(Vector3d), SEAT_SCALAR_F64, 3);
  in.triangles = internal_view("triangles", mesh.triangles.data(), mesh.triangles.size(), 0,
                               SEAT_SCALAR_U32, 3);
  in.skin_weights = internal_view("skin_weights", weights.data(), v, 0, SEAT_SCALAR_F32,
                                  ManikinMesh::kInfluences);
  in.skin_joints = internal_view("skin_joints", mesh.joints.data(), v, 0, SEAT_SCALAR_I32,
                                 ManikinMesh::kInfluences);
  in.joint_parents = internal_view("joint_parents", parents.data(), j, 0, SEAT_SCALAR_I32, 1);
  in.joint_roles = internal_view("joint_roles", roles.data(), j, 0, SEAT_SCALAR_I32, 1);
  in.joint_heads =
      internal_view("joint_heads", pose.head.data(), j, sizeof(Vector3d), SEAT_SCALAR_F64, 3);
  in.joint_tails =
      internal_view("joint_tails", pose.tail.data(), j, sizeof(Vector3d), SEAT_SCALAR_F64, 3);
  in.mass_kg = mass;
  return validate_body(in);
}

}  // namespace

PosedBody make_manikin(const ManikinInput& input) {
  const Resolved r = resolve(input);
  const Frame frame = make_frame(input.up_axis, input.forward_axis, input.units_per_metre);
  const Anthropometry a = make_anthropometry(r.female, r.stature, r.mass);
  SurfaceWorkspace work;
  const Calibrated calibrated = calibrate(a, r.target_vertices, work);
  const ManikinModel& model = calibrated.model;
  const std::vector<Eigen::Quaterniond> local = local_rotations(model, r, input, frame);
  SkeletonPosed pose = forward_kinematics(rest_skeleton(model), local);
  ManikinMesh mesh = build_manikin_mesh(model, pose, calibrated.spacing, Weights::kWith, work);
  place(mesh, pose, model);
  PosedBody body = to_body(mesh, pose, model, r.mass);
  body.frame = frame.with_origin_of(body.frame);
  return body;
}

}  // namespace seat
