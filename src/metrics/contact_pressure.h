// The elastic bed's contact pressure per vertex (docs/metrics.md, "Contact
// pressure per vertex"): on the body, what each vertex's spring pushes with;
// on the seat, the same pressures splatted onto the surface's vertices, so a
// host can colour either mesh.
#pragma once

#include <cstddef>
#include <vector>

#include "core/progress.h"
#include "geometry/seat_surface_query.h"
#include "metrics/elastic_bed.h"

namespace seat {

// Pa per body vertex: the contact's pressure, 0 where the body does not press.
// A per-vertex array of a large body: filled with cancel points
// (docs/cancel.md, "Fresh memory").
std::vector<double> body_contact_pressure(const std::vector<BedContact>& contacts,
                                          size_t body_vertices, const Progress& progress);

// Pa per seat vertex: each contact's force p A and area A are shared among
// the corners of the triangle it presses on by the barycentric coordinates
// of its closest point; a vertex's pressure is the force it received over
// the area it received (0 where none). So it is an area-weighted mean of the
// body pressures around it: between their least and largest, and the
// received areas times these pressures sum to the load.
std::vector<double> splat_contact_pressure(const std::vector<BedContact>& contacts,
                                           const SeatSurface& surface, size_t seat_vertices,
                                           const Progress& progress);

}  // namespace seat
