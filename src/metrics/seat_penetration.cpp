// Penetration (docs/metrics.md, "Penetration").
#include "metrics/seat_penetration.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace seat {

PenetrationMeasure measure_penetration(const std::vector<Eigen::Vector3d>& positions,
                                       const std::vector<double>& softness,
                                       const SeatSurface& surface, const BodyProximity& proximity,
                                       const Progress& progress, std::vector<uint8_t>* cut) {
  PenetrationMeasure out;
  uint32_t hint = kNoTriangle;
  for (size_t v = 0; v < positions.size(); ++v) {
    progress.check_every(v);
    if (!proximity.inside(v)) continue;
    double depth = proximity.distance(v);
    if (!proximity.found(v)) {
      const SurfaceHit hit =
          surface.closest(positions[v], std::numeric_limits<double>::infinity(), hint);
      if (!hit.found()) continue;
      hint = hit.triangle;
      depth = std::sqrt(hit.squared_distance);
    }
    const double beyond = depth - softness[v];
    if (beyond <= 0) continue;
    out.penetration = std::max(out.penetration, beyond);
    if (cut != nullptr) {
      if ((*cut)[v]) continue;
      (*cut)[v] = 1;
    }
    ++out.penetrating_vertices;
  }
  return out;
}

}  // namespace seat
