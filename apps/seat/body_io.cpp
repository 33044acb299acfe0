#include "body_io.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "render_png.h"

namespace seat_app {

BodyArrays read_body(const seat_body_t* body) {
  BodyArrays b;
  b.stats.struct_size = sizeof b.stats;
  seat_body_stats(body, &b.stats);
  uint64_t n = 0;
  seat_body_copy_positions(body, nullptr, 0, &n);
  b.positions.resize(n);
  b.normals.resize(n);
  seat_body_copy_positions(body, b.positions.data(), n, &n);
  seat_body_copy_normals(body, b.normals.data(), n, &n);
  seat_body_copy_triangles(body, nullptr, 0, &n);
  b.triangles.resize(n);
  seat_body_copy_triangles(body, b.triangles.data(), n, &n);
  seat_body_copy_joints(body, nullptr, 0, &n);
  b.joints.resize(n);
  seat_body_copy_joints(body, b.joints.data(), n, &n);
  b.influences = b.stats.max_influences;
  const uint64_t vertices = b.stats.vertex_count;
  b.influence_joints.resize(vertices * b.influences);
  b.influence_weights.resize(vertices * b.influences);
  seat_body_copy_influences(body, b.influences, b.influence_joints.data(),
                            b.influence_weights.data(), vertices, &n);
  return b;
}

namespace {

bool write_obj(const std::string& path, const std::string& name, const BodyArrays& b) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fprintf(f, "# %s, written by seat %s\no %s\ng body\n", name.c_str(), seat_version_string(),
               name.c_str());
  for (size_t i = 0; i + 2 < b.positions.size(); i += 3) {
    std::fprintf(f, "v %.6f %.6f %.6f\n", b.positions[i], b.positions[i + 1], b.positions[i + 2]);
  }
  for (size_t i = 0; i + 2 < b.normals.size(); i += 3) {
    std::fprintf(f, "vn %.6f %.6f %.6f\n", b.normals[i], b.normals[i + 1], b.normals[i + 2]);
  }
  for (size_t i = 0; i + 2 < b.triangles.size(); i += 3) {
    const unsigned a = b.triangles[i] + 1, c = b.triangles[i + 1] + 1, d = b.triangles[i + 2] + 1;
    std::fprintf(f, "f %u//%u %u//%u %u//%u\n", a, a, c, c, d, d);
  }
  return std::fclose(f) == 0;
}

nlohmann::json vec3(const double* v) { return {v[0], v[1], v[2]}; }

bool write_skeleton(const std::string& path, const std::string& name, const BodyArrays& b) {
  nlohmann::json j;
  j["units"] = "m";
  j["frame"] = "right-handed, Z up, facing -X, left -Y";
  j["name"] = name;
  j["obj"] = name + ".obj";
  j["vertex_count"] = b.stats.vertex_count;
  j["triangle_count"] = b.stats.triangle_count;
  j["mass_kg_estimate"] = b.stats.mass_kg;
  j["volume_m3"] = b.stats.volume;
  j["source"] = {{"tool", std::string("seat ") + seat_version_string()}};
  nlohmann::json joints = nlohmann::json::array();
  for (size_t i = 0; i < b.joints.size(); ++i) {
    const seat_joint_t& jt = b.joints[i];
    joints.push_back({{"name", seat_role_name(jt.role)}, {"role", seat_role_name(jt.role)},
                      {"parent", jt.parent}, {"head", vec3(jt.head)}, {"tail", vec3(jt.tail)}});
  }
  j["joints"] = joints;
  nlohmann::json indices = nlohmann::json::array(), weights = nlohmann::json::array();
  for (size_t v = 0; v < b.stats.vertex_count; ++v) {
    nlohmann::json ji = nlohmann::json::array(), jw = nlohmann::json::array();
    for (uint32_t k = 0; k < b.influences; ++k) {
      const int32_t joint = b.influence_joints[v * b.influences + k];
      if (joint < 0) break;
      ji.push_back(joint);
      jw.push_back(b.influence_weights[v * b.influences + k]);
    }
    indices.push_back(ji);
    weights.push_back(jw);
  }
  j["weights"] = {{"joint_indices", indices}, {"joint_weights", weights}};
  std::ofstream out(path);
  out << j.dump(1) << "\n";
  return static_cast<bool>(out);
}

}  // namespace

bool write_fixture(const std::string& stem, const std::string& name, const BodyArrays& b,
                   std::string* error) {
  if (!write_obj(stem + ".obj", name, b)) {
    *error = "cannot write " + stem + ".obj";
    return false;
  }
  if (!write_skeleton(stem + ".skel.json", name, b)) {
    *error = "cannot write " + stem + ".skel.json";
    return false;
  }
  return true;
}

namespace {

// A colour per role, distinct for left and right: legs warm, arms cool,
// trunk green-grey, head pale.
const uint8_t kRoleColours[SEAT_ROLE_COUNT][3] = {
    {128, 128, 128}, {70, 140, 90},   {90, 160, 100}, {110, 175, 110}, {130, 190, 120},
    {200, 200, 150}, {235, 225, 200}, {60, 90, 170},  {90, 60, 170},   {70, 120, 210},
    {120, 70, 210},  {80, 160, 230},  {160, 80, 230}, {100, 200, 240}, {200, 100, 240},
    {200, 80, 60},   {220, 120, 40},  {220, 110, 90}, {240, 160, 60},  {230, 150, 130},
    {250, 200, 90},  {240, 190, 170}, {250, 230, 120}};

std::vector<uint8_t> role_colours(const BodyArrays& b) {
  const size_t vertices = b.positions.size() / 3;
  std::vector<uint8_t> rgb(3 * vertices);
  for (size_t v = 0; v < vertices; ++v) {
    const int32_t joint = b.influences ? b.influence_joints[v * b.influences] : -1;
    const int32_t role = joint >= 0 ? b.joints[joint].role : SEAT_ROLE_OTHER;
    const uint8_t* c = kRoleColours[role >= 0 && role < SEAT_ROLE_COUNT ? role : 0];
    std::copy(c, c + 3, &rgb[3 * v]);
  }
  return rgb;
}

}  // namespace

bool write_ply(const std::string& path, const BodyArrays& b, std::string* error) {
  return write_coloured_ply(path, b, role_colours(b), "colour = role of the dominant joint", nullptr,
                            error);
}

bool write_coloured_ply(const std::string& path, const BodyArrays& b, const std::vector<uint8_t>& rgb,
                        const std::string& comment, const PlyScalar* scalar, std::string* error) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    *error = "cannot write " + path;
    return false;
  }
  const size_t vertices = b.positions.size() / 3, faces = b.triangles.size() / 3;
  std::fprintf(f,
               "ply\nformat ascii 1.0\ncomment seat %s: %s\n"
               "element vertex %zu\nproperty float x\nproperty float y\nproperty float z\n"
               "property float nx\nproperty float ny\nproperty float nz\n"
               "property uchar red\nproperty uchar green\nproperty uchar blue\n",
               seat_version_string(), comment.c_str(), vertices);
  if (scalar) std::fprintf(f, "property float %s\n", scalar->name.c_str());
  std::fprintf(f, "element face %zu\nproperty list uchar uint vertex_indices\nend_header\n", faces);
  for (size_t v = 0; v < vertices; ++v) {
    const uint8_t* c = &rgb[3 * v];
    const double* p = &b.positions[3 * v];
    const double* n = &b.normals[3 * v];
    std::fprintf(f, "%.6f %.6f %.6f %.5f %.5f %.5f %u %u %u", p[0], p[1], p[2], n[0], n[1], n[2],
                 c[0], c[1], c[2]);
    if (scalar) std::fprintf(f, " %.6g", scalar->values[v]);
    std::fputc('\n', f);
  }
  for (size_t t = 0; t < faces; ++t) {
    std::fprintf(f, "3 %u %u %u\n", b.triangles[3 * t], b.triangles[3 * t + 1], b.triangles[3 * t + 2]);
  }
  if (std::fclose(f) != 0) {
    *error = "cannot write " + path;
    return false;
  }
  return true;
}

bool write_picture(const std::string& path, const std::string& title, const BodyArrays& b,
                   std::string* error) {
  RenderMesh mesh;
  mesh.positions = b.positions.data();
  mesh.vertex_count = b.positions.size() / 3;
  mesh.triangles = b.triangles.data();
  mesh.triangle_count = b.triangles.size() / 3;
  std::vector<RenderSegment> bones;
  for (const seat_joint_t& j : b.joints) {
    RenderSegment s{{j.head[0], j.head[1], j.head[2]}, {j.tail[0], j.tail[1], j.tail[2]}, {200, 30, 30}};
    bones.push_back(s);
  }
  RenderOptions options;
  options.title = title.c_str();
  return render_png(path, {mesh}, bones, options, error);
}

}  // namespace seat_app
