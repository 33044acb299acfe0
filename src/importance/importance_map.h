// The importance map (thesis 3.5 and 4.2.2; docs/importance.md):
// per-vertex support pressure, force and the importance the fitting weighs
// vertices by, with the summary metrics. Internal frame and SI units.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "body/posed_body.h"
#include "core/progress.h"
#include "importance/importance_settings.h"

namespace seat {

struct ImportanceSummary {
  uint32_t iterations = 0;
  uint64_t candidate_vertices = 0;
  uint64_t loaded_vertices = 0;
  uint64_t peak_vertex = 0;
  int32_t peak_role = SEAT_ROLE_OTHER;
  double body_weight = 0;         // N
  double force_residual = 0;      // N
  double torque_residual = 0;     // N m
  double total_normal_force = 0;  // N
  double loaded_area = 0;         // m^2
  double mean_pressure = 0;       // Pa
  double peak_pressure = 0;       // Pa
  double friction_share = 0;
  std::array<double, SEAT_ROLE_COUNT> load_per_role{};           // N, normal
  std::array<double, SEAT_ROLE_COUNT> vertical_load_per_role{};  // N, upward
};

struct ImportanceMap {
  std::vector<double> pressure;          // Pa, every vertex
  std::vector<Eigen::Vector3d> force;    // N, internal axes
  std::vector<double> importance;        // what the fitting weighs by
  std::vector<double> vertex_area;       // m^2, every vertex
  std::vector<double> vertex_stiffness;  // N/m^3, every vertex (0: not supportable)
  ImportanceSummary summary;
};

// Standard gravity, m/s^2.
constexpr double kGravity = 9.81;

// progress: cancel points in the long loops (docs/cancel.md).
ImportanceMap compute_importance_map(const PosedBody& body, const ImportanceSettings& settings,
                                     const Progress& progress);

}  // namespace seat
