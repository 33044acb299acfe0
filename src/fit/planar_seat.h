// The seat's supporting faces made planar (docs/template.md, "Planar
// supporting faces"): a host splits each quad into triangles, and a
// supporting face that is not planar is two triangles at an angle, not the
// plane it was fitted to.
#pragma once

#include <vector>

#include "body/posed_body.h"
#include "core/progress.h"
#include "grid/seat_grid.h"

namespace seat {

// How the projection moves the corners (docs/template.md, "Planar
// supporting faces"): kFree, by full least-change steps in any direction;
// kShortSteps, by steps shortened until they break no face; kAlongNormals,
// shortened steps along each corner's supporting normal
// (grid/planar_faces.h, support_normals), which keeps the outlines the
// supported share is measured in nearly where they were.
enum class PlanarMove { kFree, kShortSteps, kAlongNormals };

// Per grid vertex, what moving it costs the projection
// (grid/planar_faces.h): a corner near the body carries it, so it costs up
// to 1 + contact_cost where it touches the body, 1 where it is far.
std::vector<double> contact_costs(const PosedBody& body, const SeatGrid& grid, double contact_cost,
                                  const Progress& progress);

// The supporting faces projected onto planarity with the vertices near the
// body held hardest, then the convexity pass (fit/penetration_repair.h),
// which moves the corners of faces the projection left reflex; the two
// take turns a few times. border: the ground ring is pinned.
void planarize_seat(const PosedBody& body, SeatGrid& grid, bool border, double contact_cost,
                    const Progress& progress, PlanarMove move = PlanarMove::kFree);

}  // namespace seat
