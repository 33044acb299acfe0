// Large bodies for the benchmarks, made through seat.h only: a body's mesh
// split by midpoint subdivision (each triangle into four), its skin weights
// carried to the new vertices.
#pragma once

#include "body_io.h"
#include "seat.h"

namespace seat_app {

// Splits every triangle into four at its edge midpoints, `levels` times
// (about four times the vertices each). A new vertex takes the mean of its
// edge's two weight rows, kept to the body's influences a vertex (the largest,
// summing to 1). The normals are dropped: the library estimates them.
void subdivide_body(BodyArrays& body, int levels);

// seat_body_create over the arrays (metres, Z up: the frame read_body gives
// for a manikin). Returns the status; *out is the body on success.
seat_status_t create_body_from_arrays(seat_context_t* ctx, const BodyArrays& body,
                                      seat_body_t** out);

}  // namespace seat_app
