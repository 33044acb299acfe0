// Forward kinematics, and shortest-arc bone aiming for retargeting (docs/manikin.md, "Motion
// capture").
#include "body/skeleton_pose.h"

namespace seat {

SkeletonPosed forward_kinematics(const SkeletonRest& rest,
                                 const std::vector<Eigen::Quaterniond>& local) {
  const size_t n = rest.parent.size();
  SkeletonPosed posed;
  posed.world.resize(n);
  posed.head.resize(n);
  posed.tail.resize(n);
  for (size_t j = 0; j < n; ++j) {
    const int32_t p = rest.parent[j];
    const Eigen::Matrix3d parent_world = p < 0 ? Eigen::Matrix3d::Identity() : posed.world[p];
    posed.world[j] = parent_world * local[j].normalized().toRotationMatrix();
    posed.head[j] =
        p < 0 ? rest.head[j]
              : Eigen::Vector3d(posed.head[p] + parent_world * (rest.head[j] - rest.head[p]));
    posed.tail[j] = posed.head[j] + posed.world[j] * (rest.tail[j] - rest.head[j]);
  }
  return posed;
}

void aim_bones(const SkeletonRest& rest, const std::vector<Eigen::Vector3d>& aim,
               std::vector<Eigen::Quaterniond>& local) {
  std::vector<Eigen::Matrix3d> world(rest.parent.size());
  for (size_t j = 0; j < rest.parent.size(); ++j) {
    const int32_t p = rest.parent[j];
    const Eigen::Matrix3d parent_world = p < 0 ? Eigen::Matrix3d::Identity() : world[p];
    const Eigen::Vector3d bone = rest.tail[j] - rest.head[j];
    if (aim[j].squaredNorm() > 0 && bone.squaredNorm() > 0) {
      const Eigen::Vector3d current = parent_world * local[j] * bone;
      const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(current, aim[j]);
      local[j] = Eigen::Quaterniond(parent_world.transpose() * turn.toRotationMatrix() *
                                    parent_world * local[j].toRotationMatrix());
    }
    world[j] = parent_world * local[j].normalized().toRotationMatrix();
  }
}

}  // namespace seat
