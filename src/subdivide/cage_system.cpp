// The normal equations of the weighted fitting (docs/subdivide.md, "The solve").
#include "subdivide/cage_system.h"

#include <algorithm>

#include "core/error.h"

namespace seat {

CageSystem::CageSystem(const SurfaceSampler& sampler, const std::vector<uint8_t>& locked)
    : sampler_(sampler), unknown_of_(locked.size(), -1) {
  for (size_t v = 0; v < locked.size(); ++v) {
    if (locked[v]) continue;
    unknown_of_[v] = static_cast<int32_t>(vertex_of_.size());
    vertex_of_.push_back(static_cast<uint32_t>(v));
  }
  const uint32_t faces = sampler.cage_rows() * sampler.cage_cols();
  // Every pair of free vertices that share a window: the data terms' pattern,
  // which holds the thin-plate term's two-ring too.
  std::vector<Eigen::Triplet<double>> pattern;
  for (uint32_t f = 0; f < faces; ++f) {
    const std::array<int32_t, kPatchSize>& w = sampler.window(f);
    for (int32_t p : w)
      for (int32_t q : w)
        if (p >= 0 && q >= 0 && unknown_of_[p] >= 0 && unknown_of_[q] >= 0)
          pattern.emplace_back(unknown_of_[p], unknown_of_[q], 0.0);
  }
  const Eigen::Index n = static_cast<Eigen::Index>(vertex_of_.size());
  matrix_.resize(n, n);
  matrix_.setFromTriplets(pattern.begin(), pattern.end());
  matrix_.makeCompressed();
  rhs_ = Eigen::MatrixX3d::Zero(n, 3);
  slot_.resize(faces);
  for (uint32_t f = 0; f < faces; ++f) {
    const std::array<int32_t, kPatchSize>& w = sampler.window(f);
    for (int a = 0; a < kPatchSize; ++a) {
      for (int b = 0; b < kPatchSize; ++b) {
        int32_t& at = slot_[f][a * kPatchSize + b];
        at = -1;
        if (w[a] < 0 || w[b] < 0 || unknown_of_[w[a]] < 0 || unknown_of_[w[b]] < 0) continue;
        const Eigen::Index row = unknown_of_[w[a]], col = unknown_of_[w[b]];
        const int* first = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[col];
        const int* last = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[col + 1];
        const int* it = std::lower_bound(first, last, static_cast<int>(row));
        at = static_cast<int32_t>(it - matrix_.innerIndexPtr());
      }
    }
  }
  patches_.resize(faces);
  quads_.resize(size_t{sampler.rows()} * sampler.cols());
}

void CageSystem::reset(const Eigen::SparseMatrix<double>& constant,
                       const Eigen::MatrixX3d& constant_rhs) {
  std::fill(matrix_.valuePtr(), matrix_.valuePtr() + matrix_.nonZeros(), 0.0);
  for (Eigen::Index col = 0; col < constant.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(constant, col); it; ++it)
      matrix_.coeffRef(it.row(), it.col()) += it.value();
  rhs_ = constant_rhs;
  for (QuadSums& q : quads_) {
    if (!q.used) continue;
    q.c.fill(0.0);
    q.r.fill(0.0);
    q.used = false;
  }
}

void CageSystem::add(uint32_t quad, int half, const std::array<double, 3>& bary, double weight,
                     const Eigen::Vector3d& y) {
  if (!(weight > 0)) return;
  QuadSums& q = quads_[quad];
  q.used = true;
  const std::array<int, 3> k =
      half == 0 ? std::array<int, 3>{0, 1, 2} : std::array<int, 3>{0, 2, 3};
  for (int a = 0; a < 3; ++a) {
    const double wa = weight * bary[a];
    if (wa == 0) continue;
    for (int b = 0; b < 3; ++b) q.c[k[a] * 4 + k[b]] += wa * bary[b];
    for (int d = 0; d < 3; ++d) q.r[k[a] * 3 + d] += wa * y[d];
  }
}

// The quads' corner sums through their corners' stencils into their
// patches: G += W^T C W, b += W^T R, W the 4 x 16 corner weights.
void CageSystem::gather() {
  for (Patch& p : patches_) {
    if (!p.used) continue;
    p.g.fill(0.0);
    p.b.fill(0.0);
    p.used = false;
  }
  for (size_t qi = 0; qi < quads_.size(); ++qi) {
    const QuadSums& q = quads_[qi];
    if (!q.used) continue;
    const QuadStencil& st = sampler_.quad(static_cast<uint32_t>(qi));
    Patch& p = patches_[st.face];
    p.used = true;
    std::array<double, 4 * kPatchSize> cw{};  // C W
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const double c = q.c[a * 4 + b];
        if (c == 0) continue;
        for (int j = 0; j < kPatchSize; ++j) cw[a * kPatchSize + j] += c * st.weight[b][j];
      }
    for (int i = 0; i < kPatchSize; ++i) {
      for (int a = 0; a < 4; ++a) {
        const double w = st.weight[a][i];
        if (w == 0) continue;
        double* row = p.g.data() + i * kPatchSize;  // the upper triangle: G is symmetric
        for (int j = i; j < kPatchSize; ++j) row[j] += w * cw[a * kPatchSize + j];
        for (int d = 0; d < 3; ++d) p.b[i * 3 + d] += w * q.r[a * 3 + d];
      }
    }
  }
}

// The patches' sums into the matrix, the locked vertices' part moved to the
// right-hand side.
void CageSystem::scatter(const std::vector<Eigen::Vector3d>& x) {
  double* values = matrix_.valuePtr();
  for (size_t f = 0; f < patches_.size(); ++f) {
    const Patch& p = patches_[f];
    if (!p.used) continue;
    const std::array<int32_t, kPatchSize>& w = sampler_.window(static_cast<uint32_t>(f));
    for (int a = 0; a < kPatchSize; ++a) {
      if (w[a] < 0 || unknown_of_[w[a]] < 0) continue;
      const int32_t row = unknown_of_[w[a]];
      for (int k = 0; k < 3; ++k) rhs_(row, k) += p.b[a * 3 + k];
      for (int b = 0; b < kPatchSize; ++b) {
        const double g = p.g[std::min(a, b) * kPatchSize + std::max(a, b)];
        if (g == 0 || w[b] < 0) continue;
        const int32_t at = slot_[f][a * kPatchSize + b];
        if (at >= 0) {
          values[at] += g;
        } else {
          rhs_.row(row) -= g * x[w[b]].transpose();
        }
      }
    }
  }
}

bool CageSystem::solve(std::vector<Eigen::Vector3d>& x) {
  gather();
  scatter(x);
  if (!analysed_) {
    solver_.analyzePattern(matrix_);
    analysed_ = true;
  }
  solver_.factorize(matrix_);
  if (solver_.info() != Eigen::Success) return false;
  const Eigen::MatrixX3d solution = solver_.solve(rhs_);
  if (solver_.info() != Eigen::Success || !solution.allFinite()) return false;
  for (size_t k = 0; k < vertex_of_.size(); ++k) x[vertex_of_[k]] = solution.row(k).transpose();
  return true;
}

}  // namespace seat
