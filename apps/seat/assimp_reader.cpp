#include "assimp_reader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include "bvh.h"
#include "fixture_reader.h"

namespace seat_app {
namespace {

// ---------------------------------------------------------------------------
// The scene graph: every node with its global transform, parents first.

struct SceneNodes {
  std::vector<const aiNode*> order;  // depth-first
  std::unordered_map<const aiNode*, aiMatrix4x4> global;
};

void collect_nodes(const aiNode* node, const aiMatrix4x4& parent, SceneNodes& out) {
  const aiMatrix4x4 global = parent * node->mTransformation;
  out.order.push_back(node);
  out.global[node] = global;
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect_nodes(node->mChildren[c], global, out);
}

std::array<double, 3> translation_of(const aiMatrix4x4& m) { return {m.a4, m.b4, m.c4}; }

std::array<double, 3> transform_point(const aiMatrix4x4& m, const aiVector3D& p) {
  const aiVector3D q = m * p;
  return {q.x, q.y, q.z};
}

std::array<double, 3> transform_direction(const aiMatrix4x4& m, const aiVector3D& d) {
  return {m.a1 * d.x + m.a2 * d.y + m.a3 * d.z, m.b1 * d.x + m.b2 * d.y + m.b3 * d.z,
          m.c1 * d.x + m.c2 * d.y + m.c3 * d.z};
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// ---------------------------------------------------------------------------
// The skeleton: which nodes are joints, and their roles.

struct SkeletonShape {
  std::set<const aiNode*> bones;           // nodes that skin a vertex
  std::set<const aiNode*> above_bones;     // strict ancestors of a bone
  std::set<const aiNode*> mesh_ancestors;  // the skinned meshes' nodes and their ancestors
};

bool has_bone_below(const SkeletonShape& s, const aiNode* n) { return s.above_bones.count(n) > 0; }

bool has_bone_above(const SkeletonShape& s, const aiNode* n) {
  for (const aiNode* p = n->mParent; p; p = p->mParent)
    if (s.bones.count(p)) return true;
  return false;
}

SkeletonShape skeleton_shape(const aiScene* scene, const SceneNodes& nodes,
                             const std::string& path) {
  SkeletonShape s;
  for (const aiNode* node : nodes.order) {
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
      if (!mesh->HasBones()) continue;
      for (const aiNode* p = node; p; p = p->mParent) s.mesh_ancestors.insert(p);
      for (unsigned b = 0; b < mesh->mNumBones; ++b) {
        const aiNode* bone = scene->mRootNode->FindNode(mesh->mBones[b]->mName);
        if (!bone) {
          throw std::runtime_error(path + ": bone \"" + mesh->mBones[b]->mName.C_Str() +
                                   "\" has no node in the scene");
        }
        s.bones.insert(bone);
      }
    }
  }
  if (s.bones.empty()) throw std::runtime_error(path + ": no skinned mesh (no bones with weights)");
  for (const aiNode* bone : s.bones)
    for (const aiNode* p = bone->mParent; p; p = p->mParent) s.above_bones.insert(p);
  return s;
}

// Nodes that may be joints or end nodes: what a role table is chosen by.
bool skeleton_candidate(const SkeletonShape& s, const aiNode* n, const aiNode* root) {
  if (s.bones.count(n)) return true;
  if (has_bone_below(s, n)) return n != root && !s.mesh_ancestors.count(n);
  return n->mParent && s.bones.count(n->mParent) && n->mNumMeshes == 0;
}

std::vector<std::string> model_role_tables() {
  std::vector<std::string> tables = builtin_role_tables();
  tables.push_back("seat");
  return tables;
}

// "auto": the table that names the most candidate nodes (the first of a tie,
// with a note, since tied tables read the same names).
std::string choose_role_table(const std::string& requested, const SkeletonShape& s,
                              const SceneNodes& nodes, const aiNode* root, const std::string& path,
                              std::vector<std::string>& notes) {
  const std::vector<std::string> tables = model_role_tables();
  if (requested != "auto") {
    if (std::find(tables.begin(), tables.end(), requested) == tables.end()) {
      throw std::runtime_error("--model-roles " + requested +
                               ": not a table (auto, cmu, makehuman, mixamo, seat)");
    }
    return requested;
  }
  std::string best;
  int best_count = 0;
  std::vector<std::string> tied;
  for (const std::string& table : tables) {
    int count = 0;
    for (const aiNode* n : nodes.order) {
      if (skeleton_candidate(s, n, root) && builtin_role(table, n->mName.C_Str()) >= 0) ++count;
    }
    if (count > best_count) {
      best = table;
      best_count = count;
      tied = {table};
    } else if (count == best_count && count > 0) {
      tied.push_back(table);
    }
  }
  if (best.empty()) {
    throw std::runtime_error(path + ": no role table knows its bone names (--model-roles TABLE)");
  }
  if (tied.size() > 1) {
    std::string names;
    for (const std::string& t : tied) names += (names.empty() ? "" : ", ") + t;
    notes.push_back(path + ": the role tables " + names + " each name " +
                    std::to_string(best_count) + " bones; using " + best +
                    " (--model-roles picks another)");
  }
  return best;
}

struct Skeleton {
  std::vector<const aiNode*> joints;  // parents first
  std::unordered_map<const aiNode*, int32_t> index;
};

Skeleton pick_joints(const SkeletonShape& s, const SceneNodes& nodes, const aiNode* root,
                     const std::string& table) {
  Skeleton k;
  for (const aiNode* n : nodes.order) {
    const bool joint = s.bones.count(n) || (has_bone_below(s, n) && has_bone_above(s, n)) ||
                       (has_bone_below(s, n) && n != root && !s.mesh_ancestors.count(n) &&
                        builtin_role(table, n->mName.C_Str()) > SEAT_ROLE_OTHER);
    if (!joint) continue;
    k.index[n] = static_cast<int32_t>(k.joints.size());
    k.joints.push_back(n);
  }
  return k;
}

int32_t parent_joint(const Skeleton& k, const aiNode* n) {
  for (const aiNode* p = n->mParent; p; p = p->mParent) {
    const auto it = k.index.find(p);
    if (it != k.index.end()) return it->second;
  }
  return -1;
}

bool leads_to_head_role(const aiNode* n, const std::string& table) {
  if (builtin_role(table, n->mName.C_Str()) == SEAT_ROLE_HEAD) return true;
  for (unsigned c = 0; c < n->mNumChildren; ++c)
    if (leads_to_head_role(n->mChildren[c], table)) return true;
  return false;
}

bool trunk_role(int32_t role) {
  return role == SEAT_ROLE_PELVIS || role == SEAT_ROLE_SPINE_LOWER ||
         role == SEAT_ROLE_SPINE_MIDDLE || role == SEAT_ROLE_SPINE_UPPER || role == SEAT_ROLE_NECK;
}

// A child node away from the head (trunk joints: the child leading to the
// head); else half the parent bone again, continued; else the head itself.
std::array<double, 3> tail_of(const aiNode* n, int32_t role, const std::array<double, 3>& head,
                              const std::array<double, 3>* parent_head, const SceneNodes& nodes,
                              const std::string& table) {
  constexpr double kSamePlace = 1e-9;
  const aiNode* chosen = nullptr;
  for (unsigned c = 0; c < n->mNumChildren; ++c) {
    const aiNode* child = n->mChildren[c];
    if (distance(translation_of(nodes.global.at(child)), head) <= kSamePlace) continue;
    if (trunk_role(role) && leads_to_head_role(child, table)) {
      chosen = child;
      break;
    }
    if (!chosen) chosen = child;
  }
  if (chosen) return translation_of(nodes.global.at(chosen));
  if (!parent_head) return head;
  std::array<double, 3> tail;
  for (int i = 0; i < 3; ++i) tail[i] = head[i] + 0.5 * (head[i] - (*parent_head)[i]);
  return tail;
}

void check_required_roles(const ModelBody& m, const std::string& path) {
  const int32_t required[] = {SEAT_ROLE_PELVIS, SEAT_ROLE_THIGH_L, SEAT_ROLE_THIGH_R,
                              SEAT_ROLE_SHIN_L, SEAT_ROLE_SHIN_R,  SEAT_ROLE_FOOT_L,
                              SEAT_ROLE_FOOT_R};
  auto has = [&m](int32_t role) {
    return std::find(m.roles.begin(), m.roles.end(), role) != m.roles.end();
  };
  std::string missing;
  for (int32_t role : required)
    if (!has(role)) missing += std::string(missing.empty() ? "" : ", ") + role_text(role);
  if (!has(SEAT_ROLE_SPINE_LOWER) && !has(SEAT_ROLE_SPINE_MIDDLE) && !has(SEAT_ROLE_SPINE_UPPER))
    missing += std::string(missing.empty() ? "" : ", ") + "a spine role";
  if (missing.empty()) return;
  std::string unmapped;
  for (size_t j = 0; j < m.roles.size(); ++j) {
    if (m.roles[j] != SEAT_ROLE_OTHER) continue;
    unmapped += (unmapped.empty() ? "" : ", ") + m.joint_names[j];
  }
  throw std::runtime_error(
      path + ": no bone for the required roles " + missing + " with the " + m.role_table +
      " role table; unmapped bones: " + (unmapped.empty() ? "none" : unmapped) +
      " (--model-roles picks another table)");
}

void fill_joints(const Skeleton& k, const SceneNodes& nodes, const std::string& table,
                 ModelBody& m) {
  for (const aiNode* n : k.joints) {
    m.joint_names.push_back(n->mName.C_Str());
    m.parents.push_back(parent_joint(k, n));
    m.roles.push_back(std::max<int32_t>(SEAT_ROLE_OTHER, builtin_role(table, n->mName.C_Str())));
  }
  for (size_t j = 0; j < k.joints.size(); ++j) {
    const std::array<double, 3> head = translation_of(nodes.global.at(k.joints[j]));
    std::array<double, 3> parent_head{};
    const bool has_parent = m.parents[j] >= 0;
    if (has_parent) parent_head = translation_of(nodes.global.at(k.joints[m.parents[j]]));
    const std::array<double, 3> tail =
        tail_of(k.joints[j], m.roles[j], head, has_parent ? &parent_head : nullptr, nodes, table);
    m.heads.insert(m.heads.end(), head.begin(), head.end());
    m.tails.insert(m.tails.end(), tail.begin(), tail.end());
  }
}

// ---------------------------------------------------------------------------
// The skin: every mesh's vertices posed and merged, welded by position.

struct SkinVertex {
  std::array<double, 3> position, normal;
  std::vector<std::pair<int32_t, double>> weights;  // (joint, weight), largest first
};

struct Skin {
  std::vector<SkinVertex> vertices;
  std::vector<uint32_t> triangles;
  bool normals = true;
  size_t unweighted = 0;              // vertices given to their nearest joint
  std::vector<std::string> left_out;  // meshes with no bones and no joint above them
};

int32_t nearest_joint(const ModelBody& m, const std::array<double, 3>& p) {
  int32_t best = 0;
  double best_d = INFINITY;
  for (size_t j = 0; j < m.roles.size(); ++j) {
    const double d = distance(p, {m.heads[3 * j], m.heads[3 * j + 1], m.heads[3 * j + 2]});
    if (d < best_d) {
      best_d = d;
      best = static_cast<int32_t>(j);
    }
  }
  return best;
}

void append_triangles(const aiMesh* mesh, uint32_t first, Skin& skin) {
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    const aiFace& face = mesh->mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines were sorted out
    for (int c = 0; c < 3; ++c) skin.triangles.push_back(first + face.mIndices[c]);
  }
}

// Linear blend skinning by the bones' offset matrices (mesh space to bone
// space at bind time) and the bone nodes' global transforms (the file's pose).
void append_skinned_mesh(const aiMesh* mesh, const aiMatrix4x4& mesh_node, const Skeleton& k,
                         const SceneNodes& nodes, const ModelBody& m, Skin& skin) {
  const uint32_t first = static_cast<uint32_t>(skin.vertices.size());
  std::vector<std::vector<std::pair<unsigned, double>>> influences(mesh->mNumVertices);
  std::vector<aiMatrix4x4> skinning(mesh->mNumBones);
  std::vector<int32_t> bone_joint(mesh->mNumBones);
  for (unsigned b = 0; b < mesh->mNumBones; ++b) {
    const aiBone* bone = mesh->mBones[b];
    const aiNode* node = nodes.order.front()->FindNode(bone->mName);
    skinning[b] = nodes.global.at(node) * bone->mOffsetMatrix;
    bone_joint[b] = k.index.at(node);
    for (unsigned w = 0; w < bone->mNumWeights; ++w) {
      const aiVertexWeight& vw = bone->mWeights[w];
      if (vw.mVertexId < mesh->mNumVertices && vw.mWeight > 0)
        influences[vw.mVertexId].push_back({b, vw.mWeight});
    }
  }
  skin.normals = skin.normals && mesh->HasNormals();
  for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
    SkinVertex out{};
    double sum = 0;
    for (const auto& [b, w] : influences[v]) sum += w;
    const aiVector3D n = mesh->HasNormals() ? mesh->mNormals[v] : aiVector3D(0, 0, 0);
    if (sum <= 0) {
      out.position = transform_point(mesh_node, mesh->mVertices[v]);
      out.normal = transform_direction(mesh_node, n);
      out.weights = {{nearest_joint(m, out.position), 1.0}};
      ++skin.unweighted;
    } else {
      for (const auto& [b, w] : influences[v]) {
        const std::array<double, 3> p = transform_point(skinning[b], mesh->mVertices[v]);
        const std::array<double, 3> d = transform_direction(skinning[b], n);
        for (int i = 0; i < 3; ++i) {
          out.position[i] += w / sum * p[i];
          out.normal[i] += w / sum * d[i];
        }
        out.weights.push_back({bone_joint[b], w / sum});
      }
    }
    std::sort(out.weights.begin(), out.weights.end(),
              [](const auto& a, const auto& b) { return a.second > b.second; });
    skin.vertices.push_back(std::move(out));
  }
  append_triangles(mesh, first, skin);
}

// A mesh without bones moves with the joint it hangs under (an eye under the head).
void append_rigid_mesh(const aiMesh* mesh, const aiNode* node, const aiMatrix4x4& global,
                       const Skeleton& k, Skin& skin) {
  int32_t joint = -1;
  for (const aiNode* p = node; p && joint < 0; p = p->mParent) {
    const auto it = k.index.find(p);
    if (it != k.index.end()) joint = it->second;
  }
  if (joint < 0) {
    skin.left_out.push_back(mesh->mName.length ? mesh->mName.C_Str() : node->mName.C_Str());
    return;
  }
  const uint32_t first = static_cast<uint32_t>(skin.vertices.size());
  skin.normals = skin.normals && mesh->HasNormals();
  for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
    SkinVertex out{};
    out.position = transform_point(global, mesh->mVertices[v]);
    if (mesh->HasNormals()) out.normal = transform_direction(global, mesh->mNormals[v]);
    out.weights = {{joint, 1.0}};
    skin.vertices.push_back(std::move(out));
  }
  append_triangles(mesh, first, skin);
}

Skin gather_skin(const aiScene* scene, const SceneNodes& nodes, const Skeleton& k,
                 const ModelBody& m) {
  Skin skin;
  std::set<unsigned> skinned_done;  // a skinned mesh is placed by its bones, once
  for (const aiNode* node : nodes.order) {
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      const unsigned index = node->mMeshes[i];
      const aiMesh* mesh = scene->mMeshes[index];
      if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
      if (!mesh->HasBones()) {
        append_rigid_mesh(mesh, node, nodes.global.at(node), k, skin);
      } else if (skinned_done.insert(index).second) {
        append_skinned_mesh(mesh, nodes.global.at(node), k, nodes, m, skin);
      }
    }
  }
  return skin;
}

// Welds vertices at exactly the same position (the copies exporters make
// along UV and normal seams), summing their normals, so the skin is closed.
void weld_into(const Skin& skin, ModelBody& m) {
  std::map<std::array<double, 3>, uint32_t> first_at;
  std::vector<uint32_t> remap(skin.vertices.size());
  std::vector<const SkinVertex*> kept;
  std::vector<std::array<double, 3>> normal_sums;
  for (size_t v = 0; v < skin.vertices.size(); ++v) {
    const SkinVertex& sv = skin.vertices[v];
    const auto [it, added] = first_at.emplace(sv.position, static_cast<uint32_t>(kept.size()));
    if (added) {
      kept.push_back(&sv);
      normal_sums.push_back({0, 0, 0});
    }
    remap[v] = it->second;
    for (int i = 0; i < 3; ++i) normal_sums[it->second][i] += sv.normal[i];
  }
  size_t width = 1;
  for (const SkinVertex* sv : kept) width = std::max(width, sv->weights.size());
  m.influences = static_cast<int>(width);
  bool normals = skin.normals;
  for (size_t v = 0; v < kept.size(); ++v) {
    m.positions.insert(m.positions.end(), kept[v]->position.begin(), kept[v]->position.end());
    const std::array<double, 3>& n = normal_sums[v];
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    normals = normals && length > 0 && std::isfinite(length);
    if (normals) m.normals.insert(m.normals.end(), {n[0] / length, n[1] / length, n[2] / length});
    for (size_t i = 0; i < width; ++i) {
      const bool given = i < kept[v]->weights.size();
      m.influence_joints.push_back(given ? kept[v]->weights[i].first : -1);
      m.influence_weights.push_back(given ? kept[v]->weights[i].second : 0.0);
    }
  }
  if (!normals) m.normals.clear();
  m.triangles.reserve(skin.triangles.size());
  for (uint32_t t : skin.triangles) m.triangles.push_back(remap[t]);
}

// ---------------------------------------------------------------------------
// Units and axes.

std::string lower_extension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

int32_t axis_code(int axis, int sign) {
  if (axis < 0 || axis > 2) return 0;
  return static_cast<int32_t>(SEAT_AXIS_POS_X + 2 * axis + (sign < 0 ? 1 : 0));
}

// FBX states its axes in the global settings, which assimp passes on as
// metadata; glTF and (after assimp's conversion) DAE are Y up, facing +Z.
void read_axes(const aiScene* scene, const std::string& path, ModelBody& m) {
  if (lower_extension(path) != "fbx" || !scene->mMetaData) return;
  int up = 1, up_sign = 1, front = 2, front_sign = 1;
  const aiMetadata& meta = *scene->mMetaData;
  if (!meta.Get("UpAxis", up) || !meta.Get("FrontAxis", front)) return;
  meta.Get("UpAxisSign", up_sign);
  meta.Get("FrontAxisSign", front_sign);
  if (up == front) {
    m.notes.push_back(path + ": UpAxis and FrontAxis agree; reading it as Y up, facing +Z");
    return;
  }
  m.up_axis = axis_code(up, up_sign);
  m.forward_axis = axis_code(front, front_sign);
}

// A body whose size no human has in the file's units is read in the common
// unit that makes it about 1.5 m across, the size of a seated adult.
void check_units(const std::string& path, ModelBody& m) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t i = 0; i < m.positions.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], m.positions[i]);
    hi[i % 3] = std::max(hi[i % 3], m.positions[i]);
  }
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  auto plausible = [extent](double units_per_metre) {
    const double metres = extent / units_per_metre;
    return metres >= 0.5 && metres <= 2.6;
  };
  if (!(extent > 0) || plausible(m.units_per_metre)) return;
  const std::pair<double, const char*> units[] = {{1, "metres"},
                                                  {10, "decimetres"},
                                                  {100, "centimetres"},
                                                  {1000, "millimetres"},
                                                  {39.37, "inches"}};
  const std::pair<double, const char*>* best = nullptr;
  for (const auto& u : units) {
    if (!plausible(u.first)) continue;
    if (!best || std::fabs(std::log(extent / u.first / 1.5)) <
                     std::fabs(std::log(extent / best->first / 1.5))) {
      best = &u;
    }
  }
  if (!best) return;  // seat_body_create names the size
  m.units_per_metre = best->first;
  m.notes.push_back(path + ": the body is " + std::to_string(extent) +
                    " file units across; reading them as " + best->second);
}

std::string stem_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

}  // namespace

ModelBody read_model(const std::string& path, const std::string& role_table) {
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  importer.SetPropertyBool(AI_CONFIG_FBX_CONVERT_TO_M, true);
  // DAE ids are escaped names ("mixamorigwHips" for "mixamorig:Hips"): read the names
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES, true);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) {
    throw std::runtime_error(path + ": " + importer.GetErrorString());
  }
  ModelBody m;
  m.name = stem_of(path);
  SceneNodes nodes;
  collect_nodes(scene->mRootNode, aiMatrix4x4(), nodes);
  const SkeletonShape shape = skeleton_shape(scene, nodes, path);
  m.role_table = choose_role_table(role_table, shape, nodes, scene->mRootNode, path, m.notes);
  const Skeleton skeleton = pick_joints(shape, nodes, scene->mRootNode, m.role_table);
  fill_joints(skeleton, nodes, m.role_table, m);
  check_required_roles(m, path);
  const Skin skin = gather_skin(scene, nodes, skeleton, m);
  if (skin.triangles.empty()) throw std::runtime_error(path + ": no triangles");
  weld_into(skin, m);
  if (skin.unweighted > 0) {
    m.notes.push_back(path + ": " + std::to_string(skin.unweighted) +
                      " vertices had no skinning weight; each follows its nearest joint");
  }
  for (const std::string& mesh : skin.left_out)
    m.notes.push_back(path + ": mesh \"" + mesh +
                      "\" has no bones and hangs under no joint: left out");
  read_axes(scene, path, m);
  check_units(path, m);
  return m;
}

seat_body_desc_t ModelBody::desc(bool with_normals) const {
  seat_body_desc_t d;
  seat_body_desc_init(&d);
  const size_t v = positions.size() / 3, j = parents.size();
  d.positions = seat_array_view(positions.data(), v, SEAT_SCALAR_F64, 3);
  if (with_normals)
    d.normals = seat_array_view(normals.data(), normals.size() / 3, SEAT_SCALAR_F64, 3);
  d.triangles = seat_array_view(triangles.data(), triangles.size() / 3, SEAT_SCALAR_U32, 3);
  d.skin_weights = seat_array_view(influence_weights.data(), v, SEAT_SCALAR_F64, influences);
  d.skin_joints = seat_array_view(influence_joints.data(), v, SEAT_SCALAR_I32, influences);
  d.joint_parents = seat_array_view(parents.data(), j, SEAT_SCALAR_I32, 1);
  d.joint_roles = seat_array_view(roles.data(), j, SEAT_SCALAR_I32, 1);
  d.joint_heads = seat_array_view(heads.data(), j, SEAT_SCALAR_F64, 3);
  d.joint_tails = seat_array_view(tails.data(), j, SEAT_SCALAR_F64, 3);
  d.units_per_metre = units_per_metre;
  d.up_axis = up_axis;
  d.forward_axis = forward_axis;
  return d;
}

}  // namespace seat_app
