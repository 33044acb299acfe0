#include "retarget.h"

#include <vector>

#include "bvh.h"
#include "seat.h"

namespace seat_app {
namespace {

// For each role, the direction of the first bone (parents come first) that
// has it and a length: the one nearest the root is the role's main bone
// (Hips, not the LHipJoint connector that also maps to the pelvis), and
// zero-length connectors (cgspeed's Neck) carry no direction.
std::vector<double> role_directions(const std::vector<PosedJoint>& joints) {
  constexpr double kMinBone = 0.01;  // metres
  std::vector<double> directions(3 * SEAT_ROLE_COUNT, 0.0);
  std::vector<bool> taken(SEAT_ROLE_COUNT, false);
  for (const PosedJoint& j : joints) {
    if (j.role <= SEAT_ROLE_OTHER || j.role >= SEAT_ROLE_COUNT || taken[j.role]) continue;
    const Eigen::Vector3d bone = j.tail - j.head;
    if (bone.norm() < kMinBone) continue;
    taken[j.role] = true;
    for (int c = 0; c < 3; ++c) directions[3 * j.role + c] = bone[c] / bone.norm();
  }
  return directions;
}

}  // namespace

std::vector<double> bvh_bone_directions(const std::string& path, int frame,
                                        const std::string& role_table,
                                        const std::string& role_map) {
  BvhClip clip = read_bvh(path);
  assign_roles(clip, role_table, role_map);
  return role_directions(pose_frame(clip, frame, guess_metres_per_unit(clip)));
}

}  // namespace seat_app
