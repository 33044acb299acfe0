#include "gltf_writer.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "gltf_axes.h"

namespace seat_app {
namespace {

// The Mixamo bone of each role (one joint a role, as the manikin has), and
// the end node a leaf bone's tail becomes.
const char* const kMixamoBone[SEAT_ROLE_COUNT] = {
    "Other",        "Hips",         "Spine",         "Spine1",      "Spine2",      "Neck",
    "Head",         "LeftShoulder", "RightShoulder", "LeftArm",     "RightArm",    "LeftForeArm",
    "RightForeArm", "LeftHand",     "RightHand",     "LeftUpLeg",   "RightUpLeg",  "LeftLeg",
    "RightLeg",     "LeftFoot",     "RightFoot",     "LeftToeBase", "RightToeBase"};
static_assert(SEAT_ROLE_COUNT == 23, "a role was appended: give it a Mixamo bone");

std::string end_node_name(int32_t role) {
  switch (role) {
    case SEAT_ROLE_HEAD:
      return "HeadTop_End";
    case SEAT_ROLE_TOES_L:
      return "LeftToe_End";
    case SEAT_ROLE_TOES_R:
      return "RightToe_End";
    case SEAT_ROLE_HAND_L:
      return "LeftHandMiddle4";
    case SEAT_ROLE_HAND_R:
      return "RightHandMiddle4";
    default:
      return std::string(kMixamoBone[role]) + "_End";
  }
}

std::string bone_name(int32_t role, size_t joint) {
  const bool known = role > SEAT_ROLE_OTHER && role < SEAT_ROLE_COUNT;
  return std::string("mixamorig:") + (known ? kMixamoBone[role] : "Other" + std::to_string(joint));
}

std::string base64(const std::vector<uint8_t>& bytes) {
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve(4 * ((bytes.size() + 2) / 3));
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t a = bytes[i], b = i + 1 < bytes.size() ? bytes[i + 1] : 0,
                   c = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const uint32_t triple = (a << 16) | (b << 8) | c;
    out += kDigits[(triple >> 18) & 63];
    out += kDigits[(triple >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(triple >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[triple & 63] : '=';
  }
  return out;
}

// One binary buffer with a view and an accessor per array.
struct Buffer {
  std::vector<uint8_t> bytes;
  nlohmann::json views = nlohmann::json::array(), accessors = nlohmann::json::array();

  template <typename T>
  int add(const std::vector<T>& data, size_t count, const char* type, int component_type,
          nlohmann::json extra = nlohmann::json::object()) {
    while (bytes.size() % 4) bytes.push_back(0);  // accessors need aligned offsets
    const size_t offset = bytes.size(), size = data.size() * sizeof(T);
    bytes.resize(offset + size);
    if (size) std::memcpy(&bytes[offset], data.data(), size);
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}});
    extra["bufferView"] = views.size() - 1;
    extra["count"] = count;
    extra["type"] = type;
    extra["componentType"] = component_type;
    accessors.push_back(extra);
    return static_cast<int>(accessors.size() - 1);
  }
};

constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedInt = 5125;

// The 4 largest influences of each vertex, renormalised (JOINTS_0/WEIGHTS_0).
void skin_arrays(const BodyArrays& b, std::vector<uint16_t>& joints, std::vector<float>& weights) {
  const size_t vertices = b.positions.size() / 3;
  joints.assign(4 * vertices, 0);
  weights.assign(4 * vertices, 0.0f);
  for (size_t v = 0; v < vertices; ++v) {
    std::vector<std::pair<double, int32_t>> row;
    for (uint32_t k = 0; k < b.influences; ++k) {
      const int32_t j = b.influence_joints[v * b.influences + k];
      const double w = b.influence_weights[v * b.influences + k];
      if (j >= 0 && w > 0) row.push_back({w, j});
    }
    std::sort(row.rbegin(), row.rend());
    if (row.size() > 4) row.resize(4);
    double sum = 0;
    for (const auto& r : row) sum += r.first;
    for (size_t k = 0; k < row.size(); ++k) {
      joints[4 * v + k] = static_cast<uint16_t>(row[k].second);
      weights[4 * v + k] = static_cast<float>(row[k].first / sum);
    }
  }
}

nlohmann::json mesh_json(const BodyArrays& b, Buffer& buffer) {
  const size_t vertices = b.positions.size() / 3;
  std::vector<float> positions, normals;
  std::array<float, 3> lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
  for (size_t v = 0; v < vertices; ++v) {
    const std::array<float, 3> p = to_gltf(&b.positions[3 * v]), n = to_gltf(&b.normals[3 * v]);
    positions.insert(positions.end(), p.begin(), p.end());
    normals.insert(normals.end(), n.begin(), n.end());
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  }
  std::vector<uint16_t> joints;
  std::vector<float> weights;
  skin_arrays(b, joints, weights);
  const int position = buffer.add(positions, vertices, "VEC3", kFloat, {{"min", lo}, {"max", hi}});
  const int normal = buffer.add(normals, vertices, "VEC3", kFloat);
  const int joint = buffer.add(joints, vertices, "VEC4", kUnsignedShort);
  const int weight = buffer.add(weights, vertices, "VEC4", kFloat);
  const int indices = buffer.add(b.triangles, b.triangles.size(), "SCALAR", kUnsignedInt);
  const nlohmann::json primitive = {
      {"attributes",
       {{"POSITION", position}, {"NORMAL", normal}, {"JOINTS_0", joint}, {"WEIGHTS_0", weight}}},
      {"indices", indices},
      {"mode", 4}};  // triangles
  return {{"name", "body"}, {"primitives", nlohmann::json::array({primitive})}};
}

// Node 0 holds the mesh; node 1 + j is joint j; end nodes follow. Each joint
// node sits at its head, relative to its parent's head, unrotated, so the
// inverse bind matrices are plain translations.
void add_skeleton(const BodyArrays& b, Buffer& buffer, nlohmann::json& nodes, nlohmann::json& roots,
                  nlohmann::json& skin) {
  const size_t count = b.joints.size();
  std::vector<bool> has_child(count, false);
  for (const seat_joint_t& j : b.joints)
    if (j.parent >= 0) has_child[j.parent] = true;
  std::vector<float> inverse_bind;
  nlohmann::json joint_nodes = nlohmann::json::array();
  for (size_t i = 0; i < count; ++i) {
    const seat_joint_t& j = b.joints[i];
    const std::array<float, 3> head = to_gltf(j.head);
    std::array<float, 3> local = head;
    if (j.parent >= 0) {
      const std::array<float, 3> parent = to_gltf(b.joints[j.parent].head);
      for (int k = 0; k < 3; ++k) local[k] -= parent[k];
    }
    nodes.push_back({{"name", bone_name(j.role, i)}, {"translation", local}});
    joint_nodes.push_back(1 + i);
    const float column_major[16] = {1, 0, 0, 0, 0,        1,        0,        0,
                                    0, 0, 1, 0, -head[0], -head[1], -head[2], 1};
    inverse_bind.insert(inverse_bind.end(), column_major, column_major + 16);
    if (j.parent < 0) roots.push_back(1 + i);
  }
  for (size_t i = 0; i < count; ++i) {
    const seat_joint_t& j = b.joints[i];
    if (j.parent >= 0) nodes[static_cast<size_t>(1 + j.parent)]["children"].push_back(1 + i);
    if (has_child[i]) continue;
    const std::array<float, 3> head = to_gltf(j.head), tail = to_gltf(j.tail);
    const std::array<float, 3> local = {tail[0] - head[0], tail[1] - head[1], tail[2] - head[2]};
    nodes[1 + i]["children"].push_back(nodes.size());
    nodes.push_back({{"name", "mixamorig:" + end_node_name(j.role)}, {"translation", local}});
  }
  skin = {{"joints", joint_nodes},
          {"inverseBindMatrices", buffer.add(inverse_bind, count, "MAT4", kFloat)}};
  if (roots.size() == 1) skin["skeleton"] = roots[0];
}

}  // namespace

bool write_gltf(const std::string& path, const std::string& name, const BodyArrays& b,
                std::string* error) {
  Buffer buffer;
  nlohmann::json nodes = nlohmann::json::array(), roots = nlohmann::json::array(), skin;
  nodes.push_back({{"name", name}, {"mesh", 0}, {"skin", 0}});
  const nlohmann::json mesh = mesh_json(b, buffer);
  add_skeleton(b, buffer, nodes, roots, skin);
  nlohmann::json scene_nodes = nlohmann::json::array({0});
  for (const auto& r : roots) scene_nodes.push_back(r);
  const nlohmann::json gltf = {
      {"asset", {{"version", "2.0"}, {"generator", std::string("seat ") + seat_version_string()}}},
      {"scene", 0},
      {"scenes", nlohmann::json::array({{{"name", name}, {"nodes", scene_nodes}}})},
      {"nodes", nodes},
      {"meshes", nlohmann::json::array({mesh})},
      {"skins", nlohmann::json::array({skin})},
      {"accessors", buffer.accessors},
      {"bufferViews", buffer.views},
      {"buffers", nlohmann::json::array({{{"byteLength", buffer.bytes.size()},
                                          {"uri", "data:application/octet-stream;base64," +
                                                      base64(buffer.bytes)}}})}};
  std::ofstream out(path);
  out << gltf.dump() << "\n";
  if (!out) {
    *error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace seat_app
