// The candidate support points of the pressure model (docs/importance.md;
// thesis 3.5 for which parts are supported): the vertices that may carry
// load, each with its lever arm about the centre of mass, its support
// direction, a tangent basis for the friction pyramid, its area and stiffness.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "body/posed_body.h"
#include "core/progress.h"
#include "importance/importance_settings.h"

namespace seat {

struct SupportPoint {
  uint32_t vertex;
  Eigen::Vector3d lever;               // x - centre of mass, metres
  Eigen::Vector3d direction;           // unit support direction m, into the body
  Eigen::Vector3d tangent1, tangent2;  // with m, a right-handed orthonormal basis
  double area;                         // m^2 of surface that presses along m
  double stiffness;  // N/m^3, the skinning-weighted stiffness of the supported roles
};

struct SupportCandidates {
  std::vector<SupportPoint> points;
  std::vector<double> vertex_area;       // every vertex: a third of its triangles, m^2
  std::vector<double> vertex_stiffness;  // every vertex, N/m^3 (0: not supportable)
  uint64_t supportable_vertices = 0;     // vertices of supported roles, facing or not
};

// Throws SEAT_ERR_UNSUPPORTABLE when no vertex qualifies, with the reason.
SupportCandidates select_support_candidates(const PosedBody& body,
                                            const ImportanceSettings& settings,
                                            const Progress& progress);

}  // namespace seat
