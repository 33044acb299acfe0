// A validated posed body in the internal frame (metres, Z up, facing -X, left
// at -Y), with the caller's frame kept so outputs can be converted back.
// Built only by validate_body(); every later stage reads it and never changes it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "core/frame.h"
#include "seat.h"

namespace seat {

struct Joint {
  int32_t parent = -1;  // -1 for a root
  int32_t role = SEAT_ROLE_OTHER;
  Eigen::Vector3d head = Eigen::Vector3d::Zero();
  Eigen::Vector3d tail = Eigen::Vector3d::Zero();
};

struct Influence {
  uint32_t joint;
  double weight;  // > 0; a vertex's influences sum to 1
};

// Statistics in the internal frame and SI units.
struct BodyStats {
  uint64_t degenerate_triangles = 0;
  double height = 0;  // z extent
  double size = 0;    // largest bounding-box extent
  double area = 0;
  double volume = 0;
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();
  double mass_kg = 0;
  Eigen::Vector3d bbox_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d bbox_max = Eigen::Vector3d::Zero();
  std::array<uint64_t, SEAT_ROLE_COUNT> role_vertices{};
  // Given normals pointing into the body at their vertex (a warning: fewer
  // than half of them, or validate_body rejects the body).
  uint64_t inward_normals = 0;
};

struct PosedBody {
  Frame frame;
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;  // unit length
  std::vector<std::array<uint32_t, 3>> triangles;
  // Skinning weights, compressed rows: vertex v's influences are
  // influences[influence_begin[v] .. influence_begin[v + 1]).
  std::vector<uint64_t> influence_begin;
  std::vector<Influence> influences;
  std::vector<Joint> joints;
  BodyStats stats;
};

}  // namespace seat
