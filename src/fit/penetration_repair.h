// Keeping the fitted grid out of the body (docs/template.md, "Repair"). The grid's
// vertices are averages of line intersections (thesis 4.3.2), so its faces
// leave the fitted planes and may cut into the body where the planes did
// not. Each face that holds body vertices deeper than their softness is
// pushed back along its normal, a few passes until none does. A deviation
// from the thesis, which left such cuts to the optimisation (docs/template.md).
#pragma once

#include <cstdint>
#include <vector>

#include "body/posed_body.h"
#include "core/progress.h"
#include "geometry/body_proximity.h"
#include "grid/seat_grid.h"

namespace seat {

// Moves grid vertices, except those pinned (the floor rectangle's); returns
// the deepest cut left (m, beyond softness).
double push_faces_out_of_body(const PosedBody& body, const std::vector<double>& softness,
                              SeatGrid& grid, const Progress& progress,
                              const std::vector<uint8_t>* pinned = nullptr);

// Faces that are not convex quads (a corner inside the triangle of the other
// three, or a twist) have that corner moved half-way to just past the line
// through its neighbours, a few passes. Pinned vertices stay. Returns the faces left.
int make_faces_convex(SeatGrid& grid, const std::vector<uint8_t>* pinned = nullptr);

// The last repair, on the whole grid with its rings: the metrics' own
// inside-the-solid query (geometry/body_proximity.h) names each body vertex
// deeper than its softness and the face it lies behind; those faces move
// back along their normals, the faces are made convex again, a few passes.
// Keeps the passes' best grid (no vertex further than 6 cm from where it
// started); returns whether that grid differs from the one handed in (a cut
// deeper than a vertex may move leaves it as it was, and so its metrics).
// first: the grid's cuts where the metrics already found them (saves a query).
bool clear_cuts(const PosedBody& body, const std::vector<double>& softness, SeatGrid& grid,
                const std::vector<uint8_t>* pinned, const Progress& progress,
                const FaceCuts* first = nullptr);

}  // namespace seat
