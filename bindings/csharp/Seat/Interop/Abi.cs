// The constants of include/seat.h (enum values and numeric #defines), one to
// one, in the header's order. Part of the raw layer: see Native.cs.
using System;

namespace Seat.Interop {

  /// <summary>Every constant of seat.h: enum values and numeric #defines.</summary>
  public static class Abi {
    // version: the header these declarations were written against
    public const uint SEAT_VERSION_MAJOR = 0;
    public const uint SEAT_VERSION_MINOR = 8;
    public const uint SEAT_VERSION_PATCH = 0;
    public const uint SEAT_MAX_STRUCT_SIZE = 65536;
    public const uint SEAT_VERSION_NUMBER =
        SEAT_VERSION_MAJOR * 10000 + SEAT_VERSION_MINOR * 100 + SEAT_VERSION_PATCH;
    // status codes
    public const int SEAT_OK = 0;
    public const int SEAT_ERR_INVALID_ARGUMENT = 1;
    public const int SEAT_ERR_INVALID_INPUT = 2;
    public const int SEAT_ERR_OUT_OF_MEMORY = 3;
    public const int SEAT_ERR_CANCELLED = 4;
    public const int SEAT_ERR_NO_CONVERGENCE = 5;
    public const int SEAT_ERR_INTERNAL = 6;
    public const int SEAT_ERR_BUFFER_TOO_SMALL = 7;
    public const int SEAT_ERR_BAD_COUNT = 8;
    public const int SEAT_ERR_SIZE_OVERFLOW = 9;
    public const int SEAT_ERR_BAD_STRIDE = 10;
    public const int SEAT_ERR_BAD_ARRAY_TYPE = 11;
    public const int SEAT_ERR_NOT_FINITE = 12;
    public const int SEAT_ERR_ZERO_NORMAL = 13;
    public const int SEAT_ERR_INDEX_OUT_OF_RANGE = 14;
    public const int SEAT_ERR_NEGATIVE_WEIGHT = 15;
    public const int SEAT_ERR_ZERO_WEIGHT_SUM = 16;
    public const int SEAT_ERR_BAD_PARENT = 17;
    public const int SEAT_ERR_SKELETON_CYCLE = 18;
    public const int SEAT_ERR_BAD_ROLE = 19;
    public const int SEAT_ERR_MISSING_ROLE = 20;
    public const int SEAT_ERR_BODY_SCALE = 21;
    public const int SEAT_ERR_MIRRORED = 22;
    public const int SEAT_ERR_INVERTED_MESH = 23;
    public const int SEAT_ERR_OUT_OF_RANGE = 24;
    public const int SEAT_ERR_UNSUPPORTABLE = 25;
    public const int SEAT_ERR_UNSUPPORTED_POSE = 26;
    public const int SEAT_ERR_ROTATED = 27;
    // stages
    public const int SEAT_STAGE_IMPORTANCE = 0;
    public const int SEAT_STAGE_FIT = 1;
    public const int SEAT_STAGE_OPTIMIZE = 2;
    public const int SEAT_STAGE_METRICS = 3;
    public const int SEAT_STAGE_WEIGHTED_FIT = 4;
    // scalar types
    public const int SEAT_SCALAR_F32 = 1;
    public const int SEAT_SCALAR_F64 = 2;
    public const int SEAT_SCALAR_I32 = 3;
    public const int SEAT_SCALAR_U32 = 4;
    // roles
    public const int SEAT_ROLE_OTHER = 0;
    public const int SEAT_ROLE_PELVIS = 1;
    public const int SEAT_ROLE_SPINE_LOWER = 2;
    public const int SEAT_ROLE_SPINE_MIDDLE = 3;
    public const int SEAT_ROLE_SPINE_UPPER = 4;
    public const int SEAT_ROLE_NECK = 5;
    public const int SEAT_ROLE_HEAD = 6;
    public const int SEAT_ROLE_CLAVICLE_L = 7;
    public const int SEAT_ROLE_CLAVICLE_R = 8;
    public const int SEAT_ROLE_UPPER_ARM_L = 9;
    public const int SEAT_ROLE_UPPER_ARM_R = 10;
    public const int SEAT_ROLE_FOREARM_L = 11;
    public const int SEAT_ROLE_FOREARM_R = 12;
    public const int SEAT_ROLE_HAND_L = 13;
    public const int SEAT_ROLE_HAND_R = 14;
    public const int SEAT_ROLE_THIGH_L = 15;
    public const int SEAT_ROLE_THIGH_R = 16;
    public const int SEAT_ROLE_SHIN_L = 17;
    public const int SEAT_ROLE_SHIN_R = 18;
    public const int SEAT_ROLE_FOOT_L = 19;
    public const int SEAT_ROLE_FOOT_R = 20;
    public const int SEAT_ROLE_TOES_L = 21;
    public const int SEAT_ROLE_TOES_R = 22;
    public const int SEAT_ROLE_COUNT = 23;
    public const int SEAT_ROLE_CAPACITY = 32;
    // axes
    public const int SEAT_AXIS_DEFAULT = 0;
    public const int SEAT_AXIS_POS_X = 1;
    public const int SEAT_AXIS_NEG_X = 2;
    public const int SEAT_AXIS_POS_Y = 3;
    public const int SEAT_AXIS_NEG_Y = 4;
    public const int SEAT_AXIS_POS_Z = 5;
    public const int SEAT_AXIS_NEG_Z = 6;
    // body
    public const uint SEAT_BODY_DESC_MIN_SIZE = 296;  // offsetof(seat_body_desc_t, units_per_metre)
    // posing
    public const int SEAT_ROTATION_LOCAL = 0;
    public const int SEAT_ROTATION_WORLD = 1;
    // poses
    public const int SEAT_POSE_UPRIGHT = 0;
    public const int SEAT_POSE_RECLINED_100 = 1;
    public const int SEAT_POSE_RECLINED_110 = 2;
    public const int SEAT_POSE_RECLINED_120 = 3;
    public const int SEAT_POSE_LEGS_ON_FOOTREST = 4;
    public const int SEAT_POSE_ASYMMETRIC_LEGS = 5;
    public const int SEAT_POSE_ONE_LEG_STRETCHED = 6;
    public const int SEAT_POSE_HANDS_ON_LAP = 7;
    public const int SEAT_POSE_FOREARMS_ON_ARMRESTS = 8;
    public const int SEAT_POSE_SLOUCHED = 9;
    public const int SEAT_POSE_CROSSED_LEGS = 10;
    public const int SEAT_POSE_ANKLE_ON_KNEE = 11;
    public const int SEAT_POSE_LEAN_FORWARD_ELBOWS_ON_KNEES = 12;
    public const int SEAT_POSE_LEAN_FORWARD_NO_BACK = 13;
    public const int SEAT_POSE_SIDEWAYS = 14;
    public const int SEAT_POSE_FEET_TUCKED_UNDER = 15;
    public const int SEAT_POSE_HIGH_STOOL_DANGLING = 16;
    public const int SEAT_POSE_HALF_STANDING_WALL = 17;
    public const int SEAT_POSE_CHAISE_LYING_BACK = 18;
    public const int SEAT_POSE_STANDING = 19;
    public const int SEAT_POSE_COUNT = 20;
    public const double SEAT_MANIKIN_STATURE_DEFAULT_M = 1.75;
    public const double SEAT_MANIKIN_STATURE_MIN_M = 1.40;
    public const double SEAT_MANIKIN_STATURE_MAX_M = 2.10;
    public const double SEAT_MANIKIN_MASS_DEFAULT_KG = 75.0;
    public const double SEAT_MANIKIN_MASS_MIN_KG = 40.0;
    public const double SEAT_MANIKIN_MASS_MAX_KG = 150.0;
    public const int SEAT_MANIKIN_VERTICES_DEFAULT = 12000;
    public const int SEAT_MANIKIN_VERTICES_MIN = 3000;
    public const int SEAT_MANIKIN_VERTICES_MAX = 50000;
    // importance map
    public const uint SEAT_IMPORTANCE_FRICTIONLESS = 1;
    public const uint SEAT_IMPORTANCE_FLOOR = 2;
    public const uint SEAT_IMPORTANCE_FRONT_SUPPORT = 4;
    public const uint SEAT_IMPORTANCE_THROUGH_BODY = 8;
    public const uint SEAT_IMPORTANCE_DEFAULT_ROLES = 0x007F9F9Eu;
    public const uint SEAT_ROLES_NONE = 0x80000000u;
    // the seat
    public const uint SEAT_MODEL_ADVANCED = 0;
    public const uint SEAT_MODEL_INITIAL = 1;
    public const uint SEAT_GENERATE_NO_ARMRESTS = 1;
    public const uint SEAT_GENERATE_NO_BORDER = 2;
    public const uint SEAT_GENERATE_NO_SPECIAL_CASES = 4;
    public const uint SEAT_GENERATE_HEADREST = 8;
    public const uint SEAT_GENERATE_FLOOR_HEIGHT = 16;
    public const uint SEAT_GENERATE_ALLOW_INVALID = 32;
    public const uint SEAT_GENERATE_NO_OPTIMIZE = 64;
    public const uint SEAT_GENERATE_NO_WEIGHTED_FITTING = 128;
    public const uint SEAT_GENERATE_GRID_CAGE = 256;
    public const uint SEAT_GENERATE_GENERIC_PATCH = 512; // 0.8.0
    public const int SEAT_ROW_FEET = 0;
    public const int SEAT_ROW_SHINS = 1;
    public const int SEAT_ROW_THIGHS = 2;
    public const int SEAT_ROW_SEAT = 3;
    public const int SEAT_ROW_LOWER_BACK = 4;
    public const int SEAT_ROW_MIDDLE_BACK = 5;
    public const int SEAT_ROW_UPPER_BACK = 6;
    public const int SEAT_ROW_COUNT = 7;
    public const int SEAT_PART_ARMREST_LEFT = 7;
    public const int SEAT_PART_ARMREST_RIGHT = 8;
    public const int SEAT_PART_HEADREST = 9;
    public const int SEAT_PART_NONE = -1;
    public const int SEAT_FACE_SUPPORT = 0;
    public const int SEAT_FACE_CONNECTOR = 1;
    public const int SEAT_FACE_ARMREST = 2;
    public const int SEAT_FACE_BORDER = 3;
    public const int SEAT_FACE_GROUND = 4;
    public const int SEAT_FIT_PCA = 0;
    public const int SEAT_FIT_RANSAC = 1;
    public const int SEAT_FIT_FIXED_RANSAC = 2;
    public const int SEAT_FIT_SKELETON = 3;
    public const uint SEAT_INVALID_SELF_INTERSECTION = 1;
    public const uint SEAT_INVALID_NON_CONVEX = 2;
    public const uint SEAT_INVALID_SHORT_EDGE = 4;
    public const uint SEAT_STRUCTURE_STOOL = 1;
    public const uint SEAT_STRUCTURE_MERGED_FEET = 2;
    public const uint SEAT_STRUCTURE_MERGED_SHINS = 4;
    public const uint SEAT_STRUCTURE_MERGED_THIGHS = 8;
    public const uint SEAT_STRUCTURE_ARMREST_LEFT = 16;
    public const uint SEAT_STRUCTURE_ARMREST_RIGHT = 32;
    public const uint SEAT_STRUCTURE_HEADREST = 64;
    public const uint SEAT_STRUCTURE_LEG_REST = 128;
    public const uint SEAT_STRUCTURE_KNEELING = 256;
    public const uint SEAT_FIT_STEP_TEMPLATE = 0;
    public const uint SEAT_FIT_STEP_NO_ARMRESTS = 1;
    public const uint SEAT_FIT_STEP_MERGED_LEGS = 2;
    public const uint SEAT_FIT_STEP_LEG_REST = 3;
    public const uint SEAT_FIT_STEP_NARROW_OUTER = 4;
    public const uint SEAT_FIT_STEP_SKELETON_ROWS = 5;
    public const uint SEAT_ARMREST_NOT_TRIED = 0;
    public const uint SEAT_ARMREST_ACCEPTED = 1;
    public const uint SEAT_ARMREST_NO_LOAD = 2;
    public const uint SEAT_ARMREST_NOT_LEVEL = 3;
    public const uint SEAT_ARMREST_TOO_SMALL = 4;
    public const uint SEAT_ARMREST_OVER_SEAT = 5;
    public const uint SEAT_ARMREST_CUTS_BODY = 6;
    public const uint SEAT_ARMREST_BLOCKED = 7;
    public const uint SEAT_ARMREST_BROKE_SEAT = 8;
    public const uint SEAT_OPTIMIZE_OFF = 0;
    public const uint SEAT_OPTIMIZE_APPLIED = 1;
    public const uint SEAT_OPTIMIZE_SKIPPED_BROKEN = 2;
    public const uint SEAT_OPTIMIZE_REJECTED_CUT = 3;
    public const uint SEAT_OPTIMIZE_REJECTED_INVALID = 4;
    public const uint SEAT_OPTIMIZE_REJECTED_SHARE = 5;
    public const uint SEAT_OPTIMIZE_SOLVER_FAILED = 6;
    public const uint SEAT_OPTIMIZE_REJECTED_UNHELD = 7;
    public const int SEAT_LOAD_SEAT_PAN = 0;
    public const int SEAT_LOAD_BACK = 1;
    public const int SEAT_LOAD_FEET = 2;
    public const int SEAT_LOAD_SHINS = 3;
    public const int SEAT_LOAD_ARMS = 4;
    public const int SEAT_LOAD_OTHER = 5;
    public const int SEAT_LOAD_GROUP_COUNT = 6;
    public const int SEAT_LOAD_GROUP_CAPACITY = 8;
    public const uint SEAT_SURFACE_OFF = 0;
    public const uint SEAT_SURFACE_FITTED = 1;
    public const uint SEAT_SURFACE_REFITTED = 2;
    public const uint SEAT_SURFACE_LIMIT = 3;
    public const uint SEAT_SURFACE_CONTROL_MESH = 4;
    public const uint SEAT_SURFACE_SKIPPED_BROKEN = 5;

    /// <summary>SEAT_ROLE_BIT(role): the bit of a role in a supported_roles mask.</summary>
    public static uint SEAT_ROLE_BIT(int role) {
      return 1u << role;
    }
  }

}  // namespace Seat.Interop
