// Body statistics (seat.h, seat_body_stats_t) in the internal frame and SI units:
// extents, surface area, enclosed volume and centre of mass (thesis 6.2.2
// needs the body's weight and its point of action for the pressure model),
// mass, and the vertex count per role from the skinning weights.
#pragma once

#include "body/posed_body.h"

namespace seat {

// Density of the human body used when the caller gives no mass (kg/m^3).
constexpr double kBodyDensity = 1010.0;

// The role whose joints carry the largest summed weight of vertex v; ties go
// to the lower role number so the result is deterministic.
int32_t dominant_role(const PosedBody& body, size_t v);

// FNV-1a over the positions and triangles: tells apart the bodies a map or
// result was made from (not a cryptographic hash).
uint64_t body_fingerprint(const PosedBody& body);

// given_mass_kg 0 means "volume x kBodyDensity".
BodyStats compute_body_stats(const PosedBody& body, double given_mass_kg);

}  // namespace seat
