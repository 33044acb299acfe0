#include "fixture_reader.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace seat_app {
namespace {

std::string strip_extension(const std::string& path) {
  for (const char* ext : {".skel.json", ".obj", ".png"}) {
    const size_t n = std::strlen(ext);
    if (path.size() > n && path.compare(path.size() - n, n, ext) == 0) {
      return path.substr(0, path.size() - n);
    }
  }
  return path;
}

[[noreturn]] void bad(const std::string& file, size_t line, const std::string& what) {
  throw std::runtime_error(file + ":" + std::to_string(line) + ": " + what);
}

// "f a//a b//b c//c" (also "f a b c" and "f a/t/n ..."): the vertex indices.
void read_face(const std::string& file, size_t line, const char* text, size_t vertices,
               std::vector<uint32_t>& out) {
  const char* p = text;
  for (int corner = 0; corner < 3; ++corner) {
    char* end = nullptr;
    const long index = std::strtol(p, &end, 10);
    if (end == p || index < 1 || static_cast<size_t>(index) > vertices) {
      bad(file, line, "bad face index (1-based, after the vertices)");
    }
    out.push_back(static_cast<uint32_t>(index - 1));
    p = end;
    while (*p && *p != ' ' && *p != '\t') ++p;  // skip "/t/n"
  }
  while (*p == ' ' || *p == '\t') ++p;
  if (*p && *p != '\r' && *p != '\n') bad(file, line, "only triangles are allowed");
}

void read_obj(const std::string& file, FixtureBody& body) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file);
  std::string line;
  size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    double x, y, z;
    if (line.rfind("v ", 0) == 0) {
      if (std::sscanf(line.c_str() + 2, "%lf %lf %lf", &x, &y, &z) != 3) bad(file, number, "bad v");
      body.positions.insert(body.positions.end(), {x, y, z});
    } else if (line.rfind("vn ", 0) == 0) {
      if (std::sscanf(line.c_str() + 3, "%lf %lf %lf", &x, &y, &z) != 3)
        bad(file, number, "bad vn");
      body.normals.insert(body.normals.end(), {x, y, z});
    } else if (line.rfind("f ", 0) == 0) {
      read_face(file, number, line.c_str() + 2, body.positions.size() / 3, body.triangles);
    }
  }
  if (body.normals.size() != body.positions.size()) body.normals.clear();
}

void read_vec3(const nlohmann::json& j, std::vector<double>& out) {
  if (!j.is_array() || j.size() != 3) throw std::runtime_error("expected [x, y, z]");
  for (const auto& v : j) out.push_back(v.get<double>());
}

int32_t role_from_name(const std::string& name) {
  for (int32_t r = 0; seat_role_name(r) != nullptr; ++r) {
    if (name == seat_role_name(r)) return r;
  }
  throw std::runtime_error("unknown role \"" + name + "\"");
}

void read_skeleton_json(const std::string& file, FixtureBody& body) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file);
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw std::runtime_error(file + ": " + e.what());
  }
  try {
    body.name = j.value("name", "");
    body.mass_kg_estimate = j.value("mass_kg_estimate", 0.0);
    body.volume_m3 = j.value("volume_m3", 0.0);
    for (const auto& joint : j.at("joints")) {
      body.joint_names.push_back(joint.at("name").get<std::string>());
      body.parents.push_back(joint.at("parent").get<int32_t>());
      body.roles.push_back(role_from_name(joint.at("role").get<std::string>()));
      read_vec3(joint.at("head"), body.heads);
      read_vec3(joint.at("tail"), body.tails);
      if (joint.contains("rotation")) {
        for (const auto& row : joint.at("rotation")) {
          for (const auto& v : row) body.rotations.push_back(v.get<double>());
        }
      }
    }
    const auto& indices = j.at("weights").at("joint_indices");
    const auto& weights = j.at("weights").at("joint_weights");
    if (indices.size() != weights.size()) throw std::runtime_error("weight rows differ");
    for (size_t v = 0; v < indices.size(); ++v) {
      const auto& ji = indices[v];
      const auto& jw = weights[v];
      if (ji.size() != jw.size() || ji.size() > FixtureBody::kInfluences) {
        throw std::runtime_error("weights row " + std::to_string(v) + " has a bad size");
      }
      for (size_t k = 0; k < FixtureBody::kInfluences; ++k) {
        body.weight_joints.push_back(k < ji.size() ? ji[k].get<int32_t>() : -1);
        body.weights.push_back(k < jw.size() ? jw[k].get<float>() : 0.0f);
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file + ": " + e.what());
  }
}

}  // namespace

seat_array_t seat_array_view(const void* data, size_t count, int32_t type, int32_t components) {
  seat_array_t a;
  std::memset(&a, 0, sizeof a);
  a.data = count ? data : nullptr;
  a.count = count;
  a.scalar_type = type;
  a.components = components;
  return a;
}

std::string read_fixture_stem(const std::string& path) { return strip_extension(path); }

FixtureBody read_fixture(const std::string& path) {
  const std::string stem = strip_extension(path);
  FixtureBody body;
  read_obj(stem + ".obj", body);
  read_skeleton_json(stem + ".skel.json", body);
  if (body.name.empty()) body.name = stem.substr(stem.find_last_of('/') + 1);
  return body;
}

seat_body_desc_t FixtureBody::desc(bool with_normals) const {
  seat_body_desc_t d;
  seat_body_desc_init(&d);
  const size_t v = positions.size() / 3, j = parents.size();
  d.positions = seat_array_view(positions.data(), v, SEAT_SCALAR_F64, 3);
  if (with_normals)
    d.normals = seat_array_view(normals.data(), normals.size() / 3, SEAT_SCALAR_F64, 3);
  d.triangles = seat_array_view(triangles.data(), triangles.size() / 3, SEAT_SCALAR_U32, 3);
  d.skin_weights =
      seat_array_view(weights.data(), weights.size() / kInfluences, SEAT_SCALAR_F32, kInfluences);
  d.skin_joints = seat_array_view(weight_joints.data(), weight_joints.size() / kInfluences,
                                  SEAT_SCALAR_I32, kInfluences);
  d.joint_parents = seat_array_view(parents.data(), j, SEAT_SCALAR_I32, 1);
  d.joint_roles = seat_array_view(roles.data(), j, SEAT_SCALAR_I32, 1);
  d.joint_heads = seat_array_view(heads.data(), j, SEAT_SCALAR_F64, 3);
  d.joint_tails = seat_array_view(tails.data(), j, SEAT_SCALAR_F64, 3);
  return d;
}

}  // namespace seat_app
