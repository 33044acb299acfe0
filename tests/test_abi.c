/* The ABI pinned at compile time: struct sizes and offsets (LP64, the layout
   every wrapper declares by hand), enum values, and the version macros. A
   change that fails here breaks every P/Invoke, Rust and ctypes binding. */
#include <stddef.h>

#include "support/expect.h"

#define PIN(expr) _Static_assert(expr, #expr)

PIN(SEAT_OK == 0);
PIN(SEAT_ERR_INVALID_ARGUMENT == 1);
PIN(SEAT_ERR_INVALID_INPUT == 2);
PIN(SEAT_ERR_OUT_OF_MEMORY == 3);
PIN(SEAT_ERR_CANCELLED == 4);
PIN(SEAT_ERR_NO_CONVERGENCE == 5);
PIN(SEAT_ERR_INTERNAL == 6);
PIN(SEAT_ERR_BUFFER_TOO_SMALL == 7);
PIN(SEAT_ERR_BAD_COUNT == 8);
PIN(SEAT_ERR_SIZE_OVERFLOW == 9);
PIN(SEAT_ERR_BAD_STRIDE == 10);
PIN(SEAT_ERR_BAD_ARRAY_TYPE == 11);
PIN(SEAT_ERR_NOT_FINITE == 12);
PIN(SEAT_ERR_ZERO_NORMAL == 13);
PIN(SEAT_ERR_INDEX_OUT_OF_RANGE == 14);
PIN(SEAT_ERR_NEGATIVE_WEIGHT == 15);
PIN(SEAT_ERR_ZERO_WEIGHT_SUM == 16);
PIN(SEAT_ERR_BAD_PARENT == 17);
PIN(SEAT_ERR_SKELETON_CYCLE == 18);
PIN(SEAT_ERR_BAD_ROLE == 19);
PIN(SEAT_ERR_MISSING_ROLE == 20);
PIN(SEAT_ERR_BODY_SCALE == 21);
PIN(SEAT_ERR_MIRRORED == 22);
PIN(SEAT_ERR_INVERTED_MESH == 23);
PIN(SEAT_ERR_OUT_OF_RANGE == 24);
PIN(SEAT_ERR_UNSUPPORTABLE == 25);
PIN(SEAT_IMPORTANCE_FRICTIONLESS == 1 && SEAT_IMPORTANCE_FLOOR == 2);
PIN(SEAT_IMPORTANCE_DEFAULT_ROLES ==
    (SEAT_ROLE_BIT(SEAT_ROLE_PELVIS) | SEAT_ROLE_BIT(SEAT_ROLE_SPINE_LOWER) |
     SEAT_ROLE_BIT(SEAT_ROLE_SPINE_MIDDLE) | SEAT_ROLE_BIT(SEAT_ROLE_SPINE_UPPER) |
     SEAT_ROLE_BIT(SEAT_ROLE_CLAVICLE_L) | SEAT_ROLE_BIT(SEAT_ROLE_CLAVICLE_R) |
     SEAT_ROLE_BIT(SEAT_ROLE_UPPER_ARM_L) | SEAT_ROLE_BIT(SEAT_ROLE_UPPER_ARM_R) |
     SEAT_ROLE_BIT(SEAT_ROLE_FOREARM_L) | SEAT_ROLE_BIT(SEAT_ROLE_FOREARM_R) |
     SEAT_ROLE_BIT(SEAT_ROLE_THIGH_L) | SEAT_ROLE_BIT(SEAT_ROLE_THIGH_R) |
     SEAT_ROLE_BIT(SEAT_ROLE_SHIN_L) | SEAT_ROLE_BIT(SEAT_ROLE_SHIN_R) |
     SEAT_ROLE_BIT(SEAT_ROLE_FOOT_L) | SEAT_ROLE_BIT(SEAT_ROLE_FOOT_R) |
     SEAT_ROLE_BIT(SEAT_ROLE_TOES_L) | SEAT_ROLE_BIT(SEAT_ROLE_TOES_R)));
PIN(SEAT_ROLES_NONE == 0x80000000u);

PIN(SEAT_SCALAR_F32 == 1 && SEAT_SCALAR_F64 == 2);
PIN(SEAT_SCALAR_I32 == 3 && SEAT_SCALAR_U32 == 4);
PIN(SEAT_AXIS_DEFAULT == 0 && SEAT_AXIS_POS_X == 1 && SEAT_AXIS_NEG_X == 2);
PIN(SEAT_AXIS_POS_Y == 3 && SEAT_AXIS_NEG_Y == 4);
PIN(SEAT_AXIS_POS_Z == 5 && SEAT_AXIS_NEG_Z == 6);

PIN(SEAT_ROLE_OTHER == 0 && SEAT_ROLE_PELVIS == 1);
PIN(SEAT_ROLE_SPINE_LOWER == 2 && SEAT_ROLE_SPINE_MIDDLE == 3);
PIN(SEAT_ROLE_SPINE_UPPER == 4 && SEAT_ROLE_NECK == 5 && SEAT_ROLE_HEAD == 6);
PIN(SEAT_ROLE_CLAVICLE_L == 7 && SEAT_ROLE_CLAVICLE_R == 8);
PIN(SEAT_ROLE_UPPER_ARM_L == 9 && SEAT_ROLE_UPPER_ARM_R == 10);
PIN(SEAT_ROLE_FOREARM_L == 11 && SEAT_ROLE_FOREARM_R == 12);
PIN(SEAT_ROLE_HAND_L == 13 && SEAT_ROLE_HAND_R == 14);
PIN(SEAT_ROLE_THIGH_L == 15 && SEAT_ROLE_THIGH_R == 16);
PIN(SEAT_ROLE_SHIN_L == 17 && SEAT_ROLE_SHIN_R == 18);
PIN(SEAT_ROLE_FOOT_L == 19 && SEAT_ROLE_FOOT_R == 20);
PIN(SEAT_ROLE_TOES_L == 21 && SEAT_ROLE_TOES_R == 22);
PIN(SEAT_ROLE_COUNT == 23 && SEAT_ROLE_CAPACITY == 32);
PIN(SEAT_ROLE_COUNT <= SEAT_ROLE_CAPACITY);

PIN(SEAT_POSE_UPRIGHT == 0 && SEAT_POSE_RECLINED_100 == 1 && SEAT_POSE_RECLINED_110 == 2);
PIN(SEAT_POSE_RECLINED_120 == 3 && SEAT_POSE_LEGS_ON_FOOTREST == 4);
PIN(SEAT_POSE_ASYMMETRIC_LEGS == 5 && SEAT_POSE_ONE_LEG_STRETCHED == 6);
PIN(SEAT_POSE_HANDS_ON_LAP == 7 && SEAT_POSE_FOREARMS_ON_ARMRESTS == 8);
PIN(SEAT_POSE_SLOUCHED == 9 && SEAT_POSE_CROSSED_LEGS == 10 && SEAT_POSE_ANKLE_ON_KNEE == 11);
PIN(SEAT_POSE_LEAN_FORWARD_ELBOWS_ON_KNEES == 12 && SEAT_POSE_LEAN_FORWARD_NO_BACK == 13);
PIN(SEAT_POSE_SIDEWAYS == 14 && SEAT_POSE_FEET_TUCKED_UNDER == 15);
PIN(SEAT_POSE_HIGH_STOOL_DANGLING == 16 && SEAT_POSE_HALF_STANDING_WALL == 17);
PIN(SEAT_POSE_CHAISE_LYING_BACK == 18 && SEAT_POSE_STANDING == 19 && SEAT_POSE_COUNT == 20);

PIN(SEAT_VERSION_NUMBER ==
    SEAT_VERSION_MAJOR * 10000 + SEAT_VERSION_MINOR * 100 + SEAT_VERSION_PATCH);
PIN(sizeof(seat_status_t) == 4);

#if UINTPTR_MAX == UINT64_MAX
PIN(sizeof(seat_array_t) == 32);
PIN(offsetof(seat_array_t, data) == 0);
PIN(offsetof(seat_array_t, count) == 8);
PIN(offsetof(seat_array_t, stride_bytes) == 16);
PIN(offsetof(seat_array_t, scalar_type) == 24);
PIN(offsetof(seat_array_t, components) == 28);

PIN(sizeof(seat_context_desc_t) == 64);
PIN(offsetof(seat_context_desc_t, flags) == 4);
PIN(offsetof(seat_context_desc_t, reserved) == 8);

PIN(sizeof(seat_body_desc_t) == 352);
PIN(offsetof(seat_body_desc_t, flags) == 4);
PIN(offsetof(seat_body_desc_t, positions) == 8);
PIN(offsetof(seat_body_desc_t, normals) == 40);
PIN(offsetof(seat_body_desc_t, triangles) == 72);
PIN(offsetof(seat_body_desc_t, skin_weights) == 104);
PIN(offsetof(seat_body_desc_t, skin_joints) == 136);
PIN(offsetof(seat_body_desc_t, joint_parents) == 168);
PIN(offsetof(seat_body_desc_t, joint_roles) == 200);
PIN(offsetof(seat_body_desc_t, joint_heads) == 232);
PIN(offsetof(seat_body_desc_t, joint_tails) == 264);
PIN(offsetof(seat_body_desc_t, units_per_metre) == 296);
PIN(offsetof(seat_body_desc_t, up_axis) == 304);
PIN(offsetof(seat_body_desc_t, forward_axis) == 308);
PIN(offsetof(seat_body_desc_t, mass_kg) == 312);
PIN(offsetof(seat_body_desc_t, reserved) == 320);
PIN(SEAT_BODY_DESC_MIN_SIZE == 296);

PIN(sizeof(seat_body_stats_t) == 416);
PIN(offsetof(seat_body_stats_t, inward_normal_count) == 408);
PIN(offsetof(seat_body_stats_t, joint_count) == 4);
PIN(offsetof(seat_body_stats_t, vertex_count) == 8);
PIN(offsetof(seat_body_stats_t, triangle_count) == 16);
PIN(offsetof(seat_body_stats_t, degenerate_triangle_count) == 24);
PIN(offsetof(seat_body_stats_t, height) == 32);
PIN(offsetof(seat_body_stats_t, size) == 40);
PIN(offsetof(seat_body_stats_t, surface_area) == 48);
PIN(offsetof(seat_body_stats_t, volume) == 56);
PIN(offsetof(seat_body_stats_t, centre_of_mass) == 64);
PIN(offsetof(seat_body_stats_t, mass_kg) == 88);
PIN(offsetof(seat_body_stats_t, bbox_min) == 96);
PIN(offsetof(seat_body_stats_t, bbox_max) == 120);
PIN(offsetof(seat_body_stats_t, role_vertex_count) == 144);
PIN(offsetof(seat_body_stats_t, max_influences) == 400);

PIN(sizeof(seat_joint_t) == 56);
PIN(offsetof(seat_joint_t, role) == 4);
PIN(offsetof(seat_joint_t, head) == 8);
PIN(offsetof(seat_joint_t, tail) == 32);

PIN(sizeof(seat_manikin_params_t) == 152);
PIN(offsetof(seat_manikin_params_t, female) == 8);
PIN(offsetof(seat_manikin_params_t, stature_m) == 16);
PIN(offsetof(seat_manikin_params_t, mass_kg) == 24);
PIN(offsetof(seat_manikin_params_t, pose) == 32);
PIN(offsetof(seat_manikin_params_t, target_vertices) == 36);
PIN(offsetof(seat_manikin_params_t, joint_rotations) == 40);
PIN(offsetof(seat_manikin_params_t, bone_directions) == 72);
PIN(offsetof(seat_manikin_params_t, units_per_metre) == 104);
PIN(offsetof(seat_manikin_params_t, up_axis) == 112);
PIN(offsetof(seat_manikin_params_t, forward_axis) == 116);
PIN(offsetof(seat_manikin_params_t, reserved) == 120);

PIN(sizeof(seat_importance_params_t) == 368);
PIN(offsetof(seat_importance_params_t, flags) == 4);
PIN(offsetof(seat_importance_params_t, supported_roles) == 8);
PIN(offsetof(seat_importance_params_t, friction_edges) == 12);
PIN(offsetof(seat_importance_params_t, friction_mu) == 16);
PIN(offsetof(seat_importance_params_t, support_cone_deg) == 24);
PIN(offsetof(seat_importance_params_t, floor_band) == 32);
PIN(offsetof(seat_importance_params_t, max_iterations) == 40);
PIN(offsetof(seat_importance_params_t, reserved0) == 44);
PIN(offsetof(seat_importance_params_t, role_stiffness) == 48);
PIN(offsetof(seat_importance_params_t, importance) == 304);
PIN(offsetof(seat_importance_params_t, reserved) == 336);

PIN(sizeof(seat_importance_summary_t) == 624);
PIN(offsetof(seat_importance_summary_t, iterations) == 4);
PIN(offsetof(seat_importance_summary_t, vertex_count) == 8);
PIN(offsetof(seat_importance_summary_t, candidate_vertices) == 16);
PIN(offsetof(seat_importance_summary_t, loaded_vertices) == 24);
PIN(offsetof(seat_importance_summary_t, peak_vertex) == 32);
PIN(offsetof(seat_importance_summary_t, peak_role) == 40);
PIN(offsetof(seat_importance_summary_t, body_weight_n) == 48);
PIN(offsetof(seat_importance_summary_t, force_residual_n) == 56);
PIN(offsetof(seat_importance_summary_t, torque_residual_nm) == 64);
PIN(offsetof(seat_importance_summary_t, total_normal_force_n) == 72);
PIN(offsetof(seat_importance_summary_t, loaded_area_m2) == 80);
PIN(offsetof(seat_importance_summary_t, mean_pressure_pa) == 88);
PIN(offsetof(seat_importance_summary_t, peak_pressure_pa) == 96);
PIN(offsetof(seat_importance_summary_t, friction_share) == 104);
PIN(offsetof(seat_importance_summary_t, load_per_role_n) == 112);
PIN(offsetof(seat_importance_summary_t, vertical_load_per_role_n) == 368);
PIN(SEAT_ERR_UNSUPPORTED_POSE == 26);
PIN(SEAT_ERR_ROTATED == 27);
PIN(SEAT_MODEL_ADVANCED == 0 && SEAT_MODEL_INITIAL == 1);
PIN(SEAT_GENERATE_NO_ARMRESTS == 1 && SEAT_GENERATE_NO_BORDER == 2);
PIN(SEAT_GENERATE_NO_SPECIAL_CASES == 4 && SEAT_GENERATE_HEADREST == 8);
PIN(SEAT_GENERATE_FLOOR_HEIGHT == 16 && SEAT_GENERATE_ALLOW_INVALID == 32);
PIN(SEAT_GENERATE_NO_OPTIMIZE == 64 && SEAT_GENERATE_NO_WEIGHTED_FITTING == 128);
PIN(SEAT_GENERATE_GRID_CAGE == 256 && SEAT_GENERATE_GENERIC_PATCH == 512);
PIN(SEAT_STAGE_IMPORTANCE == 0 && SEAT_STAGE_FIT == 1 && SEAT_STAGE_OPTIMIZE == 2);
PIN(SEAT_STAGE_METRICS == 3 && SEAT_STAGE_WEIGHTED_FIT == 4);
PIN(SEAT_SURFACE_OFF == 0 && SEAT_SURFACE_FITTED == 1 && SEAT_SURFACE_REFITTED == 2);
PIN(SEAT_SURFACE_LIMIT == 3 && SEAT_SURFACE_CONTROL_MESH == 4 && SEAT_SURFACE_SKIPPED_BROKEN == 5);
PIN(SEAT_LOAD_SEAT_PAN == 0 && SEAT_LOAD_BACK == 1 && SEAT_LOAD_FEET == 2);
PIN(SEAT_LOAD_SHINS == 3 && SEAT_LOAD_ARMS == 4 && SEAT_LOAD_OTHER == 5);
PIN(SEAT_LOAD_GROUP_COUNT == 6 && SEAT_LOAD_GROUP_CAPACITY == 8);
PIN(SEAT_OPTIMIZE_OFF == 0 && SEAT_OPTIMIZE_APPLIED == 1 && SEAT_OPTIMIZE_SKIPPED_BROKEN == 2);
PIN(SEAT_OPTIMIZE_REJECTED_CUT == 3 && SEAT_OPTIMIZE_REJECTED_INVALID == 4);
PIN(SEAT_OPTIMIZE_REJECTED_SHARE == 5 && SEAT_OPTIMIZE_SOLVER_FAILED == 6);
PIN(SEAT_OPTIMIZE_REJECTED_UNHELD == 7);
PIN(SEAT_ROW_FEET == 0 && SEAT_ROW_SEAT == 3 && SEAT_ROW_UPPER_BACK == 6 && SEAT_ROW_COUNT == 7);
PIN(SEAT_PART_ARMREST_LEFT == 7 && SEAT_PART_ARMREST_RIGHT == 8 && SEAT_PART_HEADREST == 9);
PIN(SEAT_PART_NONE == -1);
PIN(SEAT_FACE_SUPPORT == 0 && SEAT_FACE_CONNECTOR == 1 && SEAT_FACE_ARMREST == 2);
PIN(SEAT_FACE_BORDER == 3 && SEAT_FACE_GROUND == 4);
PIN(SEAT_FIT_PCA == 0 && SEAT_FIT_RANSAC == 1 && SEAT_FIT_FIXED_RANSAC == 2 &&
    SEAT_FIT_SKELETON == 3);
PIN(SEAT_INVALID_SELF_INTERSECTION == 1 && SEAT_INVALID_NON_CONVEX == 2 &&
    SEAT_INVALID_SHORT_EDGE == 4);
PIN(SEAT_STRUCTURE_STOOL == 1 && SEAT_STRUCTURE_MERGED_FEET == 2 &&
    SEAT_STRUCTURE_MERGED_SHINS == 4);
PIN(SEAT_STRUCTURE_MERGED_THIGHS == 8 && SEAT_STRUCTURE_ARMREST_LEFT == 16);
PIN(SEAT_STRUCTURE_ARMREST_RIGHT == 32 && SEAT_STRUCTURE_HEADREST == 64);
PIN(sizeof(seat_generate_params_t) == 568);
PIN(offsetof(seat_generate_params_t, subdivision_levels) == 520);
PIN(offsetof(seat_generate_params_t, fit_iterations) == 524);
PIN(offsetof(seat_generate_params_t, fit_smoothing) == 528);
PIN(offsetof(seat_generate_params_t, fit_pull_weight) == 560);
PIN(offsetof(seat_generate_params_t, flags) == 4);
PIN(offsetof(seat_generate_params_t, model) == 8);
PIN(offsetof(seat_generate_params_t, ransac_iterations) == 12);
PIN(offsetof(seat_generate_params_t, seed) == 16);
PIN(offsetof(seat_generate_params_t, supporting_distance) == 24);
PIN(offsetof(seat_generate_params_t, softness) == 32);
PIN(offsetof(seat_generate_params_t, skin_threshold) == 288);
PIN(offsetof(seat_generate_params_t, floor_height) == 376);
PIN(offsetof(seat_generate_params_t, reserved) == 384);
PIN(offsetof(seat_generate_params_t, smoothing_factor) == 448);
PIN(offsetof(seat_generate_params_t, plane_distance_factor) == 496);
PIN(offsetof(seat_generate_params_t, min_base_height) == 504);
PIN(offsetof(seat_generate_params_t, optimize_iterations) == 512);
PIN(offsetof(seat_generate_params_t, reserved_0_5) == 516);
PIN(sizeof(seat_metrics_t) == 592);
PIN(offsetof(seat_metrics_t, contact_held) == 264);
PIN(offsetof(seat_metrics_t, surface_status) == 304);
PIN(offsetof(seat_metrics_t, surface_distance_before_m) == 320);
PIN(offsetof(seat_metrics_t, contact_load_share) == 336);
PIN(offsetof(seat_metrics_t, control_total_support) == 400);
PIN(offsetof(seat_metrics_t, control_penetrating_vertices) == 424);
PIN(offsetof(seat_metrics_t, control_validity) == 432);
PIN(offsetof(seat_metrics_t, control_contact_load_n) == 440);
PIN(offsetof(seat_metrics_t, control_contact_sink_m) == 472);
PIN(offsetof(seat_metrics_t, control_contact_load_share) == 480);
PIN(offsetof(seat_metrics_t, surface_seconds) == 544);
PIN(offsetof(seat_metrics_t, control_max_planarity) == 552);
PIN(offsetof(seat_metrics_t, control_max_support_planarity) == 560);
PIN(offsetof(seat_metrics_t, surface_first_validity) == 568); /* 0.8.0 */
PIN(offsetof(seat_metrics_t, surface_first_self_intersecting_triangle_pairs) == 572);
PIN(offsetof(seat_metrics_t, surface_first_penetrating_vertices) == 576);
PIN(offsetof(seat_metrics_t, surface_first_penetration_m) == 584);
PIN(offsetof(seat_metrics_t, validity) == 4);
PIN(offsetof(seat_metrics_t, structure) == 8);
PIN(offsetof(seat_metrics_t, rows) == 12);
PIN(offsetof(seat_metrics_t, supported_vertices) == 16);
PIN(offsetof(seat_metrics_t, penetrating_vertices) == 24);
PIN(offsetof(seat_metrics_t, self_intersecting_faces) == 32);
PIN(offsetof(seat_metrics_t, contact_iterations) == 44);
PIN(offsetof(seat_metrics_t, total_support) == 48);
PIN(offsetof(seat_metrics_t, supported_weight_share) == 72);
PIN(offsetof(seat_metrics_t, penetration_m) == 88);
PIN(offsetof(seat_metrics_t, contact_load_n) == 104);
PIN(offsetof(seat_metrics_t, contact_peak_pressure_pa) == 136);
PIN(offsetof(seat_metrics_t, contact_sink_m) == 144);
PIN(offsetof(seat_metrics_t, optimize_status) == 168);
PIN(offsetof(seat_metrics_t, visual_error_before) == 176);
PIN(offsetof(seat_metrics_t, supported_weight_share_before) == 200);
PIN(offsetof(seat_metrics_t, base_lift_m) == 232);
PIN(offsetof(seat_metrics_t, order_violations) == 248);
PIN(offsetof(seat_metrics_t, optimize_seconds) == 256);
PIN(offsetof(seat_metrics_t, fit_seconds) == 152);
PIN(offsetof(seat_metrics_t, metrics_seconds) == 160);
PIN(offsetof(seat_metrics_t, fit_step) == 272); /* 0.7.0 */
PIN(offsetof(seat_metrics_t, armrest_left) == 276);
PIN(offsetof(seat_metrics_t, armrest_right) == 280);
PIN(offsetof(seat_metrics_t, self_intersecting_triangle_pairs) == 284);
PIN(offsetof(seat_metrics_t, max_planarity) == 288);
PIN(offsetof(seat_metrics_t, max_support_planarity) == 296);
PIN(sizeof(seat_face_t) == 16);
PIN(sizeof(seat_plane_t) == 72);
PIN(offsetof(seat_plane_t, normal) == 24);
PIN(offsetof(seat_plane_t, part) == 48);
PIN(offsetof(seat_plane_t, method) == 56);
PIN(offsetof(seat_plane_t, supported_weight) == 64);
PIN(sizeof(seat_solid_params_t) == 64);
PIN(offsetof(seat_solid_params_t, flags) == 4);
PIN(offsetof(seat_solid_params_t, thickness) == 8);
PIN(offsetof(seat_solid_params_t, reserved) == 16);
PIN(sizeof(seat_solid_stats_t) == 88);
PIN(offsetof(seat_solid_stats_t, faces_left_out) == 4);
PIN(offsetof(seat_solid_stats_t, vertex_count) == 8);
PIN(offsetof(seat_solid_stats_t, triangle_count) == 16);
PIN(offsetof(seat_solid_stats_t, thickness) == 24);
PIN(offsetof(seat_solid_stats_t, volume) == 32);
PIN(offsetof(seat_solid_stats_t, bbox_min) == 40);
PIN(offsetof(seat_solid_stats_t, bbox_max) == 64);
#endif

/* The run-time half: the library a host loads agrees with the header. */
static void runtime_matches_header(void** state) {
  (void)state;
  assert_int_equal(seat_version_number(), SEAT_VERSION_NUMBER);
  seat_body_desc_t d;
  seat_body_desc_init(&d);
  assert_int_equal(d.struct_size, sizeof d);
  seat_context_desc_t c;
  seat_context_desc_init(&c);
  assert_int_equal(c.struct_size, sizeof c);
  seat_importance_params_t ip;
  seat_importance_params_init(&ip);
  assert_int_equal(ip.struct_size, sizeof ip);
  assert_int_equal(ip.supported_roles, SEAT_IMPORTANCE_DEFAULT_ROLES);
  seat_solid_params_t sp;
  seat_solid_params_init(&sp);
  assert_int_equal(sp.struct_size, sizeof sp);
  assert_true(sp.thickness == 0); /* the default, 0.01 m */
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(runtime_matches_header)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
