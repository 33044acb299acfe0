// Thesis 5.2-5.6: the problem; 5.5: bounds and penalties.
#include "optimize/grid_problem.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <ceres/cost_function.h>
#include <ceres/problem.h>

namespace seat {
namespace {

// A vertex-space cost (one block of three per vertex) seen through the
// parameterisation: its blocks are those the vertices' positions are made
// of, its Jacobian the chain rule through GridParameters::floor_point().
class ParameterisedCost final : public ceres::CostFunction {
 public:
  ParameterisedCost(std::unique_ptr<ceres::CostFunction> inner,
                    const std::vector<uint32_t>& vertices, const GridParameters& params,
                    std::vector<int>& blocks)
      : inner_(std::move(inner)) {
    blocks.clear();
    std::vector<int> mine;
    auto slot_of = [&](int block) {
      const auto at = std::find(blocks.begin(), blocks.end(), block);
      if (at != blocks.end()) return static_cast<int>(at - blocks.begin());
      blocks.push_back(block);
      mutable_parameter_block_sizes()->push_back(params.blocks()[block].size);
      return static_cast<int>(blocks.size()) - 1;
    };
    for (uint32_t v : vertices) {
      Vertex x;
      x.source = params.source(v);
      if (x.source.role == VertexSource::kFree) {
        x.free = slot_of(static_cast<int>(x.source.index));
      } else {
        x.rect = slot_of(params.rect_block());
        x.height = slot_of(params.height_block());
        if (x.source.role == VertexSource::kSide) {
          x.side = slot_of(params.side_block(x.source.side));
          x.count = params.side_count(x.source.side);
        }
      }
      vertices_.push_back(x);
    }
    set_num_residuals(inner_->num_residuals());
  }

  bool Evaluate(const double* const* p, double* r, double** jac) const override {
    const int m = num_residuals();
    const size_t k_count = vertices_.size();
    std::array<Eigen::Vector3d, kMaxTermVertices> position;
    std::array<FloorPoint, kMaxTermVertices> floor;
    std::array<const double*, kMaxTermVertices> at;
    std::array<std::array<double, 3 * kMaxTermResiduals>, kMaxTermVertices> local;
    std::array<double*, kMaxTermVertices> local_ptr;
    for (size_t k = 0; k < k_count; ++k) {
      const Vertex& x = vertices_[k];
      if (x.source.role == VertexSource::kFree) {
        at[k] = p[x.free];
      } else {
        GridParameters::floor_point(x.source, p[x.rect], p[x.height][0],
                                    x.side >= 0 ? p[x.side] : nullptr, x.count, floor[k]);
        position[k] = floor[k].position;
        at[k] = position[k].data();
      }
      local_ptr[k] = local[k].data();
    }
    if (!inner_->Evaluate(at.data(), r, jac ? local_ptr.data() : nullptr)) return false;
    if (jac == nullptr) return true;
    const std::vector<int32_t>& sizes = parameter_block_sizes();
    for (size_t b = 0; b < sizes.size(); ++b) {
      if (jac[b] != nullptr) std::fill(jac[b], jac[b] + m * sizes[b], 0.0);
    }
    for (size_t k = 0; k < k_count; ++k) {
      const Vertex& x = vertices_[k];
      const double* J = local[k].data();  // m x 3, row-major
      if (x.source.role == VertexSource::kFree) {
        if (jac[x.free] != nullptr) {
          for (int i = 0; i < 3 * m; ++i) jac[x.free][i] += J[i];
        }
        continue;
      }
      const FloorPoint& f = floor[k];
      if (jac[x.rect] != nullptr) {
        for (int i = 0; i < m; ++i)
          for (int q = 0; q < 4; ++q)
            for (int a = 0; a < 3; ++a)
              jac[x.rect][i * 4 + q] += J[i * 3 + a] * f.d_rect[a * 4 + q];
      }
      if (jac[x.height] != nullptr) {
        for (int i = 0; i < m; ++i) jac[x.height][i] += J[i * 3 + 2];
      }
      if (x.side >= 0 && jac[x.side] != nullptr) {
        const int n = static_cast<int>(x.count);
        for (int i = 0; i < m; ++i)
          for (int q = 0; q < n; ++q) jac[x.side][i * n + q] += J[i * 3 + f.along] * f.d_u[q];
      }
    }
    return true;
  }

 private:
  struct Vertex {
    VertexSource source;
    int free = -1, rect = -1, height = -1, side = -1;
    uint32_t count = 0;
  };
  std::unique_ptr<ceres::CostFunction> inner_;
  std::vector<Vertex> vertices_;
};

// The grid-line neighbours of (r, c): the 1-ring of eq. 5.2.
std::vector<uint32_t> neighbours(const SeatGrid& g, uint32_t r, uint32_t c) {
  std::vector<uint32_t> out;
  if (r > 0) out.push_back(g.vertex_index(r - 1, c));
  if (c > 0) out.push_back(g.vertex_index(r, c - 1));
  if (c < g.cols) out.push_back(g.vertex_index(r, c + 1));
  if (r < g.rows) out.push_back(g.vertex_index(r + 1, c));
  return out;
}

}  // namespace

GridProblem::GridProblem(const SeatGrid& grid, const OptimizeSettings& s, Derivatives d)
    : grid_(grid), weights_(energy_weights(grid)), derivatives_(d), parameters_(grid) {
  ceres::Problem::Options options;
  options.enable_fast_removal = false;
  problem_ = std::make_unique<ceres::Problem>(options);
  add_energy(s);
  add_penalties(s);
}

GridProblem::~GridProblem() = default;

void GridProblem::add_term(std::unique_ptr<ceres::CostFunction> cost,
                           const std::vector<uint32_t>& vertices) {
  bool all_free = true;
  for (uint32_t v : vertices)
    all_free = all_free && parameters_.source(v).role == VertexSource::kFree;
  Term term;
  if (all_free) {
    for (uint32_t v : vertices)
      term.blocks.push_back(static_cast<int>(parameters_.source(v).index));
    term.cost = cost.release();
  } else {
    term.cost = new ParameterisedCost(std::move(cost), vertices, parameters_, term.blocks);
  }
  std::vector<double*> pointers;
  for (int b : term.blocks) {
    pointers.push_back(&parameters_.values()[parameters_.blocks()[b].offset]);
  }
  problem_->AddResidualBlock(term.cost, nullptr, pointers);
  terms_.push_back(std::move(term));
}

void GridProblem::add_energy(const OptimizeSettings& s) {
  const SeatGrid& g = grid_;
  const EnergyWeights& w = weights_;
  const double laplacian = std::sqrt(s.f_s * s.laplacian);
  for (uint32_t r = 0; r <= g.rows && laplacian > 0; ++r) {
    for (uint32_t c = 0; c <= g.cols; ++c) {
      std::vector<uint32_t> ring = neighbours(g, r, c);
      std::vector<double> ring_weights;
      for (uint32_t j : ring) ring_weights.push_back(w.laplacian[j]);
      ring.insert(ring.begin(), g.vertex_index(r, c));
      add_term(laplacian_cost(derivatives_, ring_weights, laplacian), ring);
    }
  }
  for (uint32_t r = 0; r < g.rows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) {
      const size_t f = static_cast<size_t>(r) * g.cols + c;
      const double regular = std::sqrt(s.f_s * s.regular_angle * w.regular_angle[f]);
      const double max = std::sqrt(s.f_s * s.max_angle * w.max_angle[f]);
      const std::array<uint32_t, 4> q = g.quad(r, c);
      const std::vector<uint32_t> corners(q.begin(), q.end());
      if (regular > 0 || max > 0) add_term(face_angle_cost(derivatives_, regular, max), corners);
      const double flat = std::sqrt(s.f_s * s.planarity * w.planarity[f]);
      if (flat > 0) add_term(planarity_cost(derivatives_, flat), corners);
      const int32_t plane = g.faces[f].plane;
      if (plane < 0 || !(s.f_d * s.plane_distance > 0)) continue;
      const FittedPlane& p = g.planes[static_cast<size_t>(plane)];
      std::array<double, 4> scales, offsets;
      for (int k = 0; k < 4; ++k) {
        scales[k] = std::sqrt(s.f_d * s.plane_distance * w.importance[q[k]]);
        const Eigen::Vector3d& through = s.plane_distance_from_start ? g.vertices[q[k]] : p.centre;
        offsets[k] = through.dot(p.normal);
      }
      add_term(plane_distance_cost(derivatives_, p.normal, offsets, scales), corners);
    }
  }
  for (uint32_t v = 0; v < g.vertices.size(); ++v) {
    const double scale = std::sqrt(s.f_d * s.vertex_distance * w.importance[v]);
    if (scale > 0) add_term(vertex_distance_cost(derivatives_, g.vertices[v], scale), {v});
  }
}

void GridProblem::add_penalties(const OptimizeSettings& s) {
  const SeatGrid& g = grid_;
  const double scale = std::sqrt(kPenaltyStiffness * std::max(s.f_s + s.f_d, 1.0));
  if (s.min_edge_length > 0) {
    const double limit = s.min_edge_length * (1.0 + kEdgeMargin);
    for (uint32_t r = 0; r <= g.rows; ++r) {
      for (uint32_t c = 0; c <= g.cols; ++c) {
        const uint32_t v = g.vertex_index(r, c);
        if (c < g.cols) add_term(min_edge_cost(derivatives_, limit, scale), {v, v + 1});
        if (r < g.rows)
          add_term(min_edge_cost(derivatives_, limit, scale), {v, g.vertex_index(r + 1, c)});
      }
    }
  }
  if (!parameters_.has_base()) return;
  // The base between its minimum and the lowest point of the rest (5.5),
  // both as penalties on the one height, read at a corner.
  // Only vertices that start near the base can reach it; leaving out the
  // others keeps the base's blocks out of most of the normal equations
  // (constraint_violations() checks every vertex after the solve).
  const uint32_t corner = g.vertex_index(0, 0);
  const double base = g.vertices[corner].z();
  for (uint32_t r = 1; r < g.rows; ++r) {
    for (uint32_t c = 1; c < g.cols; ++c) {
      if (g.vertex(r, c).z() - base > kBaseReach) continue;
      add_term(base_height_cost(derivatives_, scale), {corner, g.vertex_index(r, c)});
    }
  }
  // A start below the minimum lowers the minimum rather than lifting the base.
  const double floor = std::min(g.floor_z + s.min_base_height, g.vertices[corner].z());
  // The floor is the harder limit: a vertex pushed below the base must not
  // drag the base through it.
  add_term(min_height_cost(derivatives_, floor, kFloorStiffening * scale), {corner});
  // A base already at the lowest point of the rest and at its minimum has no
  // room to move: holding it still keeps the two penalties from trading.
  double lowest = std::numeric_limits<double>::infinity();
  for (uint32_t r = 1; r < g.rows; ++r)
    for (uint32_t c = 1; c < g.cols; ++c) lowest = std::min(lowest, g.vertex(r, c).z());
  double* h = &parameters_.values()[parameters_.blocks()[parameters_.height_block()].offset];
  if (lowest - floor <= kBaseRoom && problem_->HasParameterBlock(h)) {
    problem_->SetParameterBlockConstant(h);
  }
}

double GridProblem::energy(std::vector<double>* gradient) const {
  const auto& blocks = parameters_.blocks();
  const std::vector<double>& values = parameters_.values();
  if (gradient != nullptr) gradient->assign(values.size(), 0.0);
  double total = 0;
  std::vector<const double*> at;
  std::vector<std::vector<double>> jac;
  std::vector<double*> jac_ptr;
  std::vector<double> r;
  for (const Term& t : terms_) {
    const int m = t.cost->num_residuals();
    at.clear();
    jac.assign(t.blocks.size(), {});
    jac_ptr.clear();
    for (size_t k = 0; k < t.blocks.size(); ++k) {
      const ParameterBlock& b = blocks[t.blocks[k]];
      at.push_back(&values[b.offset]);
      jac[k].assign(static_cast<size_t>(m * b.size), 0.0);
      jac_ptr.push_back(jac[k].data());
    }
    r.assign(static_cast<size_t>(m), 0.0);
    t.cost->Evaluate(at.data(), r.data(), gradient ? jac_ptr.data() : nullptr);
    for (int i = 0; i < m; ++i) total += r[i] * r[i];
    if (gradient == nullptr) continue;
    for (size_t k = 0; k < t.blocks.size(); ++k) {
      const ParameterBlock& b = blocks[t.blocks[k]];
      for (int i = 0; i < m; ++i)
        for (int q = 0; q < b.size; ++q)
          (*gradient)[b.offset + q] += 2 * r[i] * jac[k][i * b.size + q];
    }
  }
  return total;
}

SeatGrid GridProblem::grid() const {
  SeatGrid out = grid_;
  out.vertices = parameters_.positions();
  return out;
}

}  // namespace seat
