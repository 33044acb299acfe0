#include "seat_stl.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "atomic_file.h"
#include "copy_all.h"

namespace seat_app {
namespace {

constexpr double kMmPerM = 1000;

struct SolidDeleter {
  void operator()(seat_solid_t* s) const { seat_solid_destroy(s); }
};

std::string refusal(seat_context_t* ctx, const seat_result_t* result, seat_status_t status,
                    const BodyFrame& frame) {
  std::string message =
      std::string(seat_status_string(status)) + ": " + seat_context_last_error(ctx);
  double largest = 0;
  if (status == SEAT_ERR_OUT_OF_RANGE &&
      seat_solid_max_thickness(ctx, result, &largest) == SEAT_OK) {
    char mm[64];
    std::snprintf(mm, sizeof mm, ", that is %.4g mm", largest / frame.units_per_metre * kMmPerM);
    message += mm;
  }
  return message;
}

void put_float(std::vector<uint8_t>& out, double v) {
  const float f = static_cast<float>(v);
  uint8_t bytes[4];
  std::memcpy(bytes, &f, 4);  // STL is little-endian, as is every host seat builds on
  out.insert(out.end(), bytes, bytes + 4);
}

}  // namespace

bool make_solid(seat_context_t* ctx, const seat_result_t* result, const BodyFrame& frame,
                double thickness_mm, SolidMesh* out, std::string* error) {
  seat_solid_params_t p;
  seat_solid_params_init(&p);
  p.thickness = thickness_mm / kMmPerM * frame.units_per_metre;
  seat_solid_t* raw = nullptr;
  const seat_status_t status = seat_solid_create(ctx, result, &p, &raw);
  if (status != SEAT_OK) {
    *error = refusal(ctx, result, status, frame);
    return false;
  }
  const std::unique_ptr<seat_solid_t, SolidDeleter> solid(raw);
  seat_solid_stats_t s{};
  s.struct_size = sizeof s;
  seat_solid_stats(solid.get(), &s);
  out->vertices = copy_all<double>(solid.get(), seat_solid_copy_vertices);
  out->triangles = copy_all<uint32_t>(solid.get(), seat_solid_copy_triangles);
  points_to_seat_frame(frame, out->vertices);
  const double u = frame.units_per_metre;
  out->thickness_m = s.thickness / u;
  out->volume_m3 = s.volume / (u * u * u);
  out->faces_left_out = s.faces_left_out;
  std::vector<double> corners = {s.bbox_min[0], s.bbox_min[1], s.bbox_min[2],
                                 s.bbox_max[0], s.bbox_max[1], s.bbox_max[2]};
  points_to_seat_frame(frame, corners);
  for (int k = 0; k < 3; ++k) {
    out->lo[k] = std::min(corners[k], corners[3 + k]);
    out->hi[k] = std::max(corners[k], corners[3 + k]);
  }
  return true;
}

bool write_binary_stl(const std::string& path, const std::string& header, const SolidMesh& solid,
                      std::string* error) {
  std::vector<uint8_t> out(80, ' ');
  std::memcpy(out.data(), header.data(), std::min<size_t>(header.size(), 80));
  const uint32_t count = static_cast<uint32_t>(solid.triangles.size() / 3);
  const uint8_t* c = reinterpret_cast<const uint8_t*>(&count);
  out.insert(out.end(), c, c + 4);
  for (size_t t = 0; t + 2 < solid.triangles.size(); t += 3) {
    const double* v[3];
    for (int k = 0; k < 3; ++k) v[k] = &solid.vertices[3 * solid.triangles[t + k]];
    double n[3];
    const double a[3] = {v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2]};
    const double b[3] = {v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2]};
    n[0] = a[1] * b[2] - a[2] * b[1];
    n[1] = a[2] * b[0] - a[0] * b[2];
    n[2] = a[0] * b[1] - a[1] * b[0];
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double x : n) put_float(out, length > 0 ? x / length : 0.0);
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) put_float(out, v[k][i] * kMmPerM);
    out.insert(out.end(), {0, 0});  // attribute byte count
  }
  return write_file_atomically(path, out.data(), out.size(), error);
}

nlohmann::json solid_json(const SolidMesh& s) {
  auto mm = [](const double* p) {
    return nlohmann::json{p[0] * kMmPerM, p[1] * kMmPerM, p[2] * kMmPerM};
  };
  return {{"thickness_mm", s.thickness_m * kMmPerM},
          {"volume_m3", s.volume_m3},
          {"volume_cm3", s.volume_m3 * 1e6},
          {"bbox_min_mm", mm(s.lo)},
          {"bbox_max_mm", mm(s.hi)},
          {"vertices", s.vertices.size() / 3},
          {"triangles", s.triangles.size() / 3},
          {"faces_left_out", s.faces_left_out},
          {"frame", "metres as mm, Z up, the person facing -X, left at -Y"}};
}

}  // namespace seat_app
