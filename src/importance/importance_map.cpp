// The importance map: the pressure model solved and summarised (thesis 3.5, 4.2.2;
// docs/importance.md).
#include "importance/importance_map.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "body/body_stats.h"
#include "core/checked_fill.h"
#include "importance/equilibrium_dual.h"
#include "importance/support_candidates.h"

namespace seat {
namespace {

constexpr double kNumericalZero = 1e-9;

DualProblem make_problem(const SupportCandidates& candidates, const ImportanceSettings& s,
                         double body_weight, const Progress& progress) {
  DualProblem problem;
  problem.progress = &progress;
  // torques are in units of M g x 1 m: 1e-8 N m is far inside the promised 1e-6
  problem.acceptable_torque = std::min(1e-9, 1e-8 / body_weight);
  problem.points = &candidates.points;
  problem.pyramid = make_pyramid(s.frictionless, s.friction_edges, s.friction_mu);
  problem.weight.reserve(candidates.points.size());
  double total = 0;
  for (size_t i = 0; i < candidates.points.size(); ++i) {
    progress.check_every(i);
    total += candidates.points[i].stiffness * candidates.points[i].area;
  }
  for (const SupportPoint& p : candidates.points) {
    progress.check_every(problem.weight.size());
    problem.weight.push_back(p.stiffness * p.area / total / problem.pyramid.edges);
  }
  problem.wrench << 0, 0, 1, 0, 0, 0;  // lift M g, no torque about the centre of mass
  return problem;
}

// The area of the triangle where the linear interpolation of the activations
// is positive: the loaded area converges with the square of the edge length
// instead of the edge length, which counting whole vertices would give.
double positive_area(const double s[3], double area) {
  int positive = 0;
  for (int c = 0; c < 3; ++c) positive += s[c] > 0;
  if (positive == 0) return 0;
  if (positive == 3) return area;
  // The lone corner on its own side of zero, and the share of the triangle
  // cut off at that corner (edges scale by the fractions to the zero line).
  const bool lone_positive = positive == 1;
  int lone = 0;
  for (int c = 0; c < 3; ++c) {
    if ((s[c] > 0) == lone_positive) lone = c;
  }
  const double a = s[lone], b = s[(lone + 1) % 3], c = s[(lone + 2) % 3];
  const double corner = (a / (a - b)) * (a / (a - c)) * area;
  return lone_positive ? corner : area - corner;
}

double loaded_area(const PosedBody& body, const std::vector<double>& activation,
                   const std::vector<bool>& candidate, const Progress& progress) {
  double total = 0;
  for (size_t i = 0; i < body.triangles.size(); ++i) {
    progress.check_every(i);
    const auto& t = body.triangles[i];
    double s[3];
    double largest = 0;
    for (int c = 0; c < 3; ++c) largest = std::max(largest, activation[t[c]]);
    if (!(largest > 0)) continue;
    // A corner that cannot be supported ends the load half-way along its edges.
    for (int c = 0; c < 3; ++c) s[c] = candidate[t[c]] ? activation[t[c]] : -largest;
    const Eigen::Vector3d& a = body.positions[t[0]];
    const double area = 0.5 * (body.positions[t[1]] - a).cross(body.positions[t[2]] - a).norm();
    total += positive_area(s, area);
  }
  return total;
}

// Splits each vertex's load over its roles by their shares of its stiffness.
void add_role_loads(const PosedBody& body, const ImportanceSettings& s, size_t v,
                    double vertex_stiffness, double normal, double vertical,
                    ImportanceSummary& summary) {
  for (uint64_t k = body.influence_begin[v]; k < body.influence_begin[v + 1]; ++k) {
    const Influence& influence = body.influences[k];
    const int32_t role = body.joints[influence.joint].role;
    const double share = influence.weight * s.stiffness[role] / vertex_stiffness;
    summary.load_per_role[role] += share * normal;
    summary.vertical_load_per_role[role] += share * vertical;
  }
}

}  // namespace

ImportanceMap compute_importance_map(const PosedBody& body, const ImportanceSettings& s,
                                     const Progress& progress) {
  SupportCandidates candidates = select_support_candidates(body, s, progress);
  DualProblem problem = make_problem(candidates, s, body.stats.mass_kg * kGravity, progress);
  DualSolution solution = solve_equilibrium_dual(problem, s.max_iterations);

  const size_t n = body.positions.size();
  ImportanceMap map;
  ImportanceSummary& sum = map.summary;
  sum.iterations = solution.iterations;
  sum.candidate_vertices = candidates.points.size();
  sum.body_weight = body.stats.mass_kg * kGravity;
  assign_checked(map.pressure, n, 0.0, progress);
  assign_checked(map.force, n, Eigen::Vector3d(Eigen::Vector3d::Zero()), progress);
  std::vector<double> activation = filled_checked(n, 0.0, progress);
  std::vector<bool> candidate(n, false);

  Eigen::Vector3d force_sum = Eigen::Vector3d::Zero(), torque_sum = Eigen::Vector3d::Zero();
  double tangential = 0, magnitude = 0;
  for (size_t i = 0; i < candidates.points.size(); ++i) {
    progress.check_every(i);
    const SupportPoint& p = candidates.points[i];
    const PointForce& pf = solution.points[i];
    const Eigen::Vector3d f = sum.body_weight * pf.force;
    const double normal = p.direction.dot(f);
    map.force[p.vertex] = f;
    map.pressure[p.vertex] = normal / p.area;
    activation[p.vertex] = pf.activation;
    candidate[p.vertex] = true;
    force_sum += f;
    torque_sum += p.lever.cross(f);
    sum.total_normal_force += normal;
    tangential += (f - normal * p.direction).norm();
    magnitude += f.norm();
    if (normal > 0)
      add_role_loads(body, s, p.vertex, candidates.vertex_stiffness[p.vertex], normal, f.z(), sum);
    if (map.pressure[p.vertex] > sum.peak_pressure) {
      sum.peak_pressure = map.pressure[p.vertex];
      sum.peak_vertex = p.vertex;
    }
  }
  sum.peak_role = dominant_role(body, sum.peak_vertex);
  // Activations within rounding of zero (a vertical wall under a purely
  // vertical load, say) count as unloaded.
  double largest = 0;
  for (size_t v = 0; v < n; ++v) {
    progress.check_every(v);
    largest = std::max(largest, activation[v]);
  }
  const double zero = kNumericalZero * largest;
  for (size_t v = 0; v < n; ++v) {
    progress.check_every(v);
    activation[v] -= zero;
    sum.loaded_vertices += candidate[v] && activation[v] > 0;
  }
  sum.force_residual = (force_sum - Eigen::Vector3d(0, 0, sum.body_weight)).norm();
  sum.torque_residual = torque_sum.norm();
  sum.friction_share = magnitude > 0 ? tangential / magnitude : 0.0;
  sum.loaded_area = loaded_area(body, activation, candidate, progress);
  sum.mean_pressure = sum.loaded_area > 0 ? sum.total_normal_force / sum.loaded_area : 0.0;
  map.importance =
      copy_checked(s.host_importance.empty() ? map.pressure : s.host_importance, progress);
  // The stage's largest arrays, freed one at a time between cancel points
  // rather than together on the return (docs/cancel.md, "Fresh memory").
  release_checked(candidates.points, progress);
  release_checked(solution.points, progress);
  release_checked(problem.weight, progress);
  release_checked(activation, progress);
  map.vertex_area = std::move(candidates.vertex_area);
  map.vertex_stiffness = std::move(candidates.vertex_stiffness);
  return map;
}

}  // namespace seat
