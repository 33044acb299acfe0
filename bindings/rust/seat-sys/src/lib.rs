//! Raw declarations of libseat's C ABI (`include/seat.h`), one to one, with
//! the header's names and in its order. The safe API is the `seat` crate.
//!
//! Every declaration goes through one of the macros below, which also record
//! it in the tables of [`abi`]; `tests/abi_manifest.rs` compares those with
//! the header (`bindings/abi_manifest.py`). After an ABI change, add the new
//! constant, field (at the end of its struct) or function here
//! (docs/bindings.md, "After an ABI change").
#![allow(non_camel_case_types, non_snake_case, non_upper_case_globals)]

use std::marker::{PhantomData, PhantomPinned};
pub use std::os::raw::{c_char, c_void};

/// What the declaration macros record, for the ABI test.
pub mod abi {
    /// A struct field: its name, offset and Rust type as written.
    pub struct Field {
        pub name: &'static str,
        pub offset: usize,
        pub ty: &'static str,
    }
    pub struct Struct {
        pub name: &'static str,
        pub size: usize,
        pub fields: Vec<Field>,
    }
    /// A function or callback: name, return type and parameter types as written.
    pub struct Function {
        pub name: &'static str,
        pub ret: &'static str,
        pub params: &'static [&'static str],
    }
    pub use super::struct_layouts;
    pub use super::{Value, ALIASES, CALLBACKS, CONSTANTS, FUNCTIONS, MACROS, OPAQUE};
}

macro_rules! ret_type {
    () => {
        "()"
    };
    ($t:ty) => {
        stringify!($t)
    };
}

macro_rules! offset_of {
    ($s:ty, $f:ident) => {{
        let probe = std::mem::MaybeUninit::<$s>::uninit();
        let base = probe.as_ptr();
        // SAFETY: addr_of! projects to the field without reading or
        // referencing the uninitialised memory.
        let offset =
            unsafe { (std::ptr::addr_of!((*base).$f) as *const u8).offset_from(base as *const u8) };
        offset as usize
    }};
}

/// A constant's value as the ABI test compares it: a double by its bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Value {
    Integer(i64),
    Double(u64),
}

macro_rules! abi_value {
    (f64, $v:expr) => {
        // SAFETY: f64 and u64 have the same size; any bits are a valid u64.
        Value::Double(unsafe { std::mem::transmute::<f64, u64>($v) })
    };
    ($t:ident, $v:expr) => {
        Value::Integer($v as i64)
    };
}

macro_rules! abi_consts {
    ($($name:ident: $t:ident = $v:expr;)*) => {
        $(pub const $name: $t = $v;)*
        /// Every constant (enum values and numeric #defines) and its value.
        pub const CONSTANTS: &[(&str, Value)] = &[$((stringify!($name), abi_value!($t, $name))),*];
    };
}

macro_rules! abi_aliases {
    ($(pub type $name:ident = $t:ty;)*) => {
        $(pub type $name = $t;)*
        /// Scalar typedefs: the wrapper's types resolve through them.
        pub const ALIASES: &[(&str, &str)] = &[$((stringify!($name), stringify!($t))),*];
    };
}

macro_rules! abi_opaque {
    ($($name:ident),* $(,)?) => {
        $(
            /// An opaque handle type of the ABI.
            #[repr(C)]
            pub struct $name {
                _private: [u8; 0],
                _marker: PhantomData<(*mut u8, PhantomPinned)>,
            }
        )*
        pub const OPAQUE: &[&str] = &[$(stringify!($name)),*];
    };
}

macro_rules! abi_callbacks {
    ($(pub type $name:ident = fn($($arg:ident: $t:ty),* $(,)?) $(-> $ret:ty)?;)*) => {
        $(pub type $name = unsafe extern "C" fn($($arg: $t),*) $(-> $ret)?;)*
        pub const CALLBACKS: &[abi::Function] =
            &[$(abi::Function { name: stringify!($name), ret: ret_type!($($ret)?),
                                params: &[$(stringify!($t)),*] }),*];
    };
}

macro_rules! abi_structs {
    ($($(#[$meta:meta])* pub struct $name:ident { $(pub $f:ident: $t:ty,)* })*) => {
        $(
            $(#[$meta])*
            #[repr(C)]
            #[derive(Clone, Copy, Debug)]
            pub struct $name { $(pub $f: $t,)* }
        )*
        /// Every struct with its size and its fields' offsets as Rust lays them out.
        pub fn struct_layouts() -> Vec<abi::Struct> {
            vec![$(abi::Struct {
                name: stringify!($name),
                size: std::mem::size_of::<$name>(),
                fields: vec![$(abi::Field { name: stringify!($f), offset: offset_of!($name, $f),
                                            ty: stringify!($t) }),*],
            }),*]
        }
    };
}

macro_rules! abi_functions {
    ($(pub fn $name:ident($($arg:ident: $t:ty),* $(,)?) $(-> $ret:ty)?;)*) => {
        extern "C" {
            $(pub fn $name($($arg: $t),*) $(-> $ret)?;)*
        }
        pub const FUNCTIONS: &[abi::Function] =
            &[$(abi::Function { name: stringify!($name), ret: ret_type!($($ret)?),
                                params: &[$(stringify!($t)),*] }),*];
    };
}

abi_aliases! {
    pub type seat_status_t = i32;
}

abi_consts! {
    // version: the header these declarations were written against
    SEAT_VERSION_MAJOR: u32 = 0;
    SEAT_VERSION_MINOR: u32 = 8;
    SEAT_VERSION_PATCH: u32 = 0;
    SEAT_MAX_STRUCT_SIZE: u32 = 65536;
    SEAT_VERSION_NUMBER: u32 =
        SEAT_VERSION_MAJOR * 10000 + SEAT_VERSION_MINOR * 100 + SEAT_VERSION_PATCH;
    // status codes
    SEAT_OK: seat_status_t = 0;
    SEAT_ERR_INVALID_ARGUMENT: seat_status_t = 1;
    SEAT_ERR_INVALID_INPUT: seat_status_t = 2;
    SEAT_ERR_OUT_OF_MEMORY: seat_status_t = 3;
    SEAT_ERR_CANCELLED: seat_status_t = 4;
    SEAT_ERR_NO_CONVERGENCE: seat_status_t = 5;
    SEAT_ERR_INTERNAL: seat_status_t = 6;
    SEAT_ERR_BUFFER_TOO_SMALL: seat_status_t = 7;
    SEAT_ERR_BAD_COUNT: seat_status_t = 8;
    SEAT_ERR_SIZE_OVERFLOW: seat_status_t = 9;
    SEAT_ERR_BAD_STRIDE: seat_status_t = 10;
    SEAT_ERR_BAD_ARRAY_TYPE: seat_status_t = 11;
    SEAT_ERR_NOT_FINITE: seat_status_t = 12;
    SEAT_ERR_ZERO_NORMAL: seat_status_t = 13;
    SEAT_ERR_INDEX_OUT_OF_RANGE: seat_status_t = 14;
    SEAT_ERR_NEGATIVE_WEIGHT: seat_status_t = 15;
    SEAT_ERR_ZERO_WEIGHT_SUM: seat_status_t = 16;
    SEAT_ERR_BAD_PARENT: seat_status_t = 17;
    SEAT_ERR_SKELETON_CYCLE: seat_status_t = 18;
    SEAT_ERR_BAD_ROLE: seat_status_t = 19;
    SEAT_ERR_MISSING_ROLE: seat_status_t = 20;
    SEAT_ERR_BODY_SCALE: seat_status_t = 21;
    SEAT_ERR_MIRRORED: seat_status_t = 22;
    SEAT_ERR_INVERTED_MESH: seat_status_t = 23;
    SEAT_ERR_OUT_OF_RANGE: seat_status_t = 24;
    SEAT_ERR_UNSUPPORTABLE: seat_status_t = 25;
    SEAT_ERR_UNSUPPORTED_POSE: seat_status_t = 26;
    SEAT_ERR_ROTATED: seat_status_t = 27;
    // stages
    SEAT_STAGE_IMPORTANCE: i32 = 0;
    SEAT_STAGE_FIT: i32 = 1;
    SEAT_STAGE_OPTIMIZE: i32 = 2;
    SEAT_STAGE_METRICS: i32 = 3;
    SEAT_STAGE_WEIGHTED_FIT: i32 = 4;
    // scalar types
    SEAT_SCALAR_F32: i32 = 1;
    SEAT_SCALAR_F64: i32 = 2;
    SEAT_SCALAR_I32: i32 = 3;
    SEAT_SCALAR_U32: i32 = 4;
    // roles
    SEAT_ROLE_OTHER: i32 = 0;
    SEAT_ROLE_PELVIS: i32 = 1;
    SEAT_ROLE_SPINE_LOWER: i32 = 2;
    SEAT_ROLE_SPINE_MIDDLE: i32 = 3;
    SEAT_ROLE_SPINE_UPPER: i32 = 4;
    SEAT_ROLE_NECK: i32 = 5;
    SEAT_ROLE_HEAD: i32 = 6;
    SEAT_ROLE_CLAVICLE_L: i32 = 7;
    SEAT_ROLE_CLAVICLE_R: i32 = 8;
    SEAT_ROLE_UPPER_ARM_L: i32 = 9;
    SEAT_ROLE_UPPER_ARM_R: i32 = 10;
    SEAT_ROLE_FOREARM_L: i32 = 11;
    SEAT_ROLE_FOREARM_R: i32 = 12;
    SEAT_ROLE_HAND_L: i32 = 13;
    SEAT_ROLE_HAND_R: i32 = 14;
    SEAT_ROLE_THIGH_L: i32 = 15;
    SEAT_ROLE_THIGH_R: i32 = 16;
    SEAT_ROLE_SHIN_L: i32 = 17;
    SEAT_ROLE_SHIN_R: i32 = 18;
    SEAT_ROLE_FOOT_L: i32 = 19;
    SEAT_ROLE_FOOT_R: i32 = 20;
    SEAT_ROLE_TOES_L: i32 = 21;
    SEAT_ROLE_TOES_R: i32 = 22;
    SEAT_ROLE_COUNT: i32 = 23;
    SEAT_ROLE_CAPACITY: usize = 32;
    // axes
    SEAT_AXIS_DEFAULT: i32 = 0;
    SEAT_AXIS_POS_X: i32 = 1;
    SEAT_AXIS_NEG_X: i32 = 2;
    SEAT_AXIS_POS_Y: i32 = 3;
    SEAT_AXIS_NEG_Y: i32 = 4;
    SEAT_AXIS_POS_Z: i32 = 5;
    SEAT_AXIS_NEG_Z: i32 = 6;
    // body
    SEAT_BODY_DESC_MIN_SIZE: u32 = 296; // offsetof(seat_body_desc_t, units_per_metre)
    // posing
    SEAT_ROTATION_LOCAL: i32 = 0;
    SEAT_ROTATION_WORLD: i32 = 1;
    // poses
    SEAT_POSE_UPRIGHT: i32 = 0;
    SEAT_POSE_RECLINED_100: i32 = 1;
    SEAT_POSE_RECLINED_110: i32 = 2;
    SEAT_POSE_RECLINED_120: i32 = 3;
    SEAT_POSE_LEGS_ON_FOOTREST: i32 = 4;
    SEAT_POSE_ASYMMETRIC_LEGS: i32 = 5;
    SEAT_POSE_ONE_LEG_STRETCHED: i32 = 6;
    SEAT_POSE_HANDS_ON_LAP: i32 = 7;
    SEAT_POSE_FOREARMS_ON_ARMRESTS: i32 = 8;
    SEAT_POSE_SLOUCHED: i32 = 9;
    SEAT_POSE_CROSSED_LEGS: i32 = 10;
    SEAT_POSE_ANKLE_ON_KNEE: i32 = 11;
    SEAT_POSE_LEAN_FORWARD_ELBOWS_ON_KNEES: i32 = 12;
    SEAT_POSE_LEAN_FORWARD_NO_BACK: i32 = 13;
    SEAT_POSE_SIDEWAYS: i32 = 14;
    SEAT_POSE_FEET_TUCKED_UNDER: i32 = 15;
    SEAT_POSE_HIGH_STOOL_DANGLING: i32 = 16;
    SEAT_POSE_HALF_STANDING_WALL: i32 = 17;
    SEAT_POSE_CHAISE_LYING_BACK: i32 = 18;
    SEAT_POSE_STANDING: i32 = 19;
    SEAT_POSE_COUNT: i32 = 20;
    SEAT_MANIKIN_STATURE_DEFAULT_M: f64 = 1.75;
    SEAT_MANIKIN_STATURE_MIN_M: f64 = 1.40;
    SEAT_MANIKIN_STATURE_MAX_M: f64 = 2.10;
    SEAT_MANIKIN_MASS_DEFAULT_KG: f64 = 75.0;
    SEAT_MANIKIN_MASS_MIN_KG: f64 = 40.0;
    SEAT_MANIKIN_MASS_MAX_KG: f64 = 150.0;
    SEAT_MANIKIN_VERTICES_DEFAULT: i32 = 12000;
    SEAT_MANIKIN_VERTICES_MIN: i32 = 3000;
    SEAT_MANIKIN_VERTICES_MAX: i32 = 50000;
    // importance map
    SEAT_IMPORTANCE_FRICTIONLESS: u32 = 1;
    SEAT_IMPORTANCE_FLOOR: u32 = 2;
    SEAT_IMPORTANCE_FRONT_SUPPORT: u32 = 4;
    SEAT_IMPORTANCE_THROUGH_BODY: u32 = 8;
    SEAT_IMPORTANCE_DEFAULT_ROLES: u32 = 0x007F9F9E;
    SEAT_ROLES_NONE: u32 = 0x80000000;
    // the seat
    SEAT_MODEL_ADVANCED: u32 = 0;
    SEAT_MODEL_INITIAL: u32 = 1;
    SEAT_GENERATE_NO_ARMRESTS: u32 = 1;
    SEAT_GENERATE_NO_BORDER: u32 = 2;
    SEAT_GENERATE_NO_SPECIAL_CASES: u32 = 4;
    SEAT_GENERATE_HEADREST: u32 = 8;
    SEAT_GENERATE_FLOOR_HEIGHT: u32 = 16;
    SEAT_GENERATE_ALLOW_INVALID: u32 = 32;
    SEAT_GENERATE_NO_OPTIMIZE: u32 = 64;
    SEAT_GENERATE_NO_WEIGHTED_FITTING: u32 = 128;
    SEAT_GENERATE_GRID_CAGE: u32 = 256;
    SEAT_GENERATE_GENERIC_PATCH: u32 = 512; // 0.8.0
    SEAT_ROW_FEET: i32 = 0;
    SEAT_ROW_SHINS: i32 = 1;
    SEAT_ROW_THIGHS: i32 = 2;
    SEAT_ROW_SEAT: i32 = 3;
    SEAT_ROW_LOWER_BACK: i32 = 4;
    SEAT_ROW_MIDDLE_BACK: i32 = 5;
    SEAT_ROW_UPPER_BACK: i32 = 6;
    SEAT_ROW_COUNT: i32 = 7;
    SEAT_PART_ARMREST_LEFT: i32 = 7;
    SEAT_PART_ARMREST_RIGHT: i32 = 8;
    SEAT_PART_HEADREST: i32 = 9;
    SEAT_PART_NONE: i32 = -1;
    SEAT_FACE_SUPPORT: i32 = 0;
    SEAT_FACE_CONNECTOR: i32 = 1;
    SEAT_FACE_ARMREST: i32 = 2;
    SEAT_FACE_BORDER: i32 = 3;
    SEAT_FACE_GROUND: i32 = 4;
    SEAT_FIT_PCA: i32 = 0;
    SEAT_FIT_RANSAC: i32 = 1;
    SEAT_FIT_FIXED_RANSAC: i32 = 2;
    SEAT_FIT_SKELETON: i32 = 3;
    SEAT_INVALID_SELF_INTERSECTION: u32 = 1;
    SEAT_INVALID_NON_CONVEX: u32 = 2;
    SEAT_INVALID_SHORT_EDGE: u32 = 4;
    SEAT_STRUCTURE_STOOL: u32 = 1;
    SEAT_STRUCTURE_MERGED_FEET: u32 = 2;
    SEAT_STRUCTURE_MERGED_SHINS: u32 = 4;
    SEAT_STRUCTURE_MERGED_THIGHS: u32 = 8;
    SEAT_STRUCTURE_ARMREST_LEFT: u32 = 16;
    SEAT_STRUCTURE_ARMREST_RIGHT: u32 = 32;
    SEAT_STRUCTURE_HEADREST: u32 = 64;
    SEAT_STRUCTURE_LEG_REST: u32 = 128;
    SEAT_STRUCTURE_KNEELING: u32 = 256;
    SEAT_FIT_STEP_TEMPLATE: u32 = 0;
    SEAT_FIT_STEP_NO_ARMRESTS: u32 = 1;
    SEAT_FIT_STEP_MERGED_LEGS: u32 = 2;
    SEAT_FIT_STEP_LEG_REST: u32 = 3;
    SEAT_FIT_STEP_NARROW_OUTER: u32 = 4;
    SEAT_FIT_STEP_SKELETON_ROWS: u32 = 5;
    SEAT_ARMREST_NOT_TRIED: u32 = 0;
    SEAT_ARMREST_ACCEPTED: u32 = 1;
    SEAT_ARMREST_NO_LOAD: u32 = 2;
    SEAT_ARMREST_NOT_LEVEL: u32 = 3;
    SEAT_ARMREST_TOO_SMALL: u32 = 4;
    SEAT_ARMREST_OVER_SEAT: u32 = 5;
    SEAT_ARMREST_CUTS_BODY: u32 = 6;
    SEAT_ARMREST_BLOCKED: u32 = 7;
    SEAT_ARMREST_BROKE_SEAT: u32 = 8;
    SEAT_OPTIMIZE_OFF: u32 = 0;
    SEAT_OPTIMIZE_APPLIED: u32 = 1;
    SEAT_OPTIMIZE_SKIPPED_BROKEN: u32 = 2;
    SEAT_OPTIMIZE_REJECTED_CUT: u32 = 3;
    SEAT_OPTIMIZE_REJECTED_INVALID: u32 = 4;
    SEAT_OPTIMIZE_REJECTED_SHARE: u32 = 5;
    SEAT_OPTIMIZE_SOLVER_FAILED: u32 = 6;
    SEAT_OPTIMIZE_REJECTED_UNHELD: u32 = 7;
    SEAT_LOAD_SEAT_PAN: i32 = 0;
    SEAT_LOAD_BACK: i32 = 1;
    SEAT_LOAD_FEET: i32 = 2;
    SEAT_LOAD_SHINS: i32 = 3;
    SEAT_LOAD_ARMS: i32 = 4;
    SEAT_LOAD_OTHER: i32 = 5;
    SEAT_LOAD_GROUP_COUNT: i32 = 6;
    SEAT_LOAD_GROUP_CAPACITY: usize = 8;
    SEAT_SURFACE_OFF: u32 = 0;
    SEAT_SURFACE_FITTED: u32 = 1;
    SEAT_SURFACE_REFITTED: u32 = 2;
    SEAT_SURFACE_LIMIT: u32 = 3;
    SEAT_SURFACE_CONTROL_MESH: u32 = 4;
    SEAT_SURFACE_SKIPPED_BROKEN: u32 = 5;
}

/// Function-like macros of the header and their arity (each is a const fn below).
pub const MACROS: &[(&str, usize)] = &[("SEAT_ROLE_BIT", 1)];

/// `SEAT_ROLE_BIT(role)`: the bit of a role in a supported_roles mask.
pub const fn SEAT_ROLE_BIT(role: i32) -> u32 {
    1u32 << role
}

abi_opaque!(seat_context_t, seat_body_t, seat_importance_t, seat_result_t, seat_solid_t);

abi_callbacks! {
    pub type seat_progress_fn = fn(user: *mut c_void, stage: i32, fraction: f64) -> i32;
}

abi_structs! {
    pub struct seat_context_desc_t {
        pub struct_size: u32,
        pub flags: u32,
        pub reserved: [u8; 56],
    }
    pub struct seat_array_t {
        pub data: *const c_void,
        pub count: u64,
        pub stride_bytes: u64,
        pub scalar_type: i32,
        pub components: i32,
    }
    pub struct seat_body_desc_t {
        pub struct_size: u32,
        pub flags: u32,
        pub positions: seat_array_t,
        pub normals: seat_array_t,
        pub triangles: seat_array_t,
        pub skin_weights: seat_array_t,
        pub skin_joints: seat_array_t,
        pub joint_parents: seat_array_t,
        pub joint_roles: seat_array_t,
        pub joint_heads: seat_array_t,
        pub joint_tails: seat_array_t,
        pub units_per_metre: f64,
        pub up_axis: i32,
        pub forward_axis: i32,
        pub mass_kg: f64,
        pub reserved: [u8; 32],
    }
    pub struct seat_body_stats_t {
        pub struct_size: u32,
        pub joint_count: u32,
        pub vertex_count: u64,
        pub triangle_count: u64,
        pub degenerate_triangle_count: u64,
        pub height: f64,
        pub size: f64,
        pub surface_area: f64,
        pub volume: f64,
        pub centre_of_mass: [f64; 3],
        pub mass_kg: f64,
        pub bbox_min: [f64; 3],
        pub bbox_max: [f64; 3],
        pub role_vertex_count: [u64; SEAT_ROLE_CAPACITY],
        pub max_influences: u32,
        pub reserved0: u32,
        pub inward_normal_count: u64,
    }
    pub struct seat_joint_t {
        pub parent: i32,
        pub role: i32,
        pub head: [f64; 3],
        pub tail: [f64; 3],
    }
    pub struct seat_pose_t {
        pub struct_size: u32,
        pub flags: u32,
        pub rotations: seat_array_t,
        pub space: i32,
        pub reserved0: i32,
        pub root_translation: [f64; 3],
        pub reserved: [u8; 32],
    }
    pub struct seat_manikin_params_t {
        pub struct_size: u32,
        pub flags: u32,
        pub female: f64,
        pub stature_m: f64,
        pub mass_kg: f64,
        pub pose: i32,
        pub target_vertices: i32,
        pub joint_rotations: seat_array_t,
        pub bone_directions: seat_array_t,
        pub units_per_metre: f64,
        pub up_axis: i32,
        pub forward_axis: i32,
        pub reserved: [u8; 32],
    }
    pub struct seat_importance_params_t {
        pub struct_size: u32,
        pub flags: u32,
        pub supported_roles: u32,
        pub friction_edges: u32,
        pub friction_mu: f64,
        pub support_cone_deg: f64,
        pub floor_band: f64,
        pub max_iterations: u32,
        pub reserved0: u32,
        pub role_stiffness: [f64; SEAT_ROLE_CAPACITY],
        pub importance: seat_array_t,
        pub reserved: [u8; 32],
    }
    pub struct seat_importance_summary_t {
        pub struct_size: u32,
        pub iterations: u32,
        pub vertex_count: u64,
        pub candidate_vertices: u64,
        pub loaded_vertices: u64,
        pub peak_vertex: u64,
        pub peak_role: i32,
        pub reserved0: u32,
        pub body_weight_n: f64,
        pub force_residual_n: f64,
        pub torque_residual_nm: f64,
        pub total_normal_force_n: f64,
        pub loaded_area_m2: f64,
        pub mean_pressure_pa: f64,
        pub peak_pressure_pa: f64,
        pub friction_share: f64,
        pub load_per_role_n: [f64; SEAT_ROLE_CAPACITY],
        pub vertical_load_per_role_n: [f64; SEAT_ROLE_CAPACITY],
    }
    pub struct seat_generate_params_t {
        pub struct_size: u32,
        pub flags: u32,
        pub model: u32,
        pub ransac_iterations: u32,
        pub seed: u64,
        pub supporting_distance: f64,
        pub softness: [f64; SEAT_ROLE_CAPACITY],
        pub skin_threshold: f64,
        pub importance_threshold: f64,
        pub reference_penalty: f64,
        pub angle_penalty: f64,
        pub reference_angle_deg: f64,
        pub parent_angle_deg: f64,
        pub inner_width_fraction: f64,
        pub border_width: f64,
        pub crossed_legs_distance: f64,
        pub back_row_share: f64,
        pub min_edge_length: f64,
        pub floor_height: f64,
        pub reserved: [u8; 64],
        // 0.5.0
        pub smoothing_factor: f64,
        pub data_factor: f64,
        pub laplacian_factor: f64,
        pub regular_angle_factor: f64,
        pub max_angle_factor: f64,
        pub vertex_distance_factor: f64,
        pub plane_distance_factor: f64,
        pub min_base_height: f64,
        pub optimize_iterations: u32,
        pub reserved_0_5: u32,
        // 0.7.0
        pub subdivision_levels: u32,
        pub fit_iterations: u32,
        pub fit_smoothing: f64,
        pub fit_point_weight: f64,
        pub fit_plane_weight: f64,
        pub fit_penetration_weight: f64,
        pub fit_pull_weight: f64,
    }
    pub struct seat_face_t {
        pub kind: i32,
        pub part: i32,
        pub plane: i32,
        pub column: i32,
    }
    pub struct seat_plane_t {
        pub centre: [f64; 3],
        pub normal: [f64; 3],
        pub part: i32,
        pub column: i32,
        pub method: i32,
        pub reserved: i32,
        pub supported_weight: f64,
    }
    pub struct seat_metrics_t {
        pub struct_size: u32,
        pub validity: u32,
        pub structure: u32,
        pub rows: u32,
        pub supported_vertices: u64,
        pub penetrating_vertices: u64,
        pub self_intersecting_faces: u32,
        pub non_convex_faces: u32,
        pub short_edges: u32,
        pub contact_iterations: u32,
        pub total_support: f64,
        pub total_importance: f64,
        pub support_fraction: f64,
        pub supported_weight_share: f64,
        pub supported_force_share: f64,
        pub penetration_m: f64,
        pub min_edge_length_m: f64,
        pub contact_load_n: f64,
        pub contact_weight_share: f64,
        pub contact_area_m2: f64,
        pub contact_mean_pressure_pa: f64,
        pub contact_peak_pressure_pa: f64,
        pub contact_sink_m: f64,
        pub fit_seconds: f64,
        pub metrics_seconds: f64,
        // 0.5.0
        pub optimize_status: u32,
        pub optimize_iterations: u32,
        pub visual_error_before: f64,
        pub visual_error_after: f64,
        pub total_support_before: f64,
        pub supported_weight_share_before: f64,
        pub optimize_kept_share: f64,
        pub edge_shortfall_m: f64,
        pub base_height_violation_m: f64,
        pub base_lift_m: f64,
        pub rectangle_deviation_m: f64,
        pub order_violations: u32,
        pub reserved_0_5: u32,
        pub optimize_seconds: f64,
        // 0.7.0
        pub contact_held: u32,
        pub reserved_0_7: u32,
        pub fit_step: u32,
        pub armrest_left: u32,
        pub armrest_right: u32,
        pub self_intersecting_triangle_pairs: u32,
        pub max_planarity: f64,
        pub max_support_planarity: f64,
        // 0.7.0: the weighted fitting
        pub surface_status: u32,
        pub surface_iterations: u32,
        pub surface_refits: u32,
        pub reserved_0_7b: u32,
        pub surface_distance_before_m: f64,
        pub surface_distance_after_m: f64,
        pub contact_load_share: [f64; SEAT_LOAD_GROUP_CAPACITY],
        pub control_total_support: f64,
        pub control_supported_weight_share: f64,
        pub control_penetration_m: f64,
        pub control_penetrating_vertices: u64,
        pub control_validity: u32,
        pub control_self_intersecting_faces: u32,
        pub control_contact_load_n: f64,
        pub control_contact_area_m2: f64,
        pub control_contact_mean_pressure_pa: f64,
        pub control_contact_peak_pressure_pa: f64,
        pub control_contact_sink_m: f64,
        pub control_contact_load_share: [f64; SEAT_LOAD_GROUP_CAPACITY],
        pub surface_seconds: f64,
        pub control_max_planarity: f64,
        pub control_max_support_planarity: f64,
        // 0.8.0: the first fit before any refit
        pub surface_first_validity: u32,
        pub surface_first_self_intersecting_triangle_pairs: u32,
        pub surface_first_penetrating_vertices: u64,
        pub surface_first_penetration_m: f64,
    }
    // 0.7.0: the printable solid
    pub struct seat_solid_params_t {
        pub struct_size: u32,
        pub flags: u32,
        pub thickness: f64,
        pub reserved: [u8; 48],
    }
    pub struct seat_solid_stats_t {
        pub struct_size: u32,
        pub faces_left_out: u32,
        pub vertex_count: u64,
        pub triangle_count: u64,
        pub thickness: f64,
        pub volume: f64,
        pub bbox_min: [f64; 3],
        pub bbox_max: [f64; 3],
    }
}

abi_functions! {
    pub fn seat_status_string(status: seat_status_t) -> *const c_char;
    pub fn seat_version_number() -> u32;
    pub fn seat_version_string() -> *const c_char;
    pub fn seat_context_desc_init(desc: *mut seat_context_desc_t);
    pub fn seat_context_create(desc: *const seat_context_desc_t, out: *mut *mut seat_context_t)
        -> seat_status_t;
    pub fn seat_context_destroy(ctx: *mut seat_context_t);
    pub fn seat_context_last_error(ctx: *const seat_context_t) -> *const c_char;
    pub fn seat_stage_name(stage: i32) -> *const c_char;
    pub fn seat_context_set_progress(ctx: *mut seat_context_t, f: Option<seat_progress_fn>,
                                     user: *mut c_void) -> seat_status_t;
    pub fn seat_context_request_cancel(ctx: *mut seat_context_t) -> seat_status_t;
    pub fn seat_role_name(role: i32) -> *const c_char;
    pub fn seat_body_desc_init(desc: *mut seat_body_desc_t);
    pub fn seat_body_create(ctx: *mut seat_context_t, desc: *const seat_body_desc_t,
                            out: *mut *mut seat_body_t) -> seat_status_t;
    pub fn seat_body_destroy(body: *mut seat_body_t);
    pub fn seat_body_stats(body: *const seat_body_t, stats: *mut seat_body_stats_t)
        -> seat_status_t;
    pub fn seat_body_copy_positions(body: *const seat_body_t, dst: *mut f64, capacity: u64,
                                    written: *mut u64) -> seat_status_t;
    pub fn seat_body_copy_normals(body: *const seat_body_t, dst: *mut f64, capacity: u64,
                                  written: *mut u64) -> seat_status_t;
    pub fn seat_body_copy_triangles(body: *const seat_body_t, dst: *mut u32, capacity: u64,
                                    written: *mut u64) -> seat_status_t;
    pub fn seat_body_copy_joints(body: *const seat_body_t, dst: *mut seat_joint_t, capacity: u64,
                                 written: *mut u64) -> seat_status_t;
    pub fn seat_body_copy_influences(body: *const seat_body_t, influences: u32, joints: *mut i32,
                                     weights: *mut f64, capacity: u64, written: *mut u64)
        -> seat_status_t;
    pub fn seat_pose_init(pose: *mut seat_pose_t);
    pub fn seat_body_pose(ctx: *mut seat_context_t, rest: *const seat_body_t,
                          pose: *const seat_pose_t, out: *mut *mut seat_body_t) -> seat_status_t;
    pub fn seat_pose_name(pose: i32) -> *const c_char;
    pub fn seat_manikin_params_init(params: *mut seat_manikin_params_t);
    pub fn seat_manikin_create(ctx: *mut seat_context_t, params: *const seat_manikin_params_t,
                               out: *mut *mut seat_body_t) -> seat_status_t;
    pub fn seat_importance_params_init(params: *mut seat_importance_params_t);
    pub fn seat_importance_compute(ctx: *mut seat_context_t, body: *const seat_body_t,
                                   params: *const seat_importance_params_t,
                                   out: *mut *mut seat_importance_t) -> seat_status_t;
    pub fn seat_importance_destroy(map: *mut seat_importance_t);
    pub fn seat_importance_summary(map: *const seat_importance_t,
                                   summary: *mut seat_importance_summary_t) -> seat_status_t;
    pub fn seat_importance_copy_pressure(map: *const seat_importance_t, dst: *mut f64,
                                         capacity: u64, written: *mut u64) -> seat_status_t;
    pub fn seat_importance_copy_forces(map: *const seat_importance_t, dst: *mut f64,
                                       capacity: u64, written: *mut u64) -> seat_status_t;
    pub fn seat_importance_copy_importance(map: *const seat_importance_t, dst: *mut f64,
                                           capacity: u64, written: *mut u64) -> seat_status_t;
    pub fn seat_generate_params_init(params: *mut seat_generate_params_t);
    pub fn seat_generate(ctx: *mut seat_context_t, body: *const seat_body_t,
                         importance: *const seat_importance_t,
                         params: *const seat_generate_params_t, out: *mut *mut seat_result_t)
        -> seat_status_t;
    pub fn seat_result_destroy(result: *mut seat_result_t);
    pub fn seat_result_grid_dims(result: *const seat_result_t, rows: *mut u32, cols: *mut u32)
        -> seat_status_t;
    pub fn seat_result_copy_vertices(result: *const seat_result_t, dst: *mut f64, capacity: u64,
                                     written: *mut u64) -> seat_status_t;
    pub fn seat_result_copy_quads(result: *const seat_result_t, dst: *mut u32, capacity: u64,
                                  written: *mut u64) -> seat_status_t;
    pub fn seat_result_copy_faces(result: *const seat_result_t, dst: *mut seat_face_t,
                                  capacity: u64, written: *mut u64) -> seat_status_t;
    pub fn seat_result_copy_planes(result: *const seat_result_t, dst: *mut seat_plane_t,
                                   capacity: u64, written: *mut u64) -> seat_status_t;
    // 0.6.0
    pub fn seat_result_copy_extra_vertices(result: *const seat_result_t, dst: *mut f64,
                                           capacity: u64, written: *mut u64) -> seat_status_t;
    pub fn seat_result_copy_extra_quads(result: *const seat_result_t, dst: *mut u32,
                                        capacity: u64, written: *mut u64) -> seat_status_t;
    pub fn seat_result_copy_extra_faces(result: *const seat_result_t, dst: *mut seat_face_t,
                                        capacity: u64, written: *mut u64) -> seat_status_t;
    // 0.7.0
    pub fn seat_result_surface_dims(result: *const seat_result_t, rows: *mut u32, cols: *mut u32)
        -> seat_status_t;
    pub fn seat_result_copy_surface_vertices(result: *const seat_result_t, dst: *mut f64,
                                             capacity: u64, written: *mut u64) -> seat_status_t;
    pub fn seat_result_copy_surface_normals(result: *const seat_result_t, dst: *mut f64,
                                            capacity: u64, written: *mut u64) -> seat_status_t;
    pub fn seat_result_copy_surface_quads(result: *const seat_result_t, dst: *mut u32,
                                          capacity: u64, written: *mut u64) -> seat_status_t;
    pub fn seat_result_copy_surface_control_faces(result: *const seat_result_t, dst: *mut u32,
                                                  capacity: u64, written: *mut u64)
        -> seat_status_t;
    pub fn seat_result_copy_surface_locked(result: *const seat_result_t, dst: *mut u8,
                                           capacity: u64, written: *mut u64) -> seat_status_t;
    pub fn seat_result_copy_locked(result: *const seat_result_t, dst: *mut u8, capacity: u64,
                                   written: *mut u64) -> seat_status_t;
    pub fn seat_result_copy_surface_pressure(result: *const seat_result_t, dst: *mut f64,
                                             capacity: u64, written: *mut u64) -> seat_status_t;
    pub fn seat_result_metrics(result: *const seat_result_t, metrics: *mut seat_metrics_t)
        -> seat_status_t;
    // 0.7.0
    pub fn seat_fit_step_name(step: i32) -> *const c_char;
    pub fn seat_armrest_reason_name(reason: i32) -> *const c_char;
    pub fn seat_result_copy_body_contact_pressure(result: *const seat_result_t, dst: *mut f64,
                                                  capacity: u64, written: *mut u64)
        -> seat_status_t;
    pub fn seat_result_copy_seat_contact_pressure(result: *const seat_result_t, dst: *mut f64,
                                                  capacity: u64, written: *mut u64)
        -> seat_status_t;
    pub fn seat_solid_params_init(params: *mut seat_solid_params_t);
    pub fn seat_solid_create(ctx: *mut seat_context_t, result: *const seat_result_t,
                             params: *const seat_solid_params_t, out: *mut *mut seat_solid_t)
        -> seat_status_t;
    pub fn seat_solid_destroy(solid: *mut seat_solid_t);
    pub fn seat_solid_max_thickness(ctx: *mut seat_context_t, result: *const seat_result_t,
                                    thickness: *mut f64) -> seat_status_t;
    pub fn seat_solid_stats(solid: *const seat_solid_t, stats: *mut seat_solid_stats_t)
        -> seat_status_t;
    pub fn seat_solid_copy_vertices(solid: *const seat_solid_t, dst: *mut f64, capacity: u64,
                                    written: *mut u64) -> seat_status_t;
    pub fn seat_solid_copy_triangles(solid: *const seat_solid_t, dst: *mut u32, capacity: u64,
                                     written: *mut u64) -> seat_status_t;
}
