// The sampled limit surface (docs/subdivide.md, "Stencils").
#include "subdivide/surface_sampler.h"

#include <Eigen/Geometry>

#include "core/error.h"

namespace seat {
namespace {

Eigen::Vector3d apply_row(const SparseRows& m, Eigen::Index row,
                          const std::vector<Eigen::Vector3d>& x) {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (SparseRows::InnerIterator it(m, row); it; ++it) out += it.value() * x[it.col()];
  return out;
}

}  // namespace

SurfaceSampler::SurfaceSampler(uint32_t cage_rows, uint32_t cage_cols, uint32_t per_face)
    : cage_rows_(cage_rows),
      cage_cols_(cage_cols),
      per_face_(per_face),
      stencils_(limit_stencils(cage_rows, cage_cols,
                               grid_sample_locations(cage_rows, cage_cols, per_face))) {
  const int32_t rows = static_cast<int32_t>(cage_rows), cols = static_cast<int32_t>(cage_cols);
  windows_.resize(size_t{cage_rows} * cage_cols);
  for (int32_t r = 0; r < rows; ++r) {
    for (int32_t c = 0; c < cols; ++c) {
      std::array<int32_t, kPatchSize>& w = windows_[r * cols + c];
      for (int32_t a = 0; a < 4; ++a) {
        for (int32_t b = 0; b < 4; ++b) {
          const int32_t i = r - 1 + a, j = c - 1 + b;
          w[a * 4 + b] = i < 0 || j < 0 || i > rows || j > cols ? kNoVertex : i * (cols + 1) + j;
        }
      }
    }
  }
  build_quads();
}

// Every sample in a cage face's closure depends only on that face's patch
// window (a bicubic B-spline patch and its boundary variants): checked here,
// as the fit's assembly relies on it.
void SurfaceSampler::build_quads() {
  quads_.resize(size_t{rows()} * cols());
  const uint32_t n = per_face_;
  for (uint32_t i = 0; i < rows(); ++i) {
    for (uint32_t j = 0; j < cols(); ++j) {
      QuadStencil& q = quads_[i * cols() + j];
      const uint32_t r = i / n, c = j / n;
      q.face = r * cage_cols_ + c;
      const std::array<int32_t, kPatchSize>& w = windows_[q.face];
      const std::array<uint32_t, 4> corners = {sample_index(i, j), sample_index(i + 1, j),
                                               sample_index(i + 1, j + 1), sample_index(i, j + 1)};
      for (int k = 0; k < 4; ++k) {
        for (SparseRows::InnerIterator it(stencils_.position, corners[k]); it; ++it) {
          const int32_t v = static_cast<int32_t>(it.col());
          const int32_t a = v / static_cast<int32_t>(cage_cols_ + 1) - static_cast<int32_t>(r) + 1;
          const int32_t b = v % static_cast<int32_t>(cage_cols_ + 1) - static_cast<int32_t>(c) + 1;
          if (a < 0 || a > 3 || b < 0 || b > 3 || w[a * 4 + b] != v)
            fail(SEAT_ERR_INTERNAL,
                 "subdivide: sample %u depends on cage vertex %d outside face %u", corners[k], v,
                 q.face);
          q.weight[k][a * 4 + b] = it.value();
        }
      }
    }
  }
}

void SurfaceSampler::evaluate(const std::vector<Eigen::Vector3d>& x,
                              std::vector<Eigen::Vector3d>& positions,
                              std::vector<Eigen::Vector3d>& normals) const {
  const Eigen::Index count = stencils_.position.rows();
  positions.resize(count);
  normals.resize(count);
  for (Eigen::Index k = 0; k < count; ++k) {
    positions[k] = apply_row(stencils_.position, k, x);
    const Eigen::Vector3d n = apply_row(stencils_.ds, k, x).cross(apply_row(stencils_.dt, k, x));
    normals[k] = n.norm() > 0 ? n.normalized() : Eigen::Vector3d::Zero();
  }
  // Where the derivatives vanish (a degenerate cage), the normal of the
  // quads around the sample stands in.
  for (uint32_t i = 0; i <= rows(); ++i) {
    for (uint32_t j = 0; j <= cols(); ++j) {
      Eigen::Vector3d& n = normals[sample_index(i, j)];
      if (n.squaredNorm() > 0) continue;
      const uint32_t i0 = i > 0 ? i - 1 : i, i1 = i < rows() ? i + 1 : i;
      const uint32_t j0 = j > 0 ? j - 1 : j, j1 = j < cols() ? j + 1 : j;
      const Eigen::Vector3d m =
          (positions[sample_index(i1, j)] - positions[sample_index(i0, j)])
              .cross(positions[sample_index(i, j1)] - positions[sample_index(i, j0)]);
      if (m.norm() > 0) n = m.normalized();
    }
  }
}

}  // namespace seat
