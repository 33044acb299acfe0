#include "fixture_reader.h"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "bounded_lines.h"

namespace seat_app {
namespace {

// The fixture format's OBJ lines are short ("v x y z" with 6 decimals); its
// JSON is about 20 bytes a vertex. Far beyond any body the library accepts
// (50 million vertices would be 1 GB of JSON), and far below what would hurt.
constexpr size_t kMaxObjLineBytes = 4096;
constexpr size_t kMaxJsonBytes = size_t{1} << 30;

std::string strip_extension(const std::string& path) {
  for (const char* ext : {".skel.json", ".obj", ".png"}) {
    const size_t n = std::strlen(ext);
    if (path.size() > n && path.compare(path.size() - n, n, ext) == 0) {
      return path.substr(0, path.size() - n);
    }
  }
  return path;
}

std::string base_name(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

[[noreturn]] void bad(const std::string& file, size_t line, const std::string& what) {
  throw std::runtime_error(file + ":" + std::to_string(line) + ": " + what);
}

// What the .skel.json says about its OBJ (shared/data/README.md section 7.4).
struct ObjPromise {
  std::string obj;  // "NAME.obj"
  uint64_t vertices = 0, triangles = 0;
};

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

// Reads v, vn and f lines, no more of each than the JSON promises, so an
// endless or foreign file stops early.
void read_obj(std::istream& in, const std::string& file, const ObjPromise& promise,
              FixtureBody& body) {
  BoundedLines lines(in, file, kMaxObjLineBytes);
  std::string line;
  while (lines.next(line)) {
    double x, y, z;
    if (line.rfind("v ", 0) == 0) {
      if (body.positions.size() / 3 == promise.vertices)
        bad(file, lines.number(), "more v lines than the vertex_count of its .skel.json");
      if (std::sscanf(line.c_str() + 2, "%lf %lf %lf", &x, &y, &z) != 3)
        bad(file, lines.number(), "bad v");
      body.positions.insert(body.positions.end(), {x, y, z});
    } else if (line.rfind("vn ", 0) == 0) {
      if (body.normals.size() / 3 == promise.vertices)
        bad(file, lines.number(), "more vn lines than the vertex_count of its .skel.json");
      if (std::sscanf(line.c_str() + 3, "%lf %lf %lf", &x, &y, &z) != 3)
        bad(file, lines.number(), "bad vn");
      body.normals.insert(body.normals.end(), {x, y, z});
    } else if (line.rfind("f ", 0) == 0) {
      if (body.triangles.size() / 3 == promise.triangles)
        bad(file, lines.number(), "more f lines than the triangle_count of its .skel.json");
      read_face(file, lines.number(), line.c_str() + 2, body.positions.size() / 3, body.triangles);
    }
  }
  if (body.normals.size() != body.positions.size()) body.normals.clear();
}

// The OBJ has what its JSON promised: a truncated or different file is a file
// error here, not a strange body later.
void check_obj_against_json(const std::string& obj_file, const std::string& json_file,
                            const ObjPromise& promise, const FixtureBody& body) {
  const uint64_t vertices = body.positions.size() / 3, triangles = body.triangles.size() / 3;
  if (vertices == 0) throw std::runtime_error(obj_file + " has no vertices (no \"v x y z\" lines)");
  if (vertices != promise.vertices || triangles != promise.triangles) {
    throw std::runtime_error(obj_file + " has " + std::to_string(vertices) + " vertices and " +
                             std::to_string(triangles) + " triangles, but " + json_file + " says " +
                             std::to_string(promise.vertices) + " and " +
                             std::to_string(promise.triangles) +
                             " (a truncated file, or another body's?)");
  }
}

void read_vec3(const nlohmann::json& j, std::vector<double>& out) {
  if (!j.is_array() || j.size() != 3) throw std::runtime_error("expected [x, y, z]");
  for (const auto& v : j) out.push_back(v.get<double>());
}

// A whole number within [lo, hi]: a float such as 1e30 would be converted
// with undefined behaviour by get<int32_t>().
int64_t whole(const nlohmann::json& j, const std::string& what, int64_t lo, int64_t hi) {
  if (!j.is_number_integer()) throw std::runtime_error(what + " is not a whole number");
  const int64_t v =
      j.is_number_unsigned() && j.get<uint64_t>() > INT64_MAX ? INT64_MAX : j.get<int64_t>();
  if (v < lo || v > hi) {
    throw std::runtime_error(what + " " + j.dump() + " is outside " + std::to_string(lo) + ".." +
                             std::to_string(hi));
  }
  return v;
}

int32_t role_from_name(const std::string& name) {
  for (int32_t r = 0; seat_role_name(r) != nullptr; ++r) {
    if (name == seat_role_name(r)) return r;
  }
  throw std::runtime_error("unknown role \"" + name + "\"");
}

void read_joints(const nlohmann::json& joints, FixtureBody& body) {
  for (const auto& joint : joints) {
    const std::string name = joint.at("name").get<std::string>();
    body.joint_names.push_back(name);
    body.parents.push_back(static_cast<int32_t>(
        whole(joint.at("parent"), "joint " + name + " parent", -1, INT32_MAX)));
    body.roles.push_back(role_from_name(joint.at("role").get<std::string>()));
    read_vec3(joint.at("head"), body.heads);
    read_vec3(joint.at("tail"), body.tails);
    if (joint.contains("rotation")) {
      for (const auto& row : joint.at("rotation")) {
        for (const auto& v : row) body.rotations.push_back(v.get<double>());
      }
    }
  }
}

// One weights row: up to four (joint, weight) pairs, zero-padded. A weight
// beyond float range would be converted with undefined behaviour.
void read_weight_row(const nlohmann::json& ji, const nlohmann::json& jw, size_t v,
                     FixtureBody& body) {
  const std::string row = "weights row " + std::to_string(v);
  if (!ji.is_array() || !jw.is_array() || ji.size() != jw.size() ||
      ji.size() > FixtureBody::kInfluences) {
    throw std::runtime_error(row + " has a bad size");
  }
  for (size_t k = 0; k < FixtureBody::kInfluences; ++k) {
    const bool given = k < ji.size();
    const double w = given ? jw[k].get<double>() : 0.0;
    if (!(std::abs(w) <= FLT_MAX))
      throw std::runtime_error(row + ": weight " + jw[k].dump() + " is not a finite float");
    body.weight_joints.push_back(
        given ? static_cast<int32_t>(whole(ji[k], row + " joint", INT32_MIN, INT32_MAX)) : -1);
    body.weights.push_back(static_cast<float>(w));
  }
}

// The fields that tie the JSON to its OBJ: units, obj, vertex_count,
// triangle_count (the fixture format has them all).
ObjPromise read_promise(const nlohmann::json& j, const std::string& file) {
  const std::string units = j.at("units").get<std::string>();
  if (units != "m") {
    throw std::runtime_error(file + ": units \"" + units +
                             "\": the fixture format is in metres (\"m\")");
  }
  ObjPromise p;
  p.obj = j.at("obj").get<std::string>();
  p.vertices = static_cast<uint64_t>(whole(j.at("vertex_count"), "vertex_count", 1, INT64_MAX));
  p.triangles =
      static_cast<uint64_t>(whole(j.at("triangle_count"), "triangle_count", 1, INT64_MAX));
  return p;
}

ObjPromise read_skeleton_json(std::istream& in, const std::string& file, FixtureBody& body) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_bounded_text(in, file, kMaxJsonBytes));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file + ": " + e.what());
  }
  try {
    const ObjPromise promise = read_promise(j, file);
    body.name = j.value("name", "");
    body.mass_kg_estimate = j.value("mass_kg_estimate", 0.0);
    body.volume_m3 = j.value("volume_m3", 0.0);
    read_joints(j.at("joints"), body);
    const auto& indices = j.at("weights").at("joint_indices");
    const auto& weights = j.at("weights").at("joint_weights");
    if (indices.size() != weights.size()) throw std::runtime_error("weight rows differ");
    if (indices.size() != promise.vertices)
      throw std::runtime_error(std::to_string(indices.size()) + " weight rows for vertex_count " +
                               std::to_string(promise.vertices));
    for (size_t v = 0; v < indices.size(); ++v) read_weight_row(indices[v], weights[v], v, body);
    return promise;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file + ": " + e.what());
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    throw std::runtime_error(what.rfind(file, 0) == 0 ? what : file + ": " + what);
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

void parse_fixture(std::istream& json, const std::string& json_file, std::istream& obj,
                   const std::string& obj_file, FixtureBody& body) {
  const ObjPromise promise = read_skeleton_json(json, json_file, body);
  if (promise.obj != base_name(obj_file)) {
    throw std::runtime_error(json_file + " describes \"" + promise.obj + "\", not " +
                             base_name(obj_file));
  }
  read_obj(obj, obj_file, promise, body);
  check_obj_against_json(obj_file, json_file, promise, body);
}

FixtureBody read_fixture(const std::string& path) {
  const std::string stem = strip_extension(path);
  const std::string json_file = stem + ".skel.json", obj_file = stem + ".obj";
  std::ifstream json(json_file, std::ios::binary);
  if (!json) throw std::runtime_error("cannot open " + json_file);
  std::ifstream obj(obj_file, std::ios::binary);
  if (!obj) throw std::runtime_error("cannot open " + obj_file);
  FixtureBody body;
  parse_fixture(json, json_file, obj, obj_file, body);
  if (body.name.empty()) body.name = base_name(stem);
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
