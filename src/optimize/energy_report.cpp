// Thesis 5.6 (eq. 5.2-5.5) evaluated directly, and 7.1.1 (VE).
#include "optimize/energy_report.h"

#include <array>

#include "core/numeric.h"
#include "optimize/energy_terms.h"
#include "optimize/energy_weights.h"

namespace seat {
namespace {

double laplacian_term(const SeatGrid& g, const EnergyWeights& w) {
  double total = 0;
  for (uint32_t r = 0; r <= g.rows; ++r) {
    for (uint32_t c = 0; c <= g.cols; ++c) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      double weight = 0;
      auto add = [&](uint32_t k, uint32_t j) {
        const uint32_t v = g.vertex_index(k, j);
        sum += w.laplacian[v] * g.vertices[v];
        weight += w.laplacian[v];
      };
      if (r > 0) add(r - 1, c);
      if (c > 0) add(r, c - 1);
      if (c < g.cols) add(r, c + 1);
      if (r < g.rows) add(r + 1, c);
      total += (g.vertex(r, c) - sum / weight).squaredNorm();
    }
  }
  return total;
}

}  // namespace

EnergyTerms energy_terms(const SeatGrid& g, const SeatGrid& original, const OptimizeSettings& s) {
  const EnergyWeights w = energy_weights(original);
  EnergyTerms out;
  out.laplacian = s.laplacian * laplacian_term(g, w);
  for (uint32_t r = 0; r < g.rows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) {
      const size_t f = static_cast<size_t>(r) * g.cols + c;
      const std::array<uint32_t, 4> q = g.quad(r, c);
      double sum = 0, max_term = 0;
      for (int k = 0; k < 4; ++k) {
        const double alpha =
            corner_angle(g.vertices[q[(k + 3) % 4]], g.vertices[q[k]], g.vertices[q[(k + 1) % 4]]);
        sum += alpha;
        max_term += (alpha - kPi) * (alpha - kPi);
      }
      out.regular_angle += s.regular_angle * w.regular_angle[f] * (sum - 2 * kPi) * (sum - 2 * kPi);
      out.max_angle += s.max_angle * w.max_angle[f] * max_term;
      const int32_t plane = g.faces[f].plane;
      if (plane < 0) continue;
      const FittedPlane& p = g.planes[static_cast<size_t>(plane)];
      for (uint32_t v : q) {
        const Eigen::Vector3d& through =
            s.plane_distance_from_start ? original.vertices[v] : p.centre;
        const double d = (g.vertices[v] - through).dot(p.normal);
        out.plane_distance += s.plane_distance * w.importance[v] * d * d;
      }
    }
  }
  for (size_t v = 0; v < g.vertices.size(); ++v) {
    out.vertex_distance +=
        s.vertex_distance * w.importance[v] * (g.vertices[v] - original.vertices[v]).squaredNorm();
  }
  return out;
}

}  // namespace seat
