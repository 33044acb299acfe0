// seat body --bvh: one frame of a motion-capture clip as bone directions per
// role (retargeting by bone directions, as docs/fixture_format.md
// describes); the manikin takes them as seat_manikin_params_t.bone_directions
// and keeps its own proportions.
#pragma once

#include <string>
#include <vector>

namespace seat_app {

// SEAT_ROLE_COUNT x 3 directions in the internal frame (zero rows for roles
// the clip lacks). Throws std::runtime_error on a bad file or frame.
std::vector<double> bvh_bone_directions(const std::string& path, int frame,
                                        const std::string& role_table, const std::string& role_map);

}  // namespace seat_app
