// Canonical bone roles and the ones the template needs (thesis 3.3, 4.3.1).
#include "body/roles.h"

#include "seat.h"

namespace seat {
namespace {

const char* const kRoleNames[SEAT_ROLE_COUNT] = {
    "other",     "pelvis",     "spine_lower", "spine_middle", "spine_upper", "neck",
    "head",      "clavicle_l", "clavicle_r",  "upper_arm_l",  "upper_arm_r", "forearm_l",
    "forearm_r", "hand_l",     "hand_r",      "thigh_l",      "thigh_r",     "shin_l",
    "shin_r",    "foot_l",     "foot_r",      "toes_l",       "toes_r"};

}  // namespace

const int32_t kRequiredRoles[] = {SEAT_ROLE_PELVIS,  kAnySpine,        SEAT_ROLE_THIGH_L,
                                  SEAT_ROLE_THIGH_R, SEAT_ROLE_SHIN_L, SEAT_ROLE_SHIN_R,
                                  SEAT_ROLE_FOOT_L,  SEAT_ROLE_FOOT_R};
const int kRequiredRoleCount = static_cast<int>(sizeof kRequiredRoles / sizeof kRequiredRoles[0]);

bool is_role(int32_t role) { return role >= 0 && role < SEAT_ROLE_COUNT; }

const char* role_name(int32_t role) { return is_role(role) ? kRoleNames[role] : nullptr; }

}  // namespace seat
