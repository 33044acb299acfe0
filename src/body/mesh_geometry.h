// Closed-form integrals over a triangle mesh: surface area, enclosed volume and
// the centre of mass of the enclosed solid by the divergence theorem (sums of
// signed tetrahedra against a reference point), area-weighted vertex normals,
// and the degenerate-triangle test.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "core/progress.h"

namespace seat {

using Triangles = std::vector<std::array<uint32_t, 3>>;

struct MeshIntegrals {
  double area = 0;
  double volume = 0;  // signed: positive when wound counter-clockwise outside
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();
  uint64_t degenerate_triangles = 0;
};

// A triangle is degenerate when two corners share an index or its area is
// below 1e-12 of its longest edge squared (a sliver with no usable normal).
bool is_degenerate(const std::vector<Eigen::Vector3d>& positions,
                   const std::array<uint32_t, 3>& triangle);

// The signed enclosed volume alone (no degenerate-triangle test), for passes
// that need nothing else.
double enclosed_volume(const std::vector<Eigen::Vector3d>& positions, const Triangles& triangles);

MeshIntegrals integrate_mesh(const std::vector<Eigen::Vector3d>& positions,
                             const Triangles& triangles);

// Sum over each vertex's triangles of (b - a) x (c - a): twice the
// area-weighted normal, not normalised (a zero sum means no usable triangle).
std::vector<Eigen::Vector3d> area_weighted_normal_sums(
    const std::vector<Eigen::Vector3d>& positions, const Triangles& triangles);

// Vertex areas: a third of each incident triangle (degenerate ones add 0).
std::vector<double> vertex_areas(const std::vector<Eigen::Vector3d>& positions,
                                 const Triangles& triangles, const Progress& progress);

}  // namespace seat
