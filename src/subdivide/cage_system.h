// The weighted fitting's linear least-squares problem over the free control
// vertices (docs/subdivide.md, "The solve"): every term is a point-to-point
// distance a . X - y with a over one patch's 4 x 4 control vertices, so the
// three coordinates share one sparse normal matrix, whose pattern is fixed by
// the cage's topology and factorised symbolically once.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <array>
#include <cstdint>
#include <vector>

#include "subdivide/surface_sampler.h"

namespace seat {

class CageSystem {
 public:
  // locked: per cage vertex. smoothing: the constant part (the thin-plate
  // term and the anchor), a symmetric matrix over all cage vertices whose
  // pattern lies within the patch windows, and its right-hand side.
  CageSystem(const SurfaceSampler& sampler, const std::vector<uint8_t>& locked);
  size_t unknowns() const { return vertex_of_.size(); }
  // The unknown of cage vertex v, or -1 for a locked one.
  int32_t unknown_of(uint32_t v) const { return unknown_of_[v]; }

  // Starts a new system from the constant part.
  void reset(const Eigen::SparseMatrix<double>& constant, const Eigen::MatrixX3d& constant_rhs);
  // Adds weight |p(X) - y|^2 for the surface point p of surface quad `quad`
  // with barycentrics `bary` over its triangle `half` (SampledSurface's).
  void add(uint32_t quad, int half, const std::array<double, 3>& bary, double weight,
           const Eigen::Vector3d& y);
  // Solves and writes the free vertices of x (locked ones are read as they
  // are). False, leaving x as it was, when the factorisation fails.
  bool solve(std::vector<Eigen::Vector3d>& x);

 private:
  // A surface quad's terms in its corners: sum w b_k b_l and sum w b_k y.
  struct QuadSums {
    std::array<double, 16> c{};
    std::array<double, 12> r{};
    bool used = false;
  };
  struct Patch {
    std::array<double, kPatchSize * kPatchSize> g{};
    std::array<double, kPatchSize * 3> b{};
    bool used = false;
  };
  void gather();
  void scatter(const std::vector<Eigen::Vector3d>& x);

  const SurfaceSampler& sampler_;
  std::vector<int32_t> unknown_of_;  // per cage vertex: its unknown, or -1 when locked
  std::vector<uint32_t> vertex_of_;  // per unknown
  Eigen::SparseMatrix<double> matrix_;
  Eigen::MatrixX3d rhs_;
  // Per face, per window slot pair: the entry of matrix_'s values, or -1.
  std::vector<std::array<int32_t, kPatchSize * kPatchSize>> slot_;
  std::vector<QuadSums> quads_;
  std::vector<Patch> patches_;
  // The unknowns are numbered row by row of the cage, so the matrix is banded
  // (a patch spans four rows): the natural order factorises with little fill.
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>
      solver_;
  bool analysed_ = false;
};

}  // namespace seat
