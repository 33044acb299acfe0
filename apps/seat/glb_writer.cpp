#include "glb_writer.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "atomic_file.h"
#include "gltf_axes.h"

namespace seat_app {
namespace {

tinygltf::Value to_value(const nlohmann::json& j) {
  if (j.is_object()) {
    tinygltf::Value::Object o;
    for (auto it = j.begin(); it != j.end(); ++it) o[it.key()] = to_value(it.value());
    return tinygltf::Value(std::move(o));
  }
  if (j.is_array()) {
    tinygltf::Value::Array a;
    for (const nlohmann::json& x : j) a.push_back(to_value(x));
    return tinygltf::Value(std::move(a));
  }
  if (j.is_boolean()) return tinygltf::Value(j.get<bool>());
  if (j.is_number_integer() && std::abs(j.get<double>()) < 2e9)
    return tinygltf::Value(static_cast<int>(j.get<int64_t>()));
  if (j.is_number()) return tinygltf::Value(j.get<double>());
  if (j.is_string()) return tinygltf::Value(j.get<std::string>());
  return tinygltf::Value();  // null
}

// glTF's COLOR_0 is linear: the sRGB transfer function undone.
float linear(uint8_t srgb) {
  const double c = srgb / 255.0;
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

// The one buffer: each array 4-byte aligned, with its view and accessor.
struct Builder {
  tinygltf::Model model;

  int add(const void* data, size_t bytes, size_t count, int type, int component, int target) {
    std::vector<unsigned char>& b = model.buffers[0].data;
    const size_t offset = b.size();
    b.resize(offset + bytes);
    std::memcpy(b.data() + offset, data, bytes);
    b.resize((b.size() + 3) / 4 * 4, 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = bytes;
    view.target = target;
    model.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(model.bufferViews.size() - 1);
    a.count = count;
    a.type = type;
    a.componentType = component;
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size() - 1);
  }

  int add_vectors(const std::vector<float>& xyz) {
    return add(xyz.data(), xyz.size() * sizeof(float), xyz.size() / 3, TINYGLTF_TYPE_VEC3,
               TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
  }

  // Positions carry their bounds, as glTF requires.
  int add_positions(const std::vector<double>& positions) {
    std::vector<float> xyz;
    std::vector<double> lo(3, INFINITY), hi(3, -INFINITY);
    for (size_t i = 0; i + 2 < positions.size(); i += 3) {
      const std::array<float, 3> p = to_gltf(&positions[i]);
      for (int k = 0; k < 3; ++k) {
        xyz.push_back(p[k]);
        lo[k] = std::min(lo[k], static_cast<double>(p[k]));
        hi[k] = std::max(hi[k], static_cast<double>(p[k]));
      }
    }
    const int a = add_vectors(xyz);
    model.accessors[a].minValues = lo;
    model.accessors[a].maxValues = hi;
    return a;
  }

  // Unit vectors in glTF's axes, renormalised after rounding to float.
  int add_normals(const std::vector<double>& normals) {
    std::vector<float> xyz;
    for (size_t i = 0; i + 2 < normals.size(); i += 3) {
      std::array<float, 3> n = to_gltf(&normals[i]);
      const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int k = 0; k < 3; ++k) xyz.push_back(length > 0 ? n[k] / length : (k == 1 ? 1.f : 0.f));
    }
    return add_vectors(xyz);
  }

  int add_colours(const std::vector<uint8_t>& rgb) {
    std::vector<float> c(rgb.size());
    std::transform(rgb.begin(), rgb.end(), c.begin(), linear);
    return add_vectors(c);
  }

  int add_scalars(const std::vector<double>& values) {
    const std::vector<float> f(values.begin(), values.end());
    return add(f.data(), f.size() * sizeof(float), f.size(), TINYGLTF_TYPE_SCALAR,
               TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
  }

  int add_indices(const std::vector<uint32_t>& indices) {
    return add(indices.data(), indices.size() * sizeof(uint32_t), indices.size(),
               TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
               TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  }
};

int add_material(Builder& b, const GlbMesh& m) {
  tinygltf::Material material;
  material.name = m.name;
  material.doubleSided = m.double_sided;
  material.pbrMetallicRoughness.baseColorFactor = {linear(m.base_rgb[0]), linear(m.base_rgb[1]),
                                                   linear(m.base_rgb[2]), 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.8;
  b.model.materials.push_back(material);
  return static_cast<int>(b.model.materials.size() - 1);
}

void add_mesh(Builder& b, const GlbMesh& m) {
  tinygltf::Primitive p;
  p.mode = m.lines ? TINYGLTF_MODE_LINE : TINYGLTF_MODE_TRIANGLES;
  p.attributes["POSITION"] = b.add_positions(m.positions);
  if (!m.normals.empty()) p.attributes["NORMAL"] = b.add_normals(m.normals);
  if (!m.rgb.empty()) p.attributes["COLOR_0"] = b.add_colours(m.rgb);
  if (!m.scalar.empty()) p.attributes["_PRESSURE"] = b.add_scalars(m.scalar);
  p.indices = b.add_indices(m.indices);
  p.material = add_material(b, m);
  tinygltf::Mesh mesh;
  mesh.name = m.name;
  mesh.primitives.push_back(p);
  b.model.meshes.push_back(mesh);
  tinygltf::Node node;
  node.name = m.name;
  node.mesh = static_cast<int>(b.model.meshes.size() - 1);
  node.extras = to_value(m.extras);
  b.model.nodes.push_back(node);
  b.model.scenes[0].nodes.push_back(static_cast<int>(b.model.nodes.size() - 1));
}

}  // namespace

bool write_glb(const std::string& path, const std::vector<GlbMesh>& meshes,
               const nlohmann::json& asset_extras, const std::string& generator,
               std::string* error) {
  Builder b;
  b.model.asset.version = "2.0";
  b.model.asset.generator = generator;
  b.model.asset.extras = to_value(asset_extras);
  b.model.buffers.resize(1);
  b.model.scenes.resize(1);
  b.model.defaultScene = 0;
  for (const GlbMesh& m : meshes) add_mesh(b, m);
  tinygltf::TinyGLTF gltf;
  std::ostringstream out;
  if (!gltf.WriteGltfSceneToStream(&b.model, out, false, true)) {
    *error = "cannot encode " + path + " as glTF";
    return false;
  }
  const std::string bytes = out.str();
  return write_file_atomically(path, bytes.data(), bytes.size(), error);
}

}  // namespace seat_app
