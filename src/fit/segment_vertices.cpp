// A segment's relevant and collision vertices (thesis 4.2.3, eq. 4.1-4.3; 4.3.2).
#include "fit/segment_vertices.h"

#include <algorithm>
#include <limits>

#include "core/numeric.h"

namespace seat {

double role_weight(const PosedBody& body, size_t v, uint32_t mask) {
  double w = 0;
  for (uint64_t i = body.influence_begin[v]; i < body.influence_begin[v + 1]; ++i) {
    const Influence& in = body.influences[i];
    const int32_t role = body.joints[in.joint].role;
    if (role >= 0 && role < 32 && (mask & (1u << role))) w += in.weight;
  }
  return w;
}

std::vector<uint32_t> relevant_vertices(const BodyIndex& index, uint32_t mask,
                                        const Eigen::Vector3d& support, double facing_cos) {
  std::vector<uint32_t> out;
  const PosedBody& body = *index.body;
  for (size_t v = 0; v < body.positions.size(); ++v) {
    check_cancel_every(index.progress, v);
    if (weight_of(index, v) > index.importance_floor &&
        -body.normals[v].dot(support) >= facing_cos &&
        role_weight(body, v, mask) > index.skin_threshold) {
      out.push_back(static_cast<uint32_t>(v));
    }
  }
  return out;
}

Selection select_relevant(const BodyIndex& index, uint32_t mask, const Eigen::Vector3d& support,
                          double total_importance) {
  Selection sel;
  sel.ids = relevant_vertices(index, mask, support, kFacingCos);
  double weight = 0;
  for (uint32_t v : sel.ids) weight += weight_of(index, v);
  if (sel.ids.size() >= kRansacMinVertices && weight >= kRansacMinShare * total_importance) {
    return sel;
  }
  BodyIndex any = index;
  any.importance_floor = -1;
  sel.ids = relevant_vertices(any, mask, support, kFacingCos);
  if (sel.ids.empty()) sel.ids = relevant_vertices(any, mask, support, -1.0);
  sel.weak = true;
  return sel;
}

std::vector<uint32_t> collision_vertices(const BodyIndex& index, uint32_t mask) {
  std::vector<uint32_t> out;
  const PosedBody& body = *index.body;
  for (size_t v = 0; v < body.positions.size(); ++v) {
    check_cancel_every(index.progress, v);
    if (role_weight(body, v, mask) > 0) out.push_back(static_cast<uint32_t>(v));
  }
  return out;
}

Eigen::Vector3d reference_normal(const BodyIndex& index, const std::vector<uint32_t>& ids) {
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero(), plain = Eigen::Vector3d::Zero();
  for (uint32_t v : ids) {
    weighted += weight_of(index, v) * index.body->normals[v];
    plain += index.body->normals[v];
  }
  if (weighted.norm() > kNoDirection) return -weighted.normalized();
  if (plain.norm() > kNoDirection) return -plain.normalized();
  return Eigen::Vector3d::UnitZ();
}

SegmentPoints make_segment_points(const BodyIndex& index, const std::vector<uint32_t>& relevant,
                                  const std::vector<uint32_t>& collision, const Eigen::Vector3d& up,
                                  const Eigen::Vector3d& side, double margin,
                                  double trim_fraction) {
  SegmentPoints p;
  const PosedBody& body = *index.body;
  double ulo = std::numeric_limits<double>::infinity(), uhi = -ulo, slo = ulo, shi = -ulo;
  for (uint32_t v : relevant) {
    const Eigen::Vector3d& x = body.positions[v];
    p.relevant.push_back(x);
    p.weight.push_back(weight_of(index, v));
    p.relevant_softness.push_back((*index.softness)[v]);
    p.total_weight += weight_of(index, v);
    ulo = std::min(ulo, x.dot(up));
    uhi = std::max(uhi, x.dot(up));
    slo = std::min(slo, x.dot(side));
    shi = std::max(shi, x.dot(side));
  }
  // Along the part the footprint stops short of its ends, where the next
  // part's blended skin bends away (the calf below the knee, the buttock
  // behind the thigh): the face ends at the row line before them, and the
  // grid's repair pass (penetration_repair.h) handles what remains.
  const double trim = trim_fraction * std::max(0.0, uhi - ulo);
  check_cancel(index.progress);
  for (uint32_t v : collision) {
    const Eigen::Vector3d& x = body.positions[v];
    const double u = x.dot(up), s = x.dot(side);
    if (u < ulo + trim || u > uhi - trim || s < slo - margin || s > shi + margin) continue;
    p.collision.push_back(x);
    p.collision_softness.push_back((*index.softness)[v]);
  }
  p.reference = reference_normal(index, relevant);
  return p;
}

int32_t joint_of_role(const PosedBody& body, int32_t role) {
  for (size_t j = 0; j < body.joints.size(); ++j) {
    if (body.joints[j].role == role) return static_cast<int32_t>(j);
  }
  return -1;
}

Eigen::Vector3d bone_direction(const PosedBody& body, int32_t role) {
  const int32_t j = joint_of_role(body, role);
  if (j < 0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d d = body.joints[j].tail - body.joints[j].head;
  return d.norm() > kNoDirection ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::Zero();
}

Eigen::Vector3d joint_head(const PosedBody& body, int32_t role) {
  const int32_t j = joint_of_role(body, role);
  return j < 0 ? Eigen::Vector3d::Zero() : body.joints[j].head;
}

}  // namespace seat
