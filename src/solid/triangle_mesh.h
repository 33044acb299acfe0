// An indexed triangle mesh: the seat surface a solid is made of, and the
// solid itself (docs/solid.md). Internal frame, metres.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace seat {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  // Counter-clockwise seen from the side the normal points to: towards the
  // body for a seat surface, out of the solid for a solid.
  std::vector<std::array<uint32_t, 3>> triangles;
};

}  // namespace seat
