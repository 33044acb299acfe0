// Poses the template model cannot seat (thesis 3.4 "impossible poses", 7.2.5,
// 8.2.1), told apart before any fitting so the host hears why rather than
// getting a broken seat. docs/template.md gives each test and threshold.
#pragma once

#include "body/posed_body.h"
#include "importance/importance_map.h"

namespace seat {

// Throws SEAT_ERR_UNSUPPORTED_POSE for a pose without seat contact
// (standing, half standing), with the reason. Every other pose is seated.
void screen_pose(const PosedBody& body, const ImportanceMap& map);

// The thighs' heading from forward (radians, + towards the person's right):
// past 45 degrees the person sits sideways, seated in the thighs' frame.
double thigh_yaw(const PosedBody& body);
bool sitting_sideways(const PosedBody& body);

// Both shins run backwards from the knees by more than half their length:
// the feet are tucked under the body (kneeling).
bool feet_under_body(const PosedBody& body);

// Both shins run forward within 45 degrees of level: legs stretched out in
// front, as on a low lounge chair, which a leg rest carries.
bool legs_stretched_out(const PosedBody& body);

}  // namespace seat
