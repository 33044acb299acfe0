// Linear blend skinning (Magnenat-Thalmann et al. 1988) with forward kinematics (docs/manikin.md).
#include "body/linear_blend_skinning.h"

#include "body/validate_body.h"

namespace seat {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// Joints ordered so that every parent precedes its children (host skeletons
// may list them in any order; validation guaranteed there is no cycle).
std::vector<size_t> parents_first(const std::vector<Joint>& joints) {
  std::vector<size_t> order;
  std::vector<uint8_t> placed(joints.size(), 0);
  std::vector<size_t> chain;
  for (size_t start = 0; start < joints.size(); ++start) {
    chain.clear();
    for (int32_t j = static_cast<int32_t>(start); j >= 0 && !placed[j]; j = joints[j].parent) {
      chain.push_back(static_cast<size_t>(j));
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      placed[*it] = 1;
      order.push_back(*it);
    }
  }
  return order;
}

struct JointMotion {
  Matrix3d world;
  Vector3d head;
};

std::vector<JointMotion> move_joints(const PosedBody& rest, const std::vector<Matrix3d>& rotations,
                                     RotationSpace space, const Vector3d& translation) {
  std::vector<JointMotion> motion(rest.joints.size());
  for (size_t j : parents_first(rest.joints)) {
    const Joint& joint = rest.joints[j];
    const int32_t p = joint.parent;
    const Matrix3d parent_world = p < 0 ? Matrix3d::Identity() : motion[p].world;
    motion[j].world =
        space == RotationSpace::kLocal ? Matrix3d(parent_world * rotations[j]) : rotations[j];
    motion[j].head =
        p < 0 ? Vector3d(joint.head + translation)
              : Vector3d(motion[p].head + parent_world * (joint.head - rest.joints[p].head));
  }
  return motion;
}

}  // namespace

PosedBody pose_body(const PosedBody& rest, const std::vector<Matrix3d>& rotations,
                    RotationSpace space, const Vector3d& root_translation) {
  const std::vector<JointMotion> motion = move_joints(rest, rotations, space, root_translation);
  std::vector<Vector3d> positions(rest.positions.size(), Vector3d::Zero());
  for (size_t v = 0; v < positions.size(); ++v) {
    for (uint64_t k = rest.influence_begin[v]; k < rest.influence_begin[v + 1]; ++k) {
      const Influence& in = rest.influences[k];
      const Joint& joint = rest.joints[in.joint];
      positions[v] += in.weight * (motion[in.joint].world * (rest.positions[v] - joint.head) +
                                   motion[in.joint].head);
    }
  }
  std::vector<Vector3d> heads, tails;
  std::vector<int32_t> parents, roles;
  for (size_t j = 0; j < rest.joints.size(); ++j) {
    const Joint& joint = rest.joints[j];
    heads.push_back(motion[j].head);
    tails.push_back(motion[j].head + motion[j].world * (joint.tail - joint.head));
    parents.push_back(joint.parent);
    roles.push_back(joint.role);
  }
  std::vector<int32_t> influence_joints;
  std::vector<double> influence_weights;
  int32_t width = 1;
  for (size_t v = 0; v + 1 < rest.influence_begin.size(); ++v) {
    width = std::max<int32_t>(
        width, static_cast<int32_t>(rest.influence_begin[v + 1] - rest.influence_begin[v]));
  }
  for (size_t v = 0; v + 1 < rest.influence_begin.size(); ++v) {
    const uint64_t begin = rest.influence_begin[v], n = rest.influence_begin[v + 1] - begin;
    for (int32_t k = 0; k < width; ++k) {
      influence_joints.push_back(k < static_cast<int64_t>(n)
                                     ? static_cast<int32_t>(rest.influences[begin + k].joint)
                                     : -1);
      influence_weights.push_back(k < static_cast<int64_t>(n) ? rest.influences[begin + k].weight
                                                              : 0.0);
    }
  }
  // The posed arrays go through the validation every body goes through (in
  // the internal frame); the caller's frame is carried over afterwards.
  BodyInput in;
  const uint64_t vc = positions.size(), jc = heads.size();
  in.positions =
      internal_view("positions", positions.data(), vc, sizeof(Vector3d), SEAT_SCALAR_F64, 3);
  in.triangles = internal_view("triangles", rest.triangles.data(), rest.triangles.size(), 0,
                               SEAT_SCALAR_U32, 3);
  in.skin_weights =
      internal_view("skin_weights", influence_weights.data(), vc, 0, SEAT_SCALAR_F64, width);
  in.skin_joints =
      internal_view("skin_joints", influence_joints.data(), vc, 0, SEAT_SCALAR_I32, width);
  in.joint_parents = internal_view("joint_parents", parents.data(), jc, 0, SEAT_SCALAR_I32, 1);
  in.joint_roles = internal_view("joint_roles", roles.data(), jc, 0, SEAT_SCALAR_I32, 1);
  in.joint_heads =
      internal_view("joint_heads", heads.data(), jc, sizeof(Vector3d), SEAT_SCALAR_F64, 3);
  in.joint_tails =
      internal_view("joint_tails", tails.data(), jc, sizeof(Vector3d), SEAT_SCALAR_F64, 3);
  in.mass_kg = rest.stats.mass_kg;
  PosedBody posed = validate_body(in);
  posed.frame = rest.frame.with_origin_of(posed.frame);
  return posed;
}

}  // namespace seat
