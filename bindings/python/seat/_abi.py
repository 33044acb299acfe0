"""ctypes declarations of include/seat.h, one to one, in the header's order
and with its names. tests/test_abi.py compares them with the header
(bindings/abi_manifest.py); after an ABI change add the new constant, field
(at the end of its struct) or function here (docs/bindings.md)."""
from ctypes import (CFUNCTYPE, POINTER, Structure, c_char_p, c_double, c_int32, c_uint8,
                    c_uint32, c_uint64, c_void_p)

# ---- version (the header this module was written against)
SEAT_VERSION_MAJOR = 0
SEAT_VERSION_MINOR = 8
SEAT_VERSION_PATCH = 0
SEAT_MAX_STRUCT_SIZE = 65536
SEAT_VERSION_NUMBER = SEAT_VERSION_MAJOR * 10000 + SEAT_VERSION_MINOR * 100 + SEAT_VERSION_PATCH

# ---- status codes
seat_status_t = c_int32
SEAT_OK = 0
SEAT_ERR_INVALID_ARGUMENT = 1
SEAT_ERR_INVALID_INPUT = 2
SEAT_ERR_OUT_OF_MEMORY = 3
SEAT_ERR_CANCELLED = 4
SEAT_ERR_NO_CONVERGENCE = 5
SEAT_ERR_INTERNAL = 6
SEAT_ERR_BUFFER_TOO_SMALL = 7
SEAT_ERR_BAD_COUNT = 8
SEAT_ERR_SIZE_OVERFLOW = 9
SEAT_ERR_BAD_STRIDE = 10
SEAT_ERR_BAD_ARRAY_TYPE = 11
SEAT_ERR_NOT_FINITE = 12
SEAT_ERR_ZERO_NORMAL = 13
SEAT_ERR_INDEX_OUT_OF_RANGE = 14
SEAT_ERR_NEGATIVE_WEIGHT = 15
SEAT_ERR_ZERO_WEIGHT_SUM = 16
SEAT_ERR_BAD_PARENT = 17
SEAT_ERR_SKELETON_CYCLE = 18
SEAT_ERR_BAD_ROLE = 19
SEAT_ERR_MISSING_ROLE = 20
SEAT_ERR_BODY_SCALE = 21
SEAT_ERR_MIRRORED = 22
SEAT_ERR_INVERTED_MESH = 23
SEAT_ERR_OUT_OF_RANGE = 24
SEAT_ERR_UNSUPPORTABLE = 25
SEAT_ERR_UNSUPPORTED_POSE = 26
SEAT_ERR_ROTATED = 27


# ---- context
class seat_context_t(Structure):
    """Opaque."""


class seat_context_desc_t(Structure):
    _fields_ = [("struct_size", c_uint32), ("flags", c_uint32), ("reserved", c_uint8 * 56)]


# ---- progress and cancel
SEAT_STAGE_IMPORTANCE = 0
SEAT_STAGE_FIT = 1
SEAT_STAGE_OPTIMIZE = 2
SEAT_STAGE_METRICS = 3
SEAT_STAGE_WEIGHTED_FIT = 4
seat_progress_fn = CFUNCTYPE(c_int32, c_void_p, c_int32, c_double)

# ---- strided typed arrays
SEAT_SCALAR_F32 = 1
SEAT_SCALAR_F64 = 2
SEAT_SCALAR_I32 = 3
SEAT_SCALAR_U32 = 4


class seat_array_t(Structure):
    _fields_ = [("data", c_void_p), ("count", c_uint64), ("stride_bytes", c_uint64),
                ("scalar_type", c_int32), ("components", c_int32)]


# ---- roles
SEAT_ROLE_OTHER = 0
SEAT_ROLE_PELVIS = 1
SEAT_ROLE_SPINE_LOWER = 2
SEAT_ROLE_SPINE_MIDDLE = 3
SEAT_ROLE_SPINE_UPPER = 4
SEAT_ROLE_NECK = 5
SEAT_ROLE_HEAD = 6
SEAT_ROLE_CLAVICLE_L = 7
SEAT_ROLE_CLAVICLE_R = 8
SEAT_ROLE_UPPER_ARM_L = 9
SEAT_ROLE_UPPER_ARM_R = 10
SEAT_ROLE_FOREARM_L = 11
SEAT_ROLE_FOREARM_R = 12
SEAT_ROLE_HAND_L = 13
SEAT_ROLE_HAND_R = 14
SEAT_ROLE_THIGH_L = 15
SEAT_ROLE_THIGH_R = 16
SEAT_ROLE_SHIN_L = 17
SEAT_ROLE_SHIN_R = 18
SEAT_ROLE_FOOT_L = 19
SEAT_ROLE_FOOT_R = 20
SEAT_ROLE_TOES_L = 21
SEAT_ROLE_TOES_R = 22
SEAT_ROLE_COUNT = 23
SEAT_ROLE_CAPACITY = 32

# ---- axes
SEAT_AXIS_DEFAULT = 0
SEAT_AXIS_POS_X = 1
SEAT_AXIS_NEG_X = 2
SEAT_AXIS_POS_Y = 3
SEAT_AXIS_NEG_Y = 4
SEAT_AXIS_POS_Z = 5
SEAT_AXIS_NEG_Z = 6


# ---- body
class seat_body_t(Structure):
    """Opaque."""


class seat_body_desc_t(Structure):
    _fields_ = [("struct_size", c_uint32), ("flags", c_uint32), ("positions", seat_array_t),
                ("normals", seat_array_t), ("triangles", seat_array_t),
                ("skin_weights", seat_array_t), ("skin_joints", seat_array_t),
                ("joint_parents", seat_array_t), ("joint_roles", seat_array_t),
                ("joint_heads", seat_array_t), ("joint_tails", seat_array_t),
                ("units_per_metre", c_double), ("up_axis", c_int32), ("forward_axis", c_int32),
                ("mass_kg", c_double), ("reserved", c_uint8 * 32)]


SEAT_BODY_DESC_MIN_SIZE = seat_body_desc_t.units_per_metre.offset


class seat_body_stats_t(Structure):
    _fields_ = [("struct_size", c_uint32), ("joint_count", c_uint32), ("vertex_count", c_uint64),
                ("triangle_count", c_uint64), ("degenerate_triangle_count", c_uint64),
                ("height", c_double), ("size", c_double), ("surface_area", c_double),
                ("volume", c_double), ("centre_of_mass", c_double * 3), ("mass_kg", c_double),
                ("bbox_min", c_double * 3), ("bbox_max", c_double * 3),
                ("role_vertex_count", c_uint64 * SEAT_ROLE_CAPACITY),
                ("max_influences", c_uint32), ("reserved0", c_uint32),
                ("inward_normal_count", c_uint64)]


class seat_joint_t(Structure):
    _fields_ = [("parent", c_int32), ("role", c_int32), ("head", c_double * 3),
                ("tail", c_double * 3)]


# ---- posing
SEAT_ROTATION_LOCAL = 0
SEAT_ROTATION_WORLD = 1


class seat_pose_t(Structure):
    _fields_ = [("struct_size", c_uint32), ("flags", c_uint32), ("rotations", seat_array_t),
                ("space", c_int32), ("reserved0", c_int32), ("root_translation", c_double * 3),
                ("reserved", c_uint8 * 32)]


# ---- the manikin
SEAT_POSE_UPRIGHT = 0
SEAT_POSE_RECLINED_100 = 1
SEAT_POSE_RECLINED_110 = 2
SEAT_POSE_RECLINED_120 = 3
SEAT_POSE_LEGS_ON_FOOTREST = 4
SEAT_POSE_ASYMMETRIC_LEGS = 5
SEAT_POSE_ONE_LEG_STRETCHED = 6
SEAT_POSE_HANDS_ON_LAP = 7
SEAT_POSE_FOREARMS_ON_ARMRESTS = 8
SEAT_POSE_SLOUCHED = 9
SEAT_POSE_CROSSED_LEGS = 10
SEAT_POSE_ANKLE_ON_KNEE = 11
SEAT_POSE_LEAN_FORWARD_ELBOWS_ON_KNEES = 12
SEAT_POSE_LEAN_FORWARD_NO_BACK = 13
SEAT_POSE_SIDEWAYS = 14
SEAT_POSE_FEET_TUCKED_UNDER = 15
SEAT_POSE_HIGH_STOOL_DANGLING = 16
SEAT_POSE_HALF_STANDING_WALL = 17
SEAT_POSE_CHAISE_LYING_BACK = 18
SEAT_POSE_STANDING = 19
SEAT_POSE_COUNT = 20
SEAT_MANIKIN_STATURE_DEFAULT_M = 1.75
SEAT_MANIKIN_STATURE_MIN_M = 1.40
SEAT_MANIKIN_STATURE_MAX_M = 2.10
SEAT_MANIKIN_MASS_DEFAULT_KG = 75.0
SEAT_MANIKIN_MASS_MIN_KG = 40.0
SEAT_MANIKIN_MASS_MAX_KG = 150.0
SEAT_MANIKIN_VERTICES_DEFAULT = 12000
SEAT_MANIKIN_VERTICES_MIN = 3000
SEAT_MANIKIN_VERTICES_MAX = 50000


class seat_manikin_params_t(Structure):
    _fields_ = [("struct_size", c_uint32), ("flags", c_uint32), ("female", c_double),
                ("stature_m", c_double), ("mass_kg", c_double), ("pose", c_int32),
                ("target_vertices", c_int32), ("joint_rotations", seat_array_t),
                ("bone_directions", seat_array_t), ("units_per_metre", c_double),
                ("up_axis", c_int32), ("forward_axis", c_int32), ("reserved", c_uint8 * 32)]


# ---- the importance map
class seat_importance_t(Structure):
    """Opaque."""


SEAT_IMPORTANCE_FRICTIONLESS = 1
SEAT_IMPORTANCE_FLOOR = 2
SEAT_IMPORTANCE_FRONT_SUPPORT = 4
SEAT_IMPORTANCE_THROUGH_BODY = 8


def SEAT_ROLE_BIT(role):
    return 1 << role


SEAT_IMPORTANCE_DEFAULT_ROLES = 0x007F9F9E
SEAT_ROLES_NONE = 0x80000000


class seat_importance_params_t(Structure):
    _fields_ = [("struct_size", c_uint32), ("flags", c_uint32), ("supported_roles", c_uint32),
                ("friction_edges", c_uint32), ("friction_mu", c_double),
                ("support_cone_deg", c_double), ("floor_band", c_double),
                ("max_iterations", c_uint32), ("reserved0", c_uint32),
                ("role_stiffness", c_double * SEAT_ROLE_CAPACITY), ("importance", seat_array_t),
                ("reserved", c_uint8 * 32)]


class seat_importance_summary_t(Structure):
    _fields_ = [("struct_size", c_uint32), ("iterations", c_uint32), ("vertex_count", c_uint64),
                ("candidate_vertices", c_uint64), ("loaded_vertices", c_uint64),
                ("peak_vertex", c_uint64), ("peak_role", c_int32), ("reserved0", c_uint32),
                ("body_weight_n", c_double), ("force_residual_n", c_double),
                ("torque_residual_nm", c_double), ("total_normal_force_n", c_double),
                ("loaded_area_m2", c_double), ("mean_pressure_pa", c_double),
                ("peak_pressure_pa", c_double), ("friction_share", c_double),
                ("load_per_role_n", c_double * SEAT_ROLE_CAPACITY),
                ("vertical_load_per_role_n", c_double * SEAT_ROLE_CAPACITY)]


# ---- the seat
class seat_result_t(Structure):
    """Opaque."""


SEAT_MODEL_ADVANCED = 0
SEAT_MODEL_INITIAL = 1

SEAT_GENERATE_NO_ARMRESTS = 1
SEAT_GENERATE_NO_BORDER = 2
SEAT_GENERATE_NO_SPECIAL_CASES = 4
SEAT_GENERATE_HEADREST = 8
SEAT_GENERATE_FLOOR_HEIGHT = 16
SEAT_GENERATE_ALLOW_INVALID = 32
SEAT_GENERATE_NO_OPTIMIZE = 64
SEAT_GENERATE_NO_WEIGHTED_FITTING = 128
SEAT_GENERATE_GRID_CAGE = 256
SEAT_GENERATE_GENERIC_PATCH = 512  # 0.8.0

SEAT_ROW_FEET = 0
SEAT_ROW_SHINS = 1
SEAT_ROW_THIGHS = 2
SEAT_ROW_SEAT = 3
SEAT_ROW_LOWER_BACK = 4
SEAT_ROW_MIDDLE_BACK = 5
SEAT_ROW_UPPER_BACK = 6
SEAT_ROW_COUNT = 7
SEAT_PART_ARMREST_LEFT = 7
SEAT_PART_ARMREST_RIGHT = 8
SEAT_PART_HEADREST = 9
SEAT_PART_NONE = -1

SEAT_FACE_SUPPORT = 0
SEAT_FACE_CONNECTOR = 1
SEAT_FACE_ARMREST = 2
SEAT_FACE_BORDER = 3
SEAT_FACE_GROUND = 4


class seat_generate_params_t(Structure):
    _fields_ = [("struct_size", c_uint32), ("flags", c_uint32), ("model", c_uint32),
                ("ransac_iterations", c_uint32), ("seed", c_uint64),
                ("supporting_distance", c_double), ("softness", c_double * SEAT_ROLE_CAPACITY),
                ("skin_threshold", c_double), ("importance_threshold", c_double),
                ("reference_penalty", c_double), ("angle_penalty", c_double),
                ("reference_angle_deg", c_double), ("parent_angle_deg", c_double),
                ("inner_width_fraction", c_double), ("border_width", c_double),
                ("crossed_legs_distance", c_double), ("back_row_share", c_double),
                ("min_edge_length", c_double), ("floor_height", c_double),
                ("reserved", c_uint8 * 64),
                # 0.5.0
                ("smoothing_factor", c_double), ("data_factor", c_double),
                ("laplacian_factor", c_double), ("regular_angle_factor", c_double),
                ("max_angle_factor", c_double), ("vertex_distance_factor", c_double),
                ("plane_distance_factor", c_double), ("min_base_height", c_double),
                ("optimize_iterations", c_uint32), ("reserved_0_5", c_uint32),
                # 0.7.0
                ("subdivision_levels", c_uint32), ("fit_iterations", c_uint32),
                ("fit_smoothing", c_double), ("fit_point_weight", c_double),
                ("fit_plane_weight", c_double), ("fit_penetration_weight", c_double),
                ("fit_pull_weight", c_double)]


class seat_face_t(Structure):
    _fields_ = [("kind", c_int32), ("part", c_int32), ("plane", c_int32), ("column", c_int32)]


class seat_plane_t(Structure):
    _fields_ = [("centre", c_double * 3), ("normal", c_double * 3), ("part", c_int32),
                ("column", c_int32), ("method", c_int32), ("reserved", c_int32),
                ("supported_weight", c_double)]


SEAT_FIT_PCA = 0
SEAT_FIT_RANSAC = 1
SEAT_FIT_FIXED_RANSAC = 2
SEAT_FIT_SKELETON = 3

SEAT_INVALID_SELF_INTERSECTION = 1
SEAT_INVALID_NON_CONVEX = 2
SEAT_INVALID_SHORT_EDGE = 4

SEAT_STRUCTURE_STOOL = 1
SEAT_STRUCTURE_MERGED_FEET = 2
SEAT_STRUCTURE_MERGED_SHINS = 4
SEAT_STRUCTURE_MERGED_THIGHS = 8
SEAT_STRUCTURE_ARMREST_LEFT = 16
SEAT_STRUCTURE_ARMREST_RIGHT = 32
SEAT_STRUCTURE_HEADREST = 64
SEAT_STRUCTURE_LEG_REST = 128
SEAT_STRUCTURE_KNEELING = 256

SEAT_FIT_STEP_TEMPLATE = 0
SEAT_FIT_STEP_NO_ARMRESTS = 1
SEAT_FIT_STEP_MERGED_LEGS = 2
SEAT_FIT_STEP_LEG_REST = 3
SEAT_FIT_STEP_NARROW_OUTER = 4
SEAT_FIT_STEP_SKELETON_ROWS = 5

SEAT_ARMREST_NOT_TRIED = 0
SEAT_ARMREST_ACCEPTED = 1
SEAT_ARMREST_NO_LOAD = 2
SEAT_ARMREST_NOT_LEVEL = 3
SEAT_ARMREST_TOO_SMALL = 4
SEAT_ARMREST_OVER_SEAT = 5
SEAT_ARMREST_CUTS_BODY = 6
SEAT_ARMREST_BLOCKED = 7
SEAT_ARMREST_BROKE_SEAT = 8

SEAT_OPTIMIZE_OFF = 0
SEAT_OPTIMIZE_APPLIED = 1
SEAT_OPTIMIZE_SKIPPED_BROKEN = 2
SEAT_OPTIMIZE_REJECTED_CUT = 3
SEAT_OPTIMIZE_REJECTED_INVALID = 4
SEAT_OPTIMIZE_REJECTED_SHARE = 5
SEAT_OPTIMIZE_SOLVER_FAILED = 6
SEAT_OPTIMIZE_REJECTED_UNHELD = 7

SEAT_LOAD_SEAT_PAN = 0
SEAT_LOAD_BACK = 1
SEAT_LOAD_FEET = 2
SEAT_LOAD_SHINS = 3
SEAT_LOAD_ARMS = 4
SEAT_LOAD_OTHER = 5
SEAT_LOAD_GROUP_COUNT = 6
SEAT_LOAD_GROUP_CAPACITY = 8

SEAT_SURFACE_OFF = 0
SEAT_SURFACE_FITTED = 1
SEAT_SURFACE_REFITTED = 2
SEAT_SURFACE_LIMIT = 3
SEAT_SURFACE_CONTROL_MESH = 4
SEAT_SURFACE_SKIPPED_BROKEN = 5


class seat_metrics_t(Structure):
    _fields_ = [("struct_size", c_uint32), ("validity", c_uint32), ("structure", c_uint32),
                ("rows", c_uint32), ("supported_vertices", c_uint64),
                ("penetrating_vertices", c_uint64), ("self_intersecting_faces", c_uint32),
                ("non_convex_faces", c_uint32), ("short_edges", c_uint32),
                ("contact_iterations", c_uint32), ("total_support", c_double),
                ("total_importance", c_double), ("support_fraction", c_double),
                ("supported_weight_share", c_double), ("supported_force_share", c_double),
                ("penetration_m", c_double), ("min_edge_length_m", c_double),
                ("contact_load_n", c_double), ("contact_weight_share", c_double),
                ("contact_area_m2", c_double), ("contact_mean_pressure_pa", c_double),
                ("contact_peak_pressure_pa", c_double), ("contact_sink_m", c_double),
                ("fit_seconds", c_double), ("metrics_seconds", c_double),
                # 0.5.0
                ("optimize_status", c_uint32), ("optimize_iterations", c_uint32),
                ("visual_error_before", c_double), ("visual_error_after", c_double),
                ("total_support_before", c_double), ("supported_weight_share_before", c_double),
                ("optimize_kept_share", c_double), ("edge_shortfall_m", c_double),
                ("base_height_violation_m", c_double), ("base_lift_m", c_double),
                ("rectangle_deviation_m", c_double), ("order_violations", c_uint32),
                ("reserved_0_5", c_uint32), ("optimize_seconds", c_double),
                # 0.7.0
                ("contact_held", c_uint32), ("reserved_0_7", c_uint32),
                ("fit_step", c_uint32), ("armrest_left", c_uint32), ("armrest_right", c_uint32),
                ("self_intersecting_triangle_pairs", c_uint32), ("max_planarity", c_double),
                ("max_support_planarity", c_double),
                # 0.7.0: the weighted fitting
                ("surface_status", c_uint32), ("surface_iterations", c_uint32),
                ("surface_refits", c_uint32), ("reserved_0_7b", c_uint32),
                ("surface_distance_before_m", c_double), ("surface_distance_after_m", c_double),
                ("contact_load_share", c_double * SEAT_LOAD_GROUP_CAPACITY),
                ("control_total_support", c_double),
                ("control_supported_weight_share", c_double),
                ("control_penetration_m", c_double), ("control_penetrating_vertices", c_uint64),
                ("control_validity", c_uint32), ("control_self_intersecting_faces", c_uint32),
                ("control_contact_load_n", c_double), ("control_contact_area_m2", c_double),
                ("control_contact_mean_pressure_pa", c_double),
                ("control_contact_peak_pressure_pa", c_double),
                ("control_contact_sink_m", c_double),
                ("control_contact_load_share", c_double * SEAT_LOAD_GROUP_CAPACITY),
                ("surface_seconds", c_double),
                ("control_max_planarity", c_double),
                ("control_max_support_planarity", c_double),
                # 0.8.0: the first fit before any refit
                ("surface_first_validity", c_uint32),
                ("surface_first_self_intersecting_triangle_pairs", c_uint32),
                ("surface_first_penetrating_vertices", c_uint64),
                ("surface_first_penetration_m", c_double)]


# ---- the printable solid (0.7.0)
class seat_solid_t(Structure):
    pass  # opaque


class seat_solid_params_t(Structure):
    _fields_ = [("struct_size", c_uint32), ("flags", c_uint32), ("thickness", c_double),
                ("reserved", c_uint8 * 48)]


class seat_solid_stats_t(Structure):
    _fields_ = [("struct_size", c_uint32), ("faces_left_out", c_uint32),
                ("vertex_count", c_uint64), ("triangle_count", c_uint64),
                ("thickness", c_double), ("volume", c_double), ("bbox_min", c_double * 3),
                ("bbox_max", c_double * 3)]


def _p(t):
    return POINTER(t)


_u64p = POINTER(c_uint64)
# Every function: (name, restype, argtypes), in the header's order. None is void.
FUNCTIONS = [
    ("seat_status_string", c_char_p, [seat_status_t]),
    ("seat_version_number", c_uint32, []),
    ("seat_version_string", c_char_p, []),
    ("seat_context_desc_init", None, [_p(seat_context_desc_t)]),
    ("seat_context_create", seat_status_t, [_p(seat_context_desc_t), _p(_p(seat_context_t))]),
    ("seat_context_destroy", None, [_p(seat_context_t)]),
    ("seat_context_last_error", c_char_p, [_p(seat_context_t)]),
    ("seat_stage_name", c_char_p, [c_int32]),
    ("seat_context_set_progress", seat_status_t, [_p(seat_context_t), seat_progress_fn, c_void_p]),
    ("seat_context_request_cancel", seat_status_t, [_p(seat_context_t)]),
    ("seat_role_name", c_char_p, [c_int32]),
    ("seat_body_desc_init", None, [_p(seat_body_desc_t)]),
    ("seat_body_create", seat_status_t,
     [_p(seat_context_t), _p(seat_body_desc_t), _p(_p(seat_body_t))]),
    ("seat_body_destroy", None, [_p(seat_body_t)]),
    ("seat_body_stats", seat_status_t, [_p(seat_body_t), _p(seat_body_stats_t)]),
    ("seat_body_copy_positions", seat_status_t, [_p(seat_body_t), _p(c_double), c_uint64, _u64p]),
    ("seat_body_copy_normals", seat_status_t, [_p(seat_body_t), _p(c_double), c_uint64, _u64p]),
    ("seat_body_copy_triangles", seat_status_t, [_p(seat_body_t), _p(c_uint32), c_uint64, _u64p]),
    ("seat_body_copy_joints", seat_status_t, [_p(seat_body_t), _p(seat_joint_t), c_uint64, _u64p]),
    ("seat_body_copy_influences", seat_status_t,
     [_p(seat_body_t), c_uint32, _p(c_int32), _p(c_double), c_uint64, _u64p]),
    ("seat_pose_init", None, [_p(seat_pose_t)]),
    ("seat_body_pose", seat_status_t,
     [_p(seat_context_t), _p(seat_body_t), _p(seat_pose_t), _p(_p(seat_body_t))]),
    ("seat_pose_name", c_char_p, [c_int32]),
    ("seat_manikin_params_init", None, [_p(seat_manikin_params_t)]),
    ("seat_manikin_create", seat_status_t,
     [_p(seat_context_t), _p(seat_manikin_params_t), _p(_p(seat_body_t))]),
    ("seat_importance_params_init", None, [_p(seat_importance_params_t)]),
    ("seat_importance_compute", seat_status_t,
     [_p(seat_context_t), _p(seat_body_t), _p(seat_importance_params_t),
      _p(_p(seat_importance_t))]),
    ("seat_importance_destroy", None, [_p(seat_importance_t)]),
    ("seat_importance_summary", seat_status_t,
     [_p(seat_importance_t), _p(seat_importance_summary_t)]),
    ("seat_importance_copy_pressure", seat_status_t,
     [_p(seat_importance_t), _p(c_double), c_uint64, _u64p]),
    ("seat_importance_copy_forces", seat_status_t,
     [_p(seat_importance_t), _p(c_double), c_uint64, _u64p]),
    ("seat_importance_copy_importance", seat_status_t,
     [_p(seat_importance_t), _p(c_double), c_uint64, _u64p]),
    ("seat_generate_params_init", None, [_p(seat_generate_params_t)]),
    ("seat_generate", seat_status_t,
     [_p(seat_context_t), _p(seat_body_t), _p(seat_importance_t), _p(seat_generate_params_t),
      _p(_p(seat_result_t))]),
    ("seat_result_destroy", None, [_p(seat_result_t)]),
    ("seat_result_grid_dims", seat_status_t, [_p(seat_result_t), _p(c_uint32), _p(c_uint32)]),
    ("seat_result_copy_vertices", seat_status_t,
     [_p(seat_result_t), _p(c_double), c_uint64, _u64p]),
    ("seat_result_copy_quads", seat_status_t, [_p(seat_result_t), _p(c_uint32), c_uint64, _u64p]),
    ("seat_result_copy_faces", seat_status_t,
     [_p(seat_result_t), _p(seat_face_t), c_uint64, _u64p]),
    ("seat_result_copy_planes", seat_status_t,
     [_p(seat_result_t), _p(seat_plane_t), c_uint64, _u64p]),
    # 0.6.0
    ("seat_result_copy_extra_vertices", seat_status_t,
     [_p(seat_result_t), _p(c_double), c_uint64, _u64p]),
    ("seat_result_copy_extra_quads", seat_status_t,
     [_p(seat_result_t), _p(c_uint32), c_uint64, _u64p]),
    ("seat_result_copy_extra_faces", seat_status_t,
     [_p(seat_result_t), _p(seat_face_t), c_uint64, _u64p]),
    # 0.7.0
    ("seat_result_surface_dims", seat_status_t, [_p(seat_result_t), _p(c_uint32), _p(c_uint32)]),
    ("seat_result_copy_surface_vertices", seat_status_t,
     [_p(seat_result_t), _p(c_double), c_uint64, _u64p]),
    ("seat_result_copy_surface_normals", seat_status_t,
     [_p(seat_result_t), _p(c_double), c_uint64, _u64p]),
    ("seat_result_copy_surface_quads", seat_status_t,
     [_p(seat_result_t), _p(c_uint32), c_uint64, _u64p]),
    ("seat_result_copy_surface_control_faces", seat_status_t,
     [_p(seat_result_t), _p(c_uint32), c_uint64, _u64p]),
    ("seat_result_copy_surface_locked", seat_status_t,
     [_p(seat_result_t), _p(c_uint8), c_uint64, _u64p]),
    ("seat_result_copy_locked", seat_status_t,
     [_p(seat_result_t), _p(c_uint8), c_uint64, _u64p]),
    ("seat_result_copy_surface_pressure", seat_status_t,
     [_p(seat_result_t), _p(c_double), c_uint64, _u64p]),
    ("seat_result_metrics", seat_status_t, [_p(seat_result_t), _p(seat_metrics_t)]),
    ("seat_fit_step_name", c_char_p, [c_int32]),
    ("seat_armrest_reason_name", c_char_p, [c_int32]),
    ("seat_result_copy_body_contact_pressure", seat_status_t,
     [_p(seat_result_t), _p(c_double), c_uint64, _u64p]),
    ("seat_result_copy_seat_contact_pressure", seat_status_t,
     [_p(seat_result_t), _p(c_double), c_uint64, _u64p]),
    ("seat_solid_params_init", None, [_p(seat_solid_params_t)]),
    ("seat_solid_create", seat_status_t,
     [_p(seat_context_t), _p(seat_result_t), _p(seat_solid_params_t), _p(_p(seat_solid_t))]),
    ("seat_solid_destroy", None, [_p(seat_solid_t)]),
    ("seat_solid_max_thickness", seat_status_t,
     [_p(seat_context_t), _p(seat_result_t), _p(c_double)]),
    ("seat_solid_stats", seat_status_t, [_p(seat_solid_t), _p(seat_solid_stats_t)]),
    ("seat_solid_copy_vertices", seat_status_t, [_p(seat_solid_t), _p(c_double), c_uint64, _u64p]),
    ("seat_solid_copy_triangles", seat_status_t,
     [_p(seat_solid_t), _p(c_uint32), c_uint64, _u64p]),
]


def bind(lib):
    """Sets restype and argtypes of every function on a loaded CDLL."""
    for name, restype, argtypes in FUNCTIONS:
        fn = getattr(lib, name)
        fn.restype = restype
        fn.argtypes = argtypes
    return lib
