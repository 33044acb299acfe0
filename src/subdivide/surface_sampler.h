// The sampled limit surface of a control cage (docs/subdivide.md,
// "Stencils"): the stencil matrices of one cage topology and sample set,
// built once, and for each surface quad its corners' stencils over the 4 x 4
// control vertices of its patch, which is all the fit assembles.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "subdivide/limit_stencils.h"

namespace seat {

constexpr int kPatchSize = 16;  // a bicubic patch's 4 x 4 control vertices
constexpr int32_t kNoVertex = -1;

// Corner k's weights over its patch window (SurfaceSampler::window).
struct QuadStencil {
  uint32_t face = 0;  // the cage face
  std::array<std::array<double, kPatchSize>, 4> weight{};
};

class SurfaceSampler {
 public:
  // per_face: surface quads along each cage face edge (a power of two, the
  // subdivision levels the cage leaves to the surface).
  SurfaceSampler(uint32_t cage_rows, uint32_t cage_cols, uint32_t per_face);

  uint32_t cage_rows() const { return cage_rows_; }
  uint32_t cage_cols() const { return cage_cols_; }
  uint32_t per_face() const { return per_face_; }
  uint32_t rows() const { return cage_rows_ * per_face_; }  // surface quads
  uint32_t cols() const { return cage_cols_ * per_face_; }
  size_t samples() const { return size_t{rows() + 1} * (cols() + 1); }
  uint32_t sample_index(uint32_t i, uint32_t j) const { return i * (cols() + 1) + j; }

  const SparseRows& position() const { return stencils_.position; }
  // Cage face f = r cols + c: cage vertices (r - 1 .. r + 2) x (c - 1 .. c + 2),
  // row-major, kNoVertex past the cage's edge.
  const std::array<int32_t, kPatchSize>& window(uint32_t face) const { return windows_[face]; }
  // Surface quad q = i cols() + j.
  const QuadStencil& quad(uint32_t q) const { return quads_[q]; }

  // Sample positions and unit normals (ds x dt: towards the body for a cage
  // oriented like the seat grid) of cage vertices x.
  void evaluate(const std::vector<Eigen::Vector3d>& x, std::vector<Eigen::Vector3d>& positions,
                std::vector<Eigen::Vector3d>& normals) const;

 private:
  void build_quads();

  uint32_t cage_rows_, cage_cols_, per_face_;
  LimitStencils stencils_;
  std::vector<std::array<int32_t, kPatchSize>> windows_;
  std::vector<QuadStencil> quads_;
};

}  // namespace seat
