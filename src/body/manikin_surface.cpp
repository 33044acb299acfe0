// Smooth union of capsules (Quilez's polynomial smooth minimum), polygonised by marching tetrahedra
// (docs/manikin.md).
#include "body/manikin_surface.h"

#include <algorithm>
#include <cmath>

#include "body/marching_tetrahedra.h"
#include "body/mesh_geometry.h"

namespace seat {
namespace {

using Eigen::Vector3d;

// A capsule moved into the pose: its joint's rotation and translation take a
// world point back into the rest frame where the capsule is defined.
struct PosedCapsule {
  const Capsule* capsule;
  Eigen::Matrix3d to_rest;  // transpose of the joint's world rotation
  Vector3d posed_head, rest_head;
  Vector3d lo, hi;  // posed bounding box, padded by the blend radius
  Vector3d axis, width_axis;
  double length;
};

double capsule_distance(const PosedCapsule& pc, const Vector3d& world) {
  const Capsule& c = *pc.capsule;
  const Vector3d p = pc.to_rest * (world - pc.posed_head) + pc.rest_head - c.a;
  const double s = p.dot(pc.axis);
  const double t = pc.length > 0 ? std::clamp(s / pc.length, 0.0, 1.0) : 0.0;
  const double depth = c.a_depth + t * (c.b_depth - c.a_depth);
  const double width = c.a_width + t * (c.b_width - c.a_width);
  const double cap = std::min(depth, width);
  const double excess = s - t * pc.length;  // beyond an end: into the cap
  const double v = p.dot(c.depth_axis) / depth, w = p.dot(pc.width_axis) / width;
  const double e = excess / cap;
  // Scaled so the gradient is about one across the thinner radius.
  return (std::sqrt(v * v + w * w + e * e) - 1.0) * cap;
}

double smooth_min(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

std::vector<PosedCapsule> pose_capsules(const ManikinModel& model, const SkeletonPosed& pose) {
  std::vector<PosedCapsule> out;
  const double pad = model.blend_radius;
  for (const Capsule& c : model.capsules) {
    PosedCapsule pc;
    pc.capsule = &c;
    pc.to_rest = pose.world[c.joint].transpose();
    pc.posed_head = pose.head[c.joint];
    pc.rest_head = model.joints[c.joint].head;
    pc.length = (c.b - c.a).norm();
    pc.axis = pc.length > 0 ? Vector3d((c.b - c.a) / pc.length) : c.depth_axis.unitOrthogonal();
    pc.width_axis = pc.axis.cross(c.depth_axis);
    const double r = std::max({c.a_depth, c.a_width, c.b_depth, c.b_width}) + pad;
    const Eigen::Matrix3d& w = pose.world[c.joint];
    const Vector3d a = pc.posed_head + w * (c.a - pc.rest_head);
    const Vector3d b = pc.posed_head + w * (c.b - pc.rest_head);
    pc.lo = a.cwiseMin(b) - Vector3d::Constant(r);
    pc.hi = a.cwiseMax(b) + Vector3d::Constant(r);
    out.push_back(pc);
  }
  return out;
}

bool in_box(const PosedCapsule& pc, const Vector3d& p, double margin) {
  return (p.array() >= pc.lo.array() - margin).all() && (p.array() <= pc.hi.array() + margin).all();
}

GridSpec grid_around(const std::vector<PosedCapsule>& capsules, double spacing) {
  Vector3d lo = capsules.front().lo, hi = capsules.front().hi;
  for (const PosedCapsule& pc : capsules) {
    lo = lo.cwiseMin(pc.lo);
    hi = hi.cwiseMax(pc.hi);
  }
  lo -= Vector3d::Constant(2 * spacing);
  hi += Vector3d::Constant(2 * spacing);
  GridSpec g;
  g.origin = lo;
  g.spacing = spacing;
  g.nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / spacing)) + 1;
  g.ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / spacing)) + 1;
  g.nz = static_cast<int>(std::ceil((hi.z() - lo.z()) / spacing)) + 1;
  return g;
}

// The field on the grid: negative inside. Each capsule is visited only over
// the samples of its padded box and folded in by the smooth minimum, in
// capsule order; a sample no box covers keeps the padding distance, which is
// positive (only the sign matters that far out).
void sample_field(const std::vector<PosedCapsule>& capsules, const GridSpec& g, double k,
                  SurfaceWorkspace& work) {
  const size_t count = static_cast<size_t>(g.nx) * g.ny * g.nz;
  std::vector<float>& field = work.samples;
  field.assign(count, HUGE_VALF);
  for (const PosedCapsule& pc : capsules) {
    int lo[3], hi[3];
    for (int c = 0; c < 3; ++c) {
      const int n = c == 0 ? g.nx : c == 1 ? g.ny : g.nz;
      lo[c] = std::max(0, static_cast<int>(std::ceil((pc.lo[c] - g.origin[c]) / g.spacing)));
      hi[c] = std::min(n - 1, static_cast<int>(std::floor((pc.hi[c] - g.origin[c]) / g.spacing)));
    }
    for (int z = lo[2]; z <= hi[2]; ++z) {
      for (int y = lo[1]; y <= hi[1]; ++y) {
        size_t at = (static_cast<size_t>(z) * g.ny + y) * g.nx + lo[0];
        for (int x = lo[0]; x <= hi[0]; ++x, ++at) {
          const double d = capsule_distance(pc, g.origin + g.spacing * Vector3d(x, y, z));
          field[at] = static_cast<float>(std::isinf(field[at]) ? d : smooth_min(field[at], d, k));
        }
      }
    }
  }
  for (float& f : field) {
    if (std::isinf(f)) f = static_cast<float>(k);
  }
}

constexpr double kCutoffFalloffs = 6.0;
const double kCutoffWeight = std::exp(-kCutoffFalloffs);

void skin_weights(const ManikinModel& model, const std::vector<PosedCapsule>& capsules,
                  ManikinMesh& mesh) {
  const double falloff = 0.8 * model.blend_radius;
  const double reach = kCutoffFalloffs * falloff;
  const size_t joints = model.joints.size();
  std::vector<double> nearest(joints);
  mesh.joints.resize(mesh.positions.size());
  mesh.weights.resize(mesh.positions.size());
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    std::fill(nearest.begin(), nearest.end(), HUGE_VAL);
    double closest = HUGE_VAL;
    for (const PosedCapsule& pc : capsules) {
      // Weights fade to zero six falloffs beyond the nearest capsule; one
      // outside its box padded by that much need not be measured.
      if (!in_box(pc, mesh.positions[v], reach)) continue;
      const double d = capsule_distance(pc, mesh.positions[v]);
      double& n = nearest[pc.capsule->joint];
      n = std::min(n, d);
      closest = std::min(closest, d);
    }
    // Only the nearest joint and its skeleton neighbours (parent, children)
    // may share the vertex: the other shin, inches away across the gap, is
    // no part of it.
    const size_t own =
        static_cast<size_t>(std::min_element(nearest.begin(), nearest.end()) - nearest.begin());
    for (size_t j = 0; j < joints; ++j) {
      const bool neighbour = j == own || model.joints[j].parent == static_cast<int32_t>(own) ||
                             model.joints[own].parent == static_cast<int32_t>(j);
      if (!neighbour) nearest[j] = HUGE_VAL;
    }
    // The four joints with the nearest capsules, weighted by exp(-distance).
    std::array<int32_t, ManikinMesh::kInfluences> best;
    best.fill(-1);
    for (size_t j = 0; j < joints; ++j) {
      for (int slot = 0; slot < ManikinMesh::kInfluences; ++slot) {
        if (best[slot] < 0 || nearest[j] < nearest[best[slot]]) {
          for (int m = ManikinMesh::kInfluences - 1; m > slot; --m) best[m] = best[m - 1];
          best[slot] = static_cast<int32_t>(j);
          break;
        }
      }
    }
    double sum = 0;
    std::array<double, ManikinMesh::kInfluences> w{};
    for (int slot = 0; slot < ManikinMesh::kInfluences; ++slot) {
      // exp(-x) shifted to reach zero at the cut-off, so weights stay continuous there.
      w[slot] = std::max(0.0, std::exp(-(nearest[best[slot]] - closest) / falloff) - kCutoffWeight);
      sum += w[slot];
    }
    for (int slot = 0; slot < ManikinMesh::kInfluences; ++slot) {
      w[slot] /= sum;
      if (w[slot] < 1e-4) {  // negligible influences are dropped, the rest renormalised
        best[slot] = -1;
      }
    }
    double kept = 0;
    for (int slot = 0; slot < ManikinMesh::kInfluences; ++slot)
      kept += best[slot] >= 0 ? w[slot] : 0;
    for (int slot = 0; slot < ManikinMesh::kInfluences; ++slot) {
      mesh.weights[v][slot] = best[slot] >= 0 ? w[slot] / kept : 0.0;
    }
    mesh.joints[v] = best;
  }
}

uint32_t find_root(std::vector<uint32_t>& parent, uint32_t v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

// Keeps the largest connected piece of the soup, compacting it in place. A
// limb part thinner than the grid spacing (a hand at 3000 vertices) can be
// sampled apart from the rest; such crumbs are sampling artefacts, not body.
void keep_largest_piece(TriangleSoup& soup, SurfaceWorkspace& work) {
  const size_t n = soup.vertices.size();
  std::vector<uint32_t>& parent = work.piece_parent;
  parent.resize(n);
  for (size_t v = 0; v < n; ++v) parent[v] = static_cast<uint32_t>(v);
  for (const auto& t : soup.triangles) {
    parent[find_root(parent, t[1])] = find_root(parent, t[0]);
    parent[find_root(parent, t[2])] = find_root(parent, t[0]);
  }
  std::vector<uint32_t>& size = work.piece_size;
  size.assign(n, 0);
  for (size_t v = 0; v < n; ++v) ++size[find_root(parent, static_cast<uint32_t>(v))];
  const uint32_t largest =
      static_cast<uint32_t>(std::max_element(size.begin(), size.end()) - size.begin());
  if (size[largest] == n) return;  // one piece: the usual case
  std::vector<uint32_t>& renumber = work.renumber;
  renumber.assign(n, UINT32_MAX);
  size_t kept = 0;
  for (size_t v = 0; v < n; ++v) {
    if (find_root(parent, static_cast<uint32_t>(v)) != largest) continue;
    renumber[v] = static_cast<uint32_t>(kept);
    soup.vertices[kept++] = soup.vertices[v];
  }
  soup.vertices.resize(kept);
  size_t t_kept = 0;
  for (const auto& t : soup.triangles) {
    if (renumber[t[0]] != UINT32_MAX)
      soup.triangles[t_kept++] = {renumber[t[0]], renumber[t[1]], renumber[t[2]]};
  }
  soup.triangles.resize(t_kept);
}

}  // namespace

// Samples the field and polygonises it into work.soup (one piece).
void polygonise(const ManikinModel& model, const std::vector<PosedCapsule>& capsules,
                double spacing, SurfaceWorkspace& work) {
  const GridSpec grid = grid_around(capsules, spacing);
  sample_field(capsules, grid, model.blend_radius, work);
  marching_tetrahedra(grid, work.samples, work.edge_vertices, work.soup);
  keep_largest_piece(work.soup, work);
}

SurfaceMeasure measure_manikin_surface(const ManikinModel& model, const SkeletonPosed& pose,
                                       double spacing, SurfaceWorkspace& work) {
  polygonise(model, pose_capsules(model, pose), spacing, work);
  return {work.soup.vertices.size(), enclosed_volume(work.soup.vertices, work.soup.triangles)};
}

ManikinMesh build_manikin_mesh(const ManikinModel& model, const SkeletonPosed& pose, double spacing,
                               Weights weights, SurfaceWorkspace& work) {
  const std::vector<PosedCapsule> capsules = pose_capsules(model, pose);
  polygonise(model, capsules, spacing, work);
  // The mesh takes the soup's arrays: no later pass of this body needs them.
  ManikinMesh mesh;
  mesh.positions = std::move(work.soup.vertices);
  mesh.triangles = std::move(work.soup.triangles);
  mesh.spacing = spacing;
  if (weights == Weights::kWith) skin_weights(model, capsules, mesh);
  return mesh;
}

}  // namespace seat
