// Which body vertices a template segment fits to and collides with (thesis
// 4.2.3, eq. 4.1-4.3; 4.3.2 for the neighbouring parts that count for
// collisions), and the skeleton directions the rows are oriented by
// (Algorithm 6.1, getBodyPartDirections).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "body/posed_body.h"
#include "core/progress.h"
#include "fit/plane_fitting.h"

namespace seat {

struct BodyIndex {
  const PosedBody* body = nullptr;
  const std::vector<double>* importance = nullptr;
  const std::vector<double>* softness = nullptr;
  double importance_floor = 0;         // tau^r times the largest weight (below)
  double skin_threshold = 0.5;         // tau^s
  const Progress* progress = nullptr;  // cancel points in the passes over the body
  // The power of two that brings the largest importance into [0.5, 1): the
  // fit weighs by weight_of() below, so its planes are the same whatever the
  // importance's scale (docs/validation.md, "Host importance"); a power of
  // two scales exactly.
  double importance_scale = 1;
};

// Vertex v's weight in the fit: its importance, scaled.
inline double weight_of(const BodyIndex& index, size_t v) {
  return index.importance_scale * (*index.importance)[v];
}

// The collision footprint leaves out this fraction of the part's length at
// each end.
constexpr double kFootprintTrim = 0.1;
// Relevant vertices face the support within this angle (60 degrees).
constexpr double kFacingCos = 0.5;
// Below this share of all importance, or with fewer relevant vertices, a
// segment has too little to fit to (thesis 4.2.3: RANSAC does poorly there).
constexpr double kRansacMinShare = 0.002;
constexpr size_t kRansacMinVertices = 12;

// w^s(v, P): vertex v's skinning weight on the roles in mask.
double role_weight(const PosedBody& body, size_t v, uint32_t mask);

// Eq. 4.1, kept to the vertices that face the support: whose outward normal
// lies within the facing angle of minus support (docs/template.md: without
// it, the loaded sides of a thigh tilt its plane, and the heel's load makes
// the shin's).
std::vector<uint32_t> relevant_vertices(const BodyIndex& index, uint32_t mask,
                                        const Eigen::Vector3d& support, double facing_cos);
// A segment's relevant vertices, and whether they carry too little
// importance to fit to (then they are the part's facing vertices whatever
// their importance, and the plane follows the skeleton: thesis 4.2.3).
struct Selection {
  std::vector<uint32_t> ids;
  bool weak = false;
};
Selection select_relevant(const BodyIndex& index, uint32_t mask, const Eigen::Vector3d& support,
                          double total_importance);

// Eq. 4.2.
std::vector<uint32_t> collision_vertices(const BodyIndex& index, uint32_t mask);

// The points of a segment. Collision vertices are kept only where they lie
// over the relevant vertices' footprint (their extent along up, trimmed at the
// ends, and along side plus margin): the plane is infinite, but the face is not.
SegmentPoints make_segment_points(const BodyIndex& index, const std::vector<uint32_t>& relevant,
                                  const std::vector<uint32_t>& collision, const Eigen::Vector3d& up,
                                  const Eigen::Vector3d& side, double margin,
                                  double trim = kFootprintTrim);

// Eq. 4.3, weighted by importance: minus the mean normal of the relevant
// vertices (the plane's normal faces the body, the body's normals face away
// from it). docs/template.md says why the weights, and why this rather than
// the PCA normal is the RANSAC reference.
Eigen::Vector3d reference_normal(const BodyIndex& index, const std::vector<uint32_t>& ids);

// Skeleton lookups: a role's first joint, or -1.
int32_t joint_of_role(const PosedBody& body, int32_t role);
// Head-to-tail direction of a role's bone; zero when the role has no joint.
Eigen::Vector3d bone_direction(const PosedBody& body, int32_t role);
Eigen::Vector3d joint_head(const PosedBody& body, int32_t role);

}  // namespace seat
