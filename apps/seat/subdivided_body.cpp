#include "subdivided_body.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>
#include <utility>
#include <vector>

#include "fixture_reader.h"

namespace seat_app {
namespace {

// The mean of two weight rows of `k` influences, its largest k kept and
// scaled to sum 1, appended to the body's rows.
void append_mean_row(BodyArrays& body, uint32_t a, uint32_t b) {
  const uint32_t k = body.influences;
  std::vector<std::pair<double, int32_t>> merged;
  for (uint32_t end : {a, b}) {
    for (uint32_t i = 0; i < k; ++i) {
      const int32_t joint = body.influence_joints[end * k + i];
      const double w = 0.5 * body.influence_weights[end * k + i];
      if (joint < 0 || w <= 0) continue;
      auto same = std::find_if(merged.begin(), merged.end(),
                               [joint](const auto& m) { return m.second == joint; });
      if (same == merged.end()) {
        merged.push_back({w, joint});
      } else {
        same->first += w;
      }
    }
  }
  std::sort(merged.begin(), merged.end(), [](const auto& x, const auto& y) {
    return x.first != y.first ? x.first > y.first : x.second < y.second;
  });
  if (merged.size() > k) merged.resize(k);
  double sum = 0;
  for (const auto& m : merged) sum += m.first;
  for (uint32_t i = 0; i < k; ++i) {
    const bool used = i < merged.size() && sum > 0;
    body.influence_joints.push_back(used ? merged[i].second : -1);
    body.influence_weights.push_back(used ? merged[i].first / sum : 0.0);
  }
}

// The vertex at the midpoint of edge (a, b), made once per edge.
uint32_t midpoint(BodyArrays& body, std::unordered_map<uint64_t, uint32_t>& made, uint32_t a,
                  uint32_t b) {
  const uint64_t key = (static_cast<uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
  auto found = made.find(key);
  if (found != made.end()) return found->second;
  const uint32_t v = static_cast<uint32_t>(body.positions.size() / 3);
  for (int c = 0; c < 3; ++c) {
    body.positions.push_back(0.5 * (body.positions[3 * a + c] + body.positions[3 * b + c]));
  }
  append_mean_row(body, a, b);
  made.emplace(key, v);
  return v;
}

void subdivide_once(BodyArrays& body) {
  std::unordered_map<uint64_t, uint32_t> made;
  made.reserve(body.triangles.size());
  std::vector<uint32_t> split;
  split.reserve(4 * body.triangles.size());
  for (size_t t = 0; t + 2 < body.triangles.size(); t += 3) {
    const uint32_t a = body.triangles[t], b = body.triangles[t + 1], c = body.triangles[t + 2];
    const uint32_t ab = midpoint(body, made, a, b), bc = midpoint(body, made, b, c),
                   ca = midpoint(body, made, c, a);
    split.insert(split.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
  }
  body.triangles = std::move(split);
}

}  // namespace

void subdivide_body(BodyArrays& body, int levels) {
  body.normals.clear();
  for (int level = 0; level < levels; ++level) subdivide_once(body);
}

seat_status_t create_body_from_arrays(seat_context_t* ctx, const BodyArrays& body,
                                      seat_body_t** out) {
  seat_body_desc_t d;
  seat_body_desc_init(&d);
  const size_t v = body.positions.size() / 3, j = body.joints.size();
  d.positions = seat_array_view(body.positions.data(), v, SEAT_SCALAR_F64, 3);
  d.triangles =
      seat_array_view(body.triangles.data(), body.triangles.size() / 3, SEAT_SCALAR_U32, 3);
  d.skin_weights = seat_array_view(body.influence_weights.data(), v, SEAT_SCALAR_F64,
                                   static_cast<int32_t>(body.influences));
  d.skin_joints = seat_array_view(body.influence_joints.data(), v, SEAT_SCALAR_I32,
                                  static_cast<int32_t>(body.influences));
  // The joints' fields, read in place through a stride.
  const seat_joint_t* joints = body.joints.data();
  const uint64_t stride = sizeof(seat_joint_t);
  d.joint_parents = seat_array_view(&joints->parent, j, SEAT_SCALAR_I32, 1);
  d.joint_roles = seat_array_view(&joints->role, j, SEAT_SCALAR_I32, 1);
  d.joint_heads = seat_array_view(joints->head, j, SEAT_SCALAR_F64, 3);
  d.joint_tails = seat_array_view(joints->tail, j, SEAT_SCALAR_F64, 3);
  for (seat_array_t* a : {&d.joint_parents, &d.joint_roles, &d.joint_heads, &d.joint_tails}) {
    a->stride_bytes = stride;
  }
  d.mass_kg = body.stats.mass_kg;
  return seat_body_create(ctx, &d, out);
}

}  // namespace seat_app
