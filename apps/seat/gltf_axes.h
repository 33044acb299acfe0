// seat's frame (metres, Z up, the person facing -X, left at -Y) to glTF's
// (metres, Y up, the person facing +Z, left at +X): a rotation, so triangle
// winding and normals keep their meaning.
#pragma once

#include <array>

namespace seat_app {

inline std::array<float, 3> to_gltf(const double* p) {
  return {static_cast<float>(-p[1]), static_cast<float>(p[2]), static_cast<float>(-p[0])};
}

}  // namespace seat_app
