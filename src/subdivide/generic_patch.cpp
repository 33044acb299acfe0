// The generic patch (docs/subdivide.md, "Generic patch comparison").
#include "subdivide/generic_patch.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace seat {
namespace {

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

// The patch's frame: d along the side view's diagonal (front-bottom to
// back-top: the person faces -X), n = d x Y towards the body, h the plane's
// offset along n at which the body lies wholly in front of it.
struct PatchFrame {
  Eigen::Vector3d d, n;
  double h = 0;
  Extent s, y;
};

PatchFrame patch_frame(const std::vector<Eigen::Vector3d>& body) {
  Extent x, z;
  for (const Eigen::Vector3d& p : body) {
    x.add(p.x());
    z.add(p.z());
  }
  // a body with no height has no diagonal for the patch to lean on
  if (!(z.hi > z.lo)) fail(SEAT_ERR_INVALID_INPUT, "the body has no height for a generic patch");
  PatchFrame f;
  f.d = Eigen::Vector3d(x.hi - x.lo, 0, z.hi - z.lo).normalized();
  f.n = f.d.cross(Eigen::Vector3d::UnitY());
  f.h = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : body) {
    f.h = std::min(f.h, f.n.dot(p));
    f.s.add(f.d.dot(p));
    f.y.add(p.y());
  }
  return f;
}

}  // namespace

ControlCage make_generic_cage(uint32_t rows, uint32_t cols, const SeatGrid& template_grid,
                              const std::vector<Eigen::Vector3d>& body, double floor_z,
                              double floor_clear) {
  const PatchFrame f = patch_frame(body);
  // The plane's height at s is h n.z + s d.z (d.z > 0): its lowest row no
  // lower than floor_clear.
  const double s_lo = std::max(f.s.lo, (floor_clear - f.h * f.n.z()) / f.d.z());
  const double s_hi = std::max(f.s.hi, s_lo + 1e-3);
  ControlCage cage;
  SeatGrid& g = cage.grid;
  g.rows = rows;
  g.cols = cols;
  g.structure = template_grid.structure;
  g.fitted_rows = template_grid.fitted_rows;
  g.floor_z = template_grid.floor_z;
  for (uint32_t r = 0; r <= rows; ++r) {
    const double s = s_lo + (s_hi - s_lo) * r / rows;
    for (uint32_t c = 0; c <= cols; ++c) {
      const double y = f.y.lo + (f.y.hi - f.y.lo) * c / cols;
      g.vertices.push_back(f.h * f.n + s * f.d + y * Eigen::Vector3d::UnitY());
    }
  }
  GridFace face;
  face.kind = SEAT_FACE_SUPPORT;  // every face may carry the body, none is a ring
  g.faces.assign(size_t{rows} * cols, face);
  cage.locked.assign(g.vertices.size(), 0);
  cage.floor_z = floor_z;
  return cage;
}

}  // namespace seat
