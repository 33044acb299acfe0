// A glTF 2.0 binary (.glb) of a few meshes, through tinygltf: one node a
// mesh, positions and normals given in seat's frame and written in glTF's
// (gltf_axes.h), sRGB vertex colours written as glTF's linear COLOR_0, and
// JSON extras on the asset and on each node.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace seat_app {

struct GlbMesh {
  std::string name;
  std::vector<double> positions;  // V x 3, seat's frame, metres
  std::vector<double> normals;    // V x 3 unit, or empty (lines)
  std::vector<uint8_t> rgb;       // V x 3 sRGB, or empty
  std::vector<double> scalar;     // V values as the _PRESSURE attribute (Pa), or empty
  std::vector<uint32_t> indices;  // triangles (3 each) or, with lines, segments (2 each)
  bool lines = false;
  bool double_sided = false;
  uint8_t base_rgb[3] = {255, 255, 255};  // the material's colour (multiplies COLOR_0)
  nlohmann::json extras = nlohmann::json::object();
};

// Writes the meshes as one scene (written whole or not at all). False with *error.
bool write_glb(const std::string& path, const std::vector<GlbMesh>& meshes,
               const nlohmann::json& asset_extras, const std::string& generator,
               std::string* error);

}  // namespace seat_app
