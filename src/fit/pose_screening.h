// Poses the template model cannot seat (thesis 3.4 "impossible poses", 7.2.5,
// 8.2.1), told apart before any fitting so the host hears why rather than
// getting a broken seat. docs/template.md gives each test and threshold.
#pragma once

#include "body/posed_body.h"
#include "importance/importance_map.h"

namespace seat {

// Throws SEAT_ERR_UNSUPPORTED_POSE with the reason.
void screen_pose(const PosedBody& body, const ImportanceMap& map);

// Both shins run forward within 45 degrees of level: legs stretched out in
// front, as on a low lounge chair, which a leg rest carries.
bool legs_stretched_out(const PosedBody& body);

}  // namespace seat
