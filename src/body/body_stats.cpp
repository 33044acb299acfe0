// Body statistics by the divergence theorem over the closed mesh (docs/validation.md,
// seat_body_stats_t).
#include "body/body_stats.h"

#include <cstring>

#include "body/mesh_geometry.h"

namespace seat {

int32_t dominant_role(const PosedBody& body, size_t v) {
  std::array<double, SEAT_ROLE_COUNT> per_role{};
  for (uint64_t k = body.influence_begin[v]; k < body.influence_begin[v + 1]; ++k) {
    const Influence& influence = body.influences[k];
    per_role[body.joints[influence.joint].role] += influence.weight;
  }
  int32_t best = 0;
  for (int32_t r = 1; r < SEAT_ROLE_COUNT; ++r) {
    if (per_role[r] > per_role[best]) best = r;
  }
  return best;
}

BodyStats compute_body_stats(const PosedBody& body, double given_mass_kg) {
  BodyStats stats;
  stats.bbox_min = stats.bbox_max = body.positions.front();
  for (const Eigen::Vector3d& p : body.positions) {
    stats.bbox_min = stats.bbox_min.cwiseMin(p);
    stats.bbox_max = stats.bbox_max.cwiseMax(p);
  }
  const Eigen::Vector3d extent = stats.bbox_max - stats.bbox_min;
  stats.height = extent.z();
  stats.size = extent.maxCoeff();

  const MeshIntegrals integrals = integrate_mesh(body.positions, body.triangles);
  stats.area = integrals.area;
  stats.volume = integrals.volume;
  stats.centre_of_mass = integrals.centre_of_mass;
  stats.degenerate_triangles = integrals.degenerate_triangles;
  stats.mass_kg = given_mass_kg > 0.0 ? given_mass_kg : integrals.volume * kBodyDensity;

  for (size_t v = 0; v < body.positions.size(); ++v) {
    ++stats.role_vertices[dominant_role(body, v)];
  }
  return stats;
}

uint64_t body_fingerprint(const PosedBody& body) {
  // FNV-1a's step over 64-bit words rather than bytes: 8 times fewer steps.
  uint64_t h = 0xcbf29ce484222325ull;
  auto mix = [&h](uint64_t word) { h = (h ^ word) * 0x100000001b3ull; };
  for (const Eigen::Vector3d& x : body.positions) {
    for (int i = 0; i < 3; ++i) {
      uint64_t bits;
      std::memcpy(&bits, &x[i], sizeof bits);
      mix(bits);
    }
  }
  for (const auto& t : body.triangles) mix((uint64_t{t[0]} << 32 | t[1]) ^ (uint64_t{t[2]} << 16));
  return h;
}

}  // namespace seat
