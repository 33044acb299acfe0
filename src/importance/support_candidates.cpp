// The pressure model's candidate support points (thesis 3.5; docs/importance.md).
#include "importance/support_candidates.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "body/mesh_geometry.h"
#include "core/checked_fill.h"
#include "core/error.h"
#include "importance/self_cover.h"

namespace seat {
namespace {

// cos 60 degrees: directions within 60 degrees of +X push from the front.
constexpr double kFrontCos = 0.5;
// How far in front of a vertex another part of the body keeps a seat away
// from it (m): wholly up to kCoverFull (a forearm on the thighs, a thigh on
// the other leg), less and less up to kCoverReach.
constexpr double kCoverFull = 0.1, kCoverReach = 0.2;

bool is_foot_role(int32_t role) {
  return role == SEAT_ROLE_FOOT_L || role == SEAT_ROLE_FOOT_R || role == SEAT_ROLE_TOES_L ||
         role == SEAT_ROLE_TOES_R;
}

// Skinning-weighted stiffness of the supported roles (0 where every role of
// the vertex is switched off), and the weight share that belongs to the feet.
void vertex_stiffness_and_foot_share(const PosedBody& body, const ImportanceSettings& s, size_t v,
                                     double& stiffness, double& foot_share) {
  stiffness = 0;
  foot_share = 0;
  for (uint64_t k = body.influence_begin[v]; k < body.influence_begin[v + 1]; ++k) {
    const Influence& influence = body.influences[k];
    const int32_t role = body.joints[influence.joint].role;
    stiffness += influence.weight * s.stiffness[role];
    if (is_foot_role(role)) foot_share += influence.weight;
  }
}

// The tangent basis comes from a fixed world axis projected onto the tangent
// plane, so neighbouring vertices get nearly the same friction pyramid (a
// per-vertex random basis would make the K-edge approximation noisy).
void tangent_basis(const Eigen::Vector3d& m, Eigen::Vector3d& t1, Eigen::Vector3d& t2) {
  const Eigen::Vector3d reference =
      std::abs(m.z()) < 0.7 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  t1 = (reference - reference.dot(m) * m).normalized();
  t2 = m.cross(t1);
}

// A share per point: 0 for a part of the body nearer than kCoverFull in
// front of it, growing to 1 at kCoverReach and beyond.
std::vector<double> cover_shares(const PosedBody& body, const SupportCandidates& out,
                                 const Progress& progress) {
  std::vector<uint8_t> ask = filled_checked<uint8_t>(body.positions.size(), 0, progress);
  for (const SupportPoint& p : out.points)
    ask[p.vertex] = p.direction == -body.normals[p.vertex] ? 1 : 0;
  const std::vector<double> distance = distance_to_body(body, ask, kCoverReach, progress);
  std::vector<double> share;
  share.reserve(out.points.size());
  progress.check();
  for (const SupportPoint& p : out.points) {
    progress.check_every(share.size());
    share.push_back(
        std::clamp((distance[p.vertex] - kCoverFull) / (kCoverReach - kCoverFull), 0.0, 1.0));
  }
  return share;
}

// The floor's points push straight up from below the soles and are never
// covered; the others keep their cover share of their stiffness, in order,
// in place (a second array of points is the stage's largest allocation and
// free: docs/cancel.md, "Fresh memory").
void soften_covered_points(const PosedBody& body, SupportCandidates& out,
                           const Progress& progress) {
  const std::vector<double> share = cover_shares(body, out, progress);
  size_t kept = 0;
  for (size_t i = 0; i < out.points.size(); ++i) {
    progress.check_every(i);
    if (share[i] <= 0) continue;
    out.points[kept] = out.points[i];
    out.points[kept].stiffness *= share[i];
    ++kept;
  }
  out.points.resize(kept);
}

}  // namespace

SupportCandidates select_support_candidates(const PosedBody& body, const ImportanceSettings& s,
                                            const Progress& progress) {
  SupportCandidates out;
  out.vertex_area = vertex_areas(body.positions, body.triangles, progress);
  const size_t n = body.positions.size();
  assign_checked(out.vertex_stiffness, n, 0.0, progress);

  // The floor carries the feet at their lowest vertex (docs/importance.md).
  double floor_z = std::numeric_limits<double>::infinity();
  std::vector<double> foot_share = filled_checked(n, 0.0, progress);
  for (size_t v = 0; v < n; ++v) {
    progress.check_every(v);
    vertex_stiffness_and_foot_share(body, s, v, out.vertex_stiffness[v], foot_share[v]);
    if (foot_share[v] > 0.5) floor_z = std::min(floor_z, body.positions[v].z());
    out.supportable_vertices += out.vertex_stiffness[v] > 0 && out.vertex_area[v] > 0;
  }

  const Eigen::Vector3d& centre = body.stats.centre_of_mass;
  out.points.reserve(out.supportable_vertices);
  for (size_t v = 0; v < n; ++v) {
    progress.check_every(v);
    const double k = out.vertex_stiffness[v];
    if (!(k > 0) || !(out.vertex_area[v] > 0)) continue;
    SupportPoint p;
    p.vertex = static_cast<uint32_t>(v);
    p.lever = body.positions[v] - centre;
    p.stiffness = k;
    const Eigen::Vector3d& normal = body.normals[v];
    if (s.floor && foot_share[v] > 0.5) {
      // On the floor only the sole's projected area touches, pushed straight up.
      if (body.positions[v].z() > floor_z + s.floor_band || !(normal.z() < 0)) continue;
      p.direction = Eigen::Vector3d::UnitZ();
      p.area = out.vertex_area[v] * -normal.z();
    } else {
      p.direction = -normal;
      if (p.direction.z() < s.support_cone_cos) continue;
      // The person faces -X, so +X pushes them backwards: only from in front.
      if (!s.front_support && p.direction.x() > kFrontCos) continue;
      p.area = out.vertex_area[v];
    }
    tangent_basis(p.direction, p.tangent1, p.tangent2);
    out.points.push_back(p);
  }
  if (!s.through_body) soften_covered_points(body, out, progress);

  if (out.supportable_vertices == 0) {
    fail(SEAT_ERR_UNSUPPORTABLE,
         "no vertex may be supported: supported_roles switches off every role this "
         "body's skinning weights use");
  }
  if (out.points.empty()) {
    fail(SEAT_ERR_UNSUPPORTABLE,
         "none of the %llu vertices of the supported roles faces the support: no "
         "support direction lies within support_cone_deg of up",
         static_cast<unsigned long long>(out.supportable_vertices));
  }
  return out;
}

}  // namespace seat
