// Planar supporting faces (docs/template.md, "Planar supporting faces").
#include "fit/planar_seat.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fit/penetration_repair.h"
#include "geometry/vertex_buckets.h"
#include "grid/planar_faces.h"

namespace seat {
namespace {

// A corner within kContactReach of a body vertex (twice the 3 cm softness
// the seat is judged with) costs more to move; so a twisted face turns
// about its corners that carry the body, and the seat keeps the contact
// the fit gave it.
constexpr double kContactReach = 0.06;
constexpr double kMaxCellsPerAxis = 64;
// The projection moves corners, the convexity pass then the corners of
// faces it left reflex: they take turns at most this many times.
constexpr int kPlanarRounds = 3;

}  // namespace

std::vector<double> contact_costs(const PosedBody& body, const SeatGrid& grid, double contact_cost,
                                  const Progress& progress) {
  std::vector<double> cost(grid.vertices.size(), 1.0);
  const VertexBuckets buckets(body.positions, kContactReach, kMaxCellsPerAxis, progress);
  const double reach_sq = kContactReach * kContactReach;
  for (size_t v = 0; v < grid.vertices.size(); ++v) {
    const Eigen::Vector3d& x = grid.vertices[v];
    double nearest_sq = std::numeric_limits<double>::infinity();
    buckets.for_each_near(x, kContactReach, [&](uint32_t i) {
      nearest_sq = std::min(nearest_sq, (body.positions[i] - x).squaredNorm());
    });
    if (nearest_sq < reach_sq)
      cost[v] += contact_cost * (1.0 - std::sqrt(nearest_sq) / kContactReach);
  }
  return cost;
}

void planarize_seat(const PosedBody& body, SeatGrid& grid, bool border, double contact_cost,
                    const Progress& progress, PlanarMove move) {
  const std::vector<uint8_t> floor = border ? outer_ring(grid) : std::vector<uint8_t>();
  const std::vector<uint8_t>* pinned = border ? &floor : nullptr;
  const std::vector<double> costs = contact_costs(body, grid, contact_cost, progress);
  // The normals are the grid's as it comes: its fitted planes, which the
  // projection does not move, and the corners of a face with none.
  const std::vector<Eigen::Vector3d> normals =
      move == PlanarMove::kAlongNormals ? support_normals(grid) : std::vector<Eigen::Vector3d>();
  PlanarizeOptions options;
  options.shorten_steps = move != PlanarMove::kFree;
  options.directions = move == PlanarMove::kAlongNormals ? &normals : nullptr;
  for (int round = 0; round < kPlanarRounds; ++round) {
    planarize_support_faces(grid, pinned, &costs, options);
    const std::vector<Eigen::Vector3d> planar = grid.vertices;
    make_faces_convex(grid, pinned);
    if (grid.vertices == planar) return;
  }
}

}  // namespace seat
