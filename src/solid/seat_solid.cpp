// The printable solid of a seat (docs/solid.md).
#include "solid/seat_solid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "grid/extra_faces.h"
#include "solid/solid_check.h"
#include "solid/thicken.h"

namespace seat {
namespace {

// Bisection steps for the largest thickness: 2^-40 of the tightest radius.
constexpr int kBisections = 40;

struct Thickening {
  TriangleMesh surface;
  OffsetDirections directions;
  TightestBend bend;
  double size = 0;  // the surface's bounding-box diagonal: the search's cap
};

Thickening prepare(const SeatGrid& grid) {
  Thickening th;
  th.surface = seat_surface_mesh(grid);
  th.directions = offset_directions(th.surface);
  th.bend = tightest_bend(th.surface, th.directions.offset);
  Box3 box;
  for (const Eigen::Vector3d& v : th.surface.vertices) box.extend(v);
  th.size = th.surface.vertices.empty() ? 0.0 : (box.hi - box.lo).norm();
  return th;
}

// Whether thickness t gives a solid: below the tightest radius, and the
// solid passes every check with no offset triangle folded over.
bool sound_at(const Thickening& th, double t, TriangleMesh* solid, SolidDefects* defects,
              uint64_t* flipped) {
  TriangleMesh made = thicken(th.surface, th.directions.offset, t);
  const SolidDefects d = check_solid(made);
  const uint64_t f = count_flipped_offsets(th.surface, made);
  if (solid != nullptr) *solid = std::move(made);
  if (defects != nullptr) *defects = d;
  if (flipped != nullptr) *flipped = f;
  return t < th.bend.radius && d.sound() && f == 0 &&
         th.directions.stuck_vertex == OffsetDirections::kNoVertex;
}

double largest(const Thickening& th) {
  if (th.surface.triangles.empty()) return 0;
  double lo = 0, hi = std::min(th.bend.radius, th.size);
  if (sound_at(th, hi, nullptr, nullptr, nullptr)) return hi;
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    (sound_at(th, mid, nullptr, nullptr, nullptr) ? lo : hi) = mid;
  }
  return lo;
}

// The largest thickness as the message prints it (%.4g of the body's units),
// rounded down so the printed value itself works (checked).
double printable_largest(const Thickening& th, double units_per_metre, std::string* text) {
  double best = largest(th);
  char buffer[32];
  for (int tries = 0; best > 0 && tries < 8; ++tries) {
    std::snprintf(buffer, sizeof buffer, "%.4g", best * units_per_metre * (1 - 5e-4));
    const double printed = std::strtod(buffer, nullptr) / units_per_metre;
    if (printed > 0 && sound_at(th, printed, nullptr, nullptr, nullptr)) {
      *text = buffer;
      return printed;
    }
    best *= 0.99;
  }
  *text = "0";
  return 0;
}

[[noreturn]] void refuse(const Thickening& th, double t, const SolidDefects& defects,
                         uint64_t flipped, double units_per_metre) {
  std::string most;
  printable_largest(th, units_per_metre, &most);
  const double u = units_per_metre;
  std::string why;
  if (th.directions.stuck_vertex != OffsetDirections::kNoVertex) {
    why = "the faces around seat vertex " + std::to_string(th.directions.stuck_vertex) +
          " face every way, so no offset leaves them all";
  } else if (t >= th.bend.radius) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "the surface's smallest radius of curvature is %.4g, along the edge of seat "
                  "vertices %u and %u",
                  th.bend.radius * u, th.bend.from, th.bend.to);
    why = text;
  } else {
    if (!defects.sound()) why = defects.words();
    if (flipped > 0) {
      why += why.empty() ? "" : ", ";
      why += std::to_string(flipped) +
             (flipped == 1 ? " offset triangle folds" : " offset triangles fold") + " over";
    }
  }
  if (most == "0")
    fail(SEAT_ERR_INVALID_INPUT, "no thickness makes a solid of this seat surface: %s",
         why.c_str());
  fail(SEAT_ERR_OUT_OF_RANGE,
       "thickness %g is more than the seat surface can take (%s); the largest that works is %s "
       "(body units)",
       t * u, why.c_str(), most.c_str());
}

}  // namespace

TriangleMesh seat_surface_mesh(const SeatGrid& grid) {
  TriangleMesh m;
  m.vertices = grid.vertices;
  for (uint32_t r = 0; r < grid.rows; ++r) {
    for (uint32_t c = 0; c < grid.cols; ++c) {
      const std::array<uint32_t, 4> q = grid.quad(r, c);
      m.triangles.push_back({q[0], q[1], q[2]});
      m.triangles.push_back({q[0], q[2], q[3]});
    }
  }
  return m;
}

SeatSolid make_seat_solid(const SeatGrid& grid, double thickness, double units_per_metre) {
  const Thickening th = prepare(grid);
  if (th.surface.triangles.empty()) fail(SEAT_ERR_INVALID_INPUT, "the seat has no faces");
  SeatSolid out;
  SolidDefects defects;
  uint64_t flipped = 0;
  if (!sound_at(th, thickness, &out.mesh, &defects, &flipped))
    refuse(th, thickness, defects, flipped, units_per_metre);
  out.thickness = thickness;
  out.volume = enclosed_volume(out.mesh);
  for (const Eigen::Vector3d& v : out.mesh.vertices) out.box.extend(v);
  out.faces_left_out = static_cast<uint32_t>(extra_faces(grid).faces.size());
  return out;
}

double largest_solid_thickness(const SeatGrid& grid, double units_per_metre) {
  const Thickening th = prepare(grid);
  std::string text;
  return printable_largest(th, units_per_metre, &text);
}

}  // namespace seat
