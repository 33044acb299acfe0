// `seat generate --stl`: the library's printable solid (seat_solid_create;
// docs/solid.md) as binary STL in millimetres, Z up, and its figures for
// --json.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "body_io.h"
#include "seat.h"

namespace seat_app {

// In seat's frame: metres, Z up, the person facing -X.
struct SolidMesh {
  std::vector<double> vertices;     // V x 3
  std::vector<uint32_t> triangles;  // T x 3, counter-clockwise seen from outside
  double thickness_m = 0, volume_m3 = 0;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  uint32_t faces_left_out = 0;
};

// The solid of thickness_mm. False with *error: the library's status and
// message, and where it refuses a thickness, the largest that works in mm.
bool make_solid(seat_context_t* ctx, const seat_result_t* result, const BodyFrame& frame,
                double thickness_mm, SolidMesh* out, std::string* error);

// Binary STL (written whole or not at all): an 80-byte header, then each
// triangle's unit normal and corners as float, in millimetres.
bool write_binary_stl(const std::string& path, const std::string& header, const SolidMesh& solid,
                      std::string* error);

nlohmann::json solid_json(const SolidMesh& solid);

}  // namespace seat_app
