// OpenSubdiv's stencils as sparse matrices (docs/subdivide.md, "Stencils").
// Only this file includes OpenSubdiv, and nothing of it leaves it: the
// library links libosdCPU privately.
#include "subdivide/limit_stencils.h"

#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>
#include <algorithm>
#include <memory>

#include "core/error.h"
#include "subdivide/grid_topology.h"

namespace seat {
namespace {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;
using Triplets = std::vector<Eigen::Triplet<double>>;

// A regular grid needs no isolation around extraordinary vertices (it has
// none); the level only bounds the work should a later control mesh have them.
constexpr int kMaxIsolation = 4;

void add_rows(const std::vector<int>& sizes, const std::vector<Far::Index>& offsets,
              const std::vector<Far::Index>& indices, const double* weights, Triplets& out) {
  for (size_t k = 0; k < sizes.size(); ++k)
    for (int j = 0; j < sizes[k]; ++j) {
      const size_t at = static_cast<size_t>(offsets[k]) + j;
      if (weights[at] != 0) out.emplace_back(static_cast<int>(k), indices[at], weights[at]);
    }
}

SparseRows to_matrix(const Triplets& t, size_t rows, size_t cols) {
  SparseRows m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

}  // namespace

std::unique_ptr<Far::TopologyRefiner> grid_refiner(uint32_t rows, uint32_t cols) {
  if (rows == 0 || cols == 0)
    fail(SEAT_ERR_INTERNAL, "subdivide: an empty %u x %u grid", rows, cols);
  const int faces = static_cast<int>(rows * cols);
  std::vector<int> counts(faces, 4), indices;
  indices.reserve(4 * faces);
  for (uint32_t r = 0; r < rows; ++r) {
    for (uint32_t c = 0; c < cols; ++c) {
      const int v = static_cast<int>(r * (cols + 1) + c), up = static_cast<int>(cols + 1);
      indices.insert(indices.end(), {v, v + up, v + up + 1, v + 1});
    }
  }
  Far::TopologyDescriptor desc;
  desc.numVertices = static_cast<int>((rows + 1) * (cols + 1));
  desc.numFaces = faces;
  desc.numVertsPerFace = counts.data();
  desc.vertIndicesPerFace = indices.data();
  // The default, VTX_BOUNDARY_NONE, drops every boundary face from the limit
  // surface: the seat's edge would vanish.
  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  std::unique_ptr<Far::TopologyRefiner> refiner(
      Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, sdc)));
  if (!refiner)
    fail(SEAT_ERR_INTERNAL, "subdivide: OpenSubdiv rejected a %u x %u grid", rows, cols);
  return refiner;
}

LimitStencils limit_stencils(uint32_t rows, uint32_t cols,
                             const std::vector<LimitLocation>& locations) {
  std::unique_ptr<Far::TopologyRefiner> refiner = grid_refiner(rows, cols);
  // Limit stencils come from the patches: without a patch table, uniform
  // refinement gives the bilinear points of the last level instead.
  Far::PatchTableFactory::Options patch_options(kMaxIsolation);
  patch_options.SetPatchPrecision<double>();
  patch_options.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
  patch_options.useInfSharpPatch = true;
  refiner->RefineAdaptive(patch_options.GetRefineAdaptiveOptions());
  std::unique_ptr<const Far::PatchTable> patches(
      Far::PatchTableFactory::Create(*refiner, patch_options));

  // Each face's locations, in face order; `order` maps them back.
  const uint32_t faces = rows * cols;
  std::vector<std::vector<double>> s(faces), t(faces);
  std::vector<std::vector<size_t>> order(faces);
  for (size_t k = 0; k < locations.size(); ++k) {
    const LimitLocation& l = locations[k];
    if (l.face >= faces)
      fail(SEAT_ERR_INTERNAL, "subdivide: location on face %u of %u", l.face, faces);
    s[l.face].push_back(std::clamp(l.s, 0.0, 1.0));
    t[l.face].push_back(std::clamp(l.t, 0.0, 1.0));
    order[l.face].push_back(k);
  }
  using Factory = Far::LimitStencilTableFactoryReal<double>;
  Factory::LocationArrayVec arrays;
  std::vector<size_t> row_of;  // stencil k is location row_of[k]
  for (uint32_t f = 0; f < faces; ++f) {
    if (s[f].empty()) continue;
    Factory::LocationArray a;
    a.ptexIdx = static_cast<int>(f);  // one ptex face per quad
    a.numLocations = static_cast<int>(s[f].size());
    a.s = s[f].data();
    a.t = t[f].data();
    arrays.push_back(a);
    row_of.insert(row_of.end(), order[f].begin(), order[f].end());
  }
  Factory::Options options;
  options.generate1stDerivatives = true;
  std::unique_ptr<const Far::LimitStencilTableReal<double>> table(
      Factory::Create(*refiner, arrays, nullptr, patches.get(), options));
  if (!table || static_cast<size_t>(table->GetNumStencils()) != locations.size())
    fail(SEAT_ERR_INTERNAL, "subdivide: %d limit stencils for %zu locations",
         table ? table->GetNumStencils() : 0, locations.size());

  Triplets p, ds, dt;
  add_rows(table->GetSizes(), table->GetOffsets(), table->GetControlIndices(),
           table->GetWeights().data(), p);
  add_rows(table->GetSizes(), table->GetOffsets(), table->GetControlIndices(),
           table->GetDuWeights().data(), ds);
  add_rows(table->GetSizes(), table->GetOffsets(), table->GetControlIndices(),
           table->GetDvWeights().data(), dt);
  for (Triplets* list : {&p, &ds, &dt})
    for (Eigen::Triplet<double>& e : *list)
      e = Eigen::Triplet<double>(static_cast<int>(row_of[e.row()]), e.col(), e.value());
  const size_t vertices = size_t{rows + 1} * (cols + 1);
  return {to_matrix(p, locations.size(), vertices), to_matrix(ds, locations.size(), vertices),
          to_matrix(dt, locations.size(), vertices)};
}

std::vector<LimitLocation> grid_sample_locations(uint32_t rows, uint32_t cols, uint32_t per_face) {
  std::vector<LimitLocation> out;
  const uint32_t n = std::max(per_face, 1u);
  out.reserve(size_t{rows * n + 1} * (cols * n + 1));
  for (uint32_t i = 0; i <= rows * n; ++i) {
    const uint32_t r = std::min(i / n, rows - 1);
    for (uint32_t j = 0; j <= cols * n; ++j) {
      const uint32_t c = std::min(j / n, cols - 1);
      out.push_back({r * cols + c, double(i - r * n) / n, double(j - c * n) / n});
    }
  }
  return out;
}

SparseRows refine_once(uint32_t rows, uint32_t cols) {
  std::unique_ptr<Far::TopologyRefiner> refiner = grid_refiner(rows, cols);
  refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(1));
  Far::StencilTableFactoryReal<double>::Options options;
  options.generateIntermediateLevels = false;
  options.generateOffsets = true;
  std::unique_ptr<const Far::StencilTableReal<double>> table(
      Far::StencilTableFactoryReal<double>::Create(*refiner, options));
  const Far::TopologyLevel& base = refiner->GetLevel(0);
  const uint32_t out_cols = 2 * cols + 1;
  const size_t refined = size_t{2 * rows + 1} * out_cols;
  if (!table || static_cast<size_t>(table->GetNumStencils()) != refined)
    fail(SEAT_ERR_INTERNAL, "subdivide: %d refinement stencils for %zu vertices",
         table ? table->GetNumStencils() : 0, refined);
  // Where each refined vertex sits in the refined grid.
  std::vector<int> grid_index(refined, -1);
  auto put = [&](Far::Index child, uint32_t i, uint32_t j) {
    grid_index[static_cast<size_t>(child)] = static_cast<int>(i * out_cols + j);
  };
  for (uint32_t r = 0; r <= rows; ++r) {
    for (uint32_t c = 0; c <= cols; ++c) {
      const Far::Index v = static_cast<Far::Index>(r * (cols + 1) + c);
      put(base.GetVertexChildVertex(v), 2 * r, 2 * c);
      if (r < rows) put(base.GetEdgeChildVertex(base.FindEdge(v, v + cols + 1)), 2 * r + 1, 2 * c);
      if (c < cols) put(base.GetEdgeChildVertex(base.FindEdge(v, v + 1)), 2 * r, 2 * c + 1);
      if (r < rows && c < cols)
        put(base.GetFaceChildVertex(static_cast<Far::Index>(r * cols + c)), 2 * r + 1, 2 * c + 1);
    }
  }
  Triplets t;
  add_rows(table->GetSizes(), table->GetOffsets(), table->GetControlIndices(),
           table->GetWeights().data(), t);
  for (Eigen::Triplet<double>& e : t) {
    const int at = grid_index[static_cast<size_t>(e.row())];
    if (at < 0) fail(SEAT_ERR_INTERNAL, "subdivide: refined vertex %d has no grid place", e.row());
    e = Eigen::Triplet<double>(at, e.col(), e.value());
  }
  return to_matrix(t, refined, size_t{rows + 1} * (cols + 1));
}

}  // namespace seat
