// Whether two closed triangles of a mesh meet anywhere they should not,
// decided by exact orientation predicates (geometry/exact_predicates.h), so
// no tolerance and no rounding can hide or invent an intersection. The
// triangles come with their vertex indices: triangles that share a vertex
// may meet only there, triangles that share an edge only along it
// (docs/metrics.md, "Validity").
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace seat {

struct IndexedTriangle {
  std::array<uint32_t, 3> ids{};
  std::array<Eigen::Vector3d, 3> p;
};

// Touching counts as meeting. Sharing no vertex: any common point; one
// vertex: a common point besides it; an edge: the two folded flat onto the
// same side of it. Identical triangles always meet.
bool triangles_meet_exact(const IndexedTriangle& a, const IndexedTriangle& b);

}  // namespace seat
