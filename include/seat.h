/*
 * seat.h: the whole C ABI of libseat, a library that designs a personalised
 * seating surface for one human body in one sitting pose.
 *
 * C99, self-contained: it includes only <stddef.h> and <stdint.h>.
 *
 * ---------------------------------------------------------------------------
 * Rules that hold for every function below
 * ---------------------------------------------------------------------------
 * Status.     Every function that can fail returns a seat_status_t. SEAT_OK is 0.
 *             The numeric values are pinned and only ever appended to: a host
 *             must treat a code it does not know as a failure, not as success.
 *             seat_status_string() names any code, known or not.
 * Messages.   A failing call that takes a context leaves a message on it that
 *             names the offending field and index ("normals[4711] is not
 *             finite"). seat_context_last_error() reads it; reading does not
 *             clear it. It stays valid until the next call that takes the same
 *             context. A successful call sets it to "".
 * Threads.    A handle (context, body) is used by one thread at a time.
 *             Distinct handles are independent and may be used from different
 *             threads at once; the library has no global mutable state and no
 *             init function. seat_version_number(), seat_version_string(),
 *             seat_status_string(), seat_role_name() and seat_stage_name() may be
 *             called from any thread at any time, and
 *             seat_context_request_cancel() from any thread while another uses
 *             the context.
 * Ownership.  Input arrays are read during the call and copied; the library
 *             never keeps a pointer to caller memory. Every handle the library
 *             returns is owned by the caller until passed to its destroy
 *             function; destroy functions accept NULL. A body does not refer to
 *             the context it was made with: the two may be destroyed in either
 *             order. The caller never free()s library memory; results are
 *             read by copy-out functions into caller buffers.
 * Failure.    A failed create call leaves *out set to NULL: there is no
 *             half-made handle. Nothing throws, aborts, asserts or prints
 *             across this boundary, whatever the input.
 * Structs.    Every desc/params/stats struct begins with uint32_t struct_size,
 *             which the caller sets to sizeof(the struct) as it was compiled.
 *             The *_init() functions set it and all defaults. A zero field
 *             means "the default". Fields are only appended, so an older caller
 *             (smaller struct_size) gets defaults for the fields it lacks, and a
 *             newer caller (larger struct_size) is accepted when the bytes the
 *             library does not know are zero. reserved[] bytes must be zero.
 *             A struct_size above SEAT_MAX_STRUCT_SIZE is rejected before any
 *             byte past the first four is read or written (0.7.0).
 * Types.      Only fixed-width integers, float, double and pointers cross the
 *             ABI: no bool, long, size_t or enum-typed fields, so P/Invoke,
 *             Rust and ctypes declarations are one-to-one.
 * Frames.     Positions come in the caller's units (units_per_metre) and axes
 *             (up_axis, forward_axis). Inside, the library works in metres in
 *             a right-handed frame with Z up, the person facing -X and the
 *             person's left at -Y. Everything handed back is converted to the
 *             caller's units and axes again.
 * Determinism. The same inputs, params and library version give the same
 *             output bytes.
 */
#ifndef SEAT_H
#define SEAT_H

#include <stddef.h>
#include <stdint.h>

/* The largest struct_size any struct may give (64 KiB, 0.7.0). */
#define SEAT_MAX_STRUCT_SIZE 65536u

/* ---- version (the only place the version is written; both builds parse it) */
#define SEAT_VERSION_MAJOR 0
#define SEAT_VERSION_MINOR 8
#define SEAT_VERSION_PATCH 0
#define SEAT_VERSION_NUMBER \
  (SEAT_VERSION_MAJOR * 10000 + SEAT_VERSION_MINOR * 100 + SEAT_VERSION_PATCH)

/* ---- export macro */
#if defined(_WIN32)
#  if defined(SEAT_BUILDING_SHARED)
#    define SEAT_API __declspec(dllexport)
#  elif defined(SEAT_STATIC)
#    define SEAT_API
#  else
#    define SEAT_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) || defined(__clang__)
#  define SEAT_API __attribute__((visibility("default")))
#else
#  define SEAT_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---- status codes: pinned, append-only ------------------------------------ */
typedef int32_t seat_status_t;
enum {
  SEAT_OK = 0,
  SEAT_ERR_INVALID_ARGUMENT = 1, /* NULL pointer, bad struct_size, non-zero
                                    reserved bytes, unknown flag or enum value */
  SEAT_ERR_INVALID_INPUT = 2,    /* input data that fits no more specific code */
  SEAT_ERR_OUT_OF_MEMORY = 3,
  SEAT_ERR_CANCELLED = 4,
  SEAT_ERR_NO_CONVERGENCE = 5,
  SEAT_ERR_INTERNAL = 6,            /* a library bug: please report the message */
  SEAT_ERR_BUFFER_TOO_SMALL = 7,    /* a copy-out destination is too small */
  SEAT_ERR_BAD_COUNT = 8,           /* an array count is zero, too large, or
                                       disagrees with another array's count */
  SEAT_ERR_SIZE_OVERFLOW = 9,       /* count x stride does not fit in memory */
  SEAT_ERR_BAD_STRIDE = 10,         /* stride smaller than one element */
  SEAT_ERR_BAD_ARRAY_TYPE = 11,     /* scalar type or component count not allowed
                                       for this array */
  SEAT_ERR_NOT_FINITE = 12,         /* NaN or infinity in a float array */
  SEAT_ERR_ZERO_NORMAL = 13,        /* a given normal has zero length, or a
                                       vertex has no triangle to compute one */
  SEAT_ERR_INDEX_OUT_OF_RANGE = 14, /* triangle vertex index or influence joint
                                       index outside its array */
  SEAT_ERR_NEGATIVE_WEIGHT = 15,    /* a skinning weight below zero */
  SEAT_ERR_ZERO_WEIGHT_SUM = 16,    /* a vertex's skinning weights sum to zero */
  SEAT_ERR_BAD_PARENT = 17,         /* joint parent out of range or the joint itself */
  SEAT_ERR_SKELETON_CYCLE = 18,     /* following parents never reaches a root */
  SEAT_ERR_BAD_ROLE = 19,           /* a role value that is not a seat_role */
  SEAT_ERR_MISSING_ROLE = 20,       /* a required role has no joint */
  SEAT_ERR_BODY_SCALE = 21,         /* body size outside 0.5-2.6 m after units */
  SEAT_ERR_MIRRORED = 22,           /* left-role joints lie on the body's right */
  SEAT_ERR_INVERTED_MESH = 23,      /* triangles enclose a non-positive volume */
  SEAT_ERR_OUT_OF_RANGE = 24,       /* a parameter outside its documented range */
  SEAT_ERR_UNSUPPORTABLE = 25,      /* no support of the allowed kind can hold
                                       the body in equilibrium */
  SEAT_ERR_UNSUPPORTED_POSE = 26,   /* the template model cannot seat this pose
                                       (since 0.7.0 only a pose without seat
                                       contact, or a seat no step of the fallback
                                       ladder makes valid): the message says why */
  SEAT_ERR_ROTATED = 27             /* 0.7.0: the skeleton points along other axes than up_axis
                                       and forward_axis say; the message names the axes it
                                       appears to have */
};

/* The name of a status code ("SEAT_ERR_NOT_FINITE"); "SEAT_ERR_UNKNOWN" for a
   code this version does not know. Static storage: never free it. */
SEAT_API const char* seat_status_string(seat_status_t status);

/* ---- version at run time: compare with SEAT_VERSION_NUMBER to detect a
        header/library mismatch */
SEAT_API uint32_t seat_version_number(void);
SEAT_API const char* seat_version_string(void); /* "MAJOR.MINOR.PATCH" of the library, static */

/* ---- context: the error sink and, later, allocator and cancel state ------- */
typedef struct seat_context seat_context_t;

typedef struct seat_context_desc_s {
  uint32_t struct_size; /* sizeof(seat_context_desc_t) */
  uint32_t flags;       /* must be 0 */
  uint8_t reserved[56]; /* must be zero */
} seat_context_desc_t;

SEAT_API void seat_context_desc_init(seat_context_desc_t* desc);
/* desc may be NULL for defaults. On failure *out is NULL; there is no context
   to carry a message, so the status is the whole answer. */
SEAT_API seat_status_t seat_context_create(const seat_context_desc_t* desc, seat_context_t** out);
SEAT_API void seat_context_destroy(seat_context_t* ctx);
/* The message of the last call that took ctx ("" after success). Owned by ctx.
   A NULL ctx gives a static message saying so. */
SEAT_API const char* seat_context_last_error(const seat_context_t* ctx);

/* ---- progress and cancel ------------------------------------------------- */
/* Stages a long call reports, in the order they run. */
enum {
  SEAT_STAGE_IMPORTANCE = 0,  /* the importance map (seat_importance_compute, or
                                 seat_generate without a map) */
  SEAT_STAGE_FIT = 1,         /* the template fit, repairs, armrests and rings */
  SEAT_STAGE_OPTIMIZE = 2,    /* the mesh optimisation (thesis chapter 5) */
  SEAT_STAGE_METRICS = 3,     /* scoring the seat that is handed back */
  SEAT_STAGE_WEIGHTED_FIT = 4 /* since 0.7.0: the weighted fitting (docs/subdivide.md), which
                                 runs after the optimisation and before the metrics: the
                                 stages run in the order importance, fit, optimize,
                                 weighted_fit, metrics */
};
/* "importance", "fit", "optimize", "metrics", "weighted_fit"; "unknown"
   otherwise. Static. */
SEAT_API const char* seat_stage_name(int32_t stage);

/* Called on the calling thread by seat_generate and seat_importance_compute
   when a stage starts (fraction 0), ends (1) and, in the optimisation, after
   every solver iteration (the share of the iteration budget spent), and in
   between; within a stage the fraction never falls. Return 0
   to go on; any other value cancels the call, which then returns
   SEAT_ERR_CANCELLED. It must not call the library with the same context. */
typedef int32_t (*seat_progress_fn)(void* user, int32_t stage, double fraction);

/* fn NULL removes the callback. user is passed back as it is. */
SEAT_API seat_status_t seat_context_set_progress(seat_context_t* ctx, seat_progress_fn fn,
                                                 void* user);
/* Asks the call running on ctx to stop: it returns SEAT_ERR_CANCELLED within
   50 ms and makes nothing (*out stays NULL). Safe from any thread while
   another uses ctx. Every call that reports progress clears the request when
   it starts, so a request made while no call runs is dropped, never left to
   cancel the next one (a host that cancels and restarts on every slider move
   relies on that). */
SEAT_API seat_status_t seat_context_request_cancel(seat_context_t* ctx);

/* ---- strided typed arrays ------------------------------------------------- */
enum { SEAT_SCALAR_F32 = 1, SEAT_SCALAR_F64 = 2, SEAT_SCALAR_I32 = 3, SEAT_SCALAR_U32 = 4 };

/* A view of count elements, each `components` scalars of `scalar_type`, the
   first at data and element i at data + i * stride_bytes. stride_bytes 0 means
   packed (components * scalar size). Read with memcpy: no alignment needed.
   An array with data == NULL is "not given". */
typedef struct seat_array_s {
  const void* data;
  uint64_t count;
  uint64_t stride_bytes;
  int32_t scalar_type; /* SEAT_SCALAR_* */
  int32_t components;
} seat_array_t;

/* ---- canonical bone roles: pinned, append-only ---------------------------- */
enum {
  SEAT_ROLE_OTHER = 0,
  SEAT_ROLE_PELVIS = 1,
  SEAT_ROLE_SPINE_LOWER = 2,
  SEAT_ROLE_SPINE_MIDDLE = 3,
  SEAT_ROLE_SPINE_UPPER = 4,
  SEAT_ROLE_NECK = 5,
  SEAT_ROLE_HEAD = 6,
  SEAT_ROLE_CLAVICLE_L = 7,
  SEAT_ROLE_CLAVICLE_R = 8,
  SEAT_ROLE_UPPER_ARM_L = 9,
  SEAT_ROLE_UPPER_ARM_R = 10,
  SEAT_ROLE_FOREARM_L = 11,
  SEAT_ROLE_FOREARM_R = 12,
  SEAT_ROLE_HAND_L = 13,
  SEAT_ROLE_HAND_R = 14,
  SEAT_ROLE_THIGH_L = 15,
  SEAT_ROLE_THIGH_R = 16,
  SEAT_ROLE_SHIN_L = 17,
  SEAT_ROLE_SHIN_R = 18,
  SEAT_ROLE_FOOT_L = 19,
  SEAT_ROLE_FOOT_R = 20,
  SEAT_ROLE_TOES_L = 21,
  SEAT_ROLE_TOES_R = 22,
  SEAT_ROLE_COUNT = 23 /* one past the last role of this version */
};
/* Capacity of per-role arrays in output structs; larger than SEAT_ROLE_COUNT
   so roles can be appended without changing struct layouts. */
#define SEAT_ROLE_CAPACITY 32

/* The lower-case name of a role ("thigh_l"), as in the fixture format; NULL
   for a value that is not a role. Static storage. */
SEAT_API const char* seat_role_name(int32_t role);

/* ---- axes ------------------------------------------------------------------ */
enum {
  SEAT_AXIS_DEFAULT = 0, /* up: +Z; forward: -X */
  SEAT_AXIS_POS_X = 1,
  SEAT_AXIS_NEG_X = 2,
  SEAT_AXIS_POS_Y = 3,
  SEAT_AXIS_NEG_Y = 4,
  SEAT_AXIS_POS_Z = 5,
  SEAT_AXIS_NEG_Z = 6
};

/* ---- body ------------------------------------------------------------------ */
typedef struct seat_body seat_body_t;

/*
 * A posed body. Arrays (see seat_array_t):
 *   positions      V x 3, f32|f64, required; V in 3 .. 50 000 000.
 *   normals        V x 3, f32|f64, optional: when absent they are computed
 *                  area-weighted from the triangles. Given normals are
 *                  normalised; a zero-length one is rejected, and so are
 *                  normals more than half of which point into the body
 *                  (SEAT_ERR_INVERTED_MESH); fewer are counted in the stats.
 *   triangles      T x 3, i32|u32, required, counter-clockwise seen from
 *                  outside; T in 1 .. 100 000 000. Degenerate triangles (a
 *                  repeated index or zero area) are counted in the stats.
 *   skin_weights   skinning weights, required, f32|f64, V rows. Two layouts:
 *                  dense (skin_joints not given): J components, one per joint;
 *                  influences (skin_joints given): k components, the weights
 *                  of the joints named by the same row of skin_joints.
 *                  Rows are relative: each is divided by its sum, which must
 *                  be positive and finite; weights must be >= 0. An influence whose
 *                  weight is exactly 0 is ignored whatever its joint index
 *                  (so -1 padding is allowed).
 *   skin_joints    V x k, i32|u32, optional (selects the influence layout).
 *   joint_parents  J x 1, i32, required: the parent joint, -1 for a root.
 *                  Any order; every chain must reach a root.
 *   joint_roles    J x 1, i32, required: a SEAT_ROLE_* per joint. Several
 *                  joints may share a role; OTHER for unmapped ones. The body
 *                  needs PELVIS, one SPINE_*, and both THIGH, SHIN and FOOT.
 *   joint_heads    J x 3, f32|f64, required: posed proximal joint positions.
 *   joint_tails    J x 3, f32|f64, required: posed distal joint positions.
 * units_per_metre  caller units in one metre (1000 for millimetres, 39.37 for
 *                  inches); 0 = 1 (metres). Must lie within 1e-6 .. 1e9
 *                  (from 1000 km to nanometres), so that every read-out, the
 *                  volume in units^3 too, stays a finite number.
 * up_axis          the caller's up (SEAT_AXIS_*); 0 = +Z.
 * forward_axis     the direction the person faces, in the caller's axes;
 *                  0 = -X. Must be perpendicular to up_axis.
 *                  The axes are read as a right-handed frame: the person's left
 *                  is up x forward. Left-role joints found on the right are
 *                  rejected (SEAT_ERR_MIRRORED), never mirrored silently.
 * mass_kg          the body's mass, 1 .. 1000 kg; 0 = enclosed volume x
 *                  1010 kg/m^3.
 * The body's size (the largest extent of its bounding box) must lie within
 * 0.5 .. 2.6 m after unit conversion.
 */
typedef struct seat_body_desc_s {
  uint32_t struct_size; /* sizeof(seat_body_desc_t) */
  uint32_t flags;       /* must be 0 */
  seat_array_t positions;
  seat_array_t normals;
  seat_array_t triangles;
  seat_array_t skin_weights;
  seat_array_t skin_joints;
  seat_array_t joint_parents;
  seat_array_t joint_roles;
  seat_array_t joint_heads;
  seat_array_t joint_tails;
  /* optional tail: a struct_size that ends before any of these gives defaults */
  double units_per_metre;
  int32_t up_axis;
  int32_t forward_axis;
  double mass_kg;
  uint8_t reserved[32]; /* must be zero */
} seat_body_desc_t;

/* The smallest struct_size seat_body_create accepts: the required arrays. */
#define SEAT_BODY_DESC_MIN_SIZE ((uint32_t)(offsetof(seat_body_desc_t, units_per_metre)))

SEAT_API void seat_body_desc_init(seat_body_desc_t* desc);
SEAT_API seat_status_t seat_body_create(seat_context_t* ctx, const seat_body_desc_t* desc,
                                        seat_body_t** out);
SEAT_API void seat_body_destroy(seat_body_t* body);

/* Statistics, in the caller's units and axes. */
typedef struct seat_body_stats_s {
  uint32_t struct_size; /* set by the caller: sizeof(seat_body_stats_t) */
  uint32_t joint_count;
  uint64_t vertex_count;
  uint64_t triangle_count;
  uint64_t degenerate_triangle_count;
  double height;            /* extent along the up axis */
  double size;              /* largest bounding-box extent (the scale check) */
  double surface_area;      /* units^2 */
  double volume;            /* enclosed, units^3 (divergence theorem) */
  double centre_of_mass[3]; /* of the enclosed solid, uniform density */
  double mass_kg;           /* desc.mass_kg, else volume x 1010 kg/m^3 */
  double bbox_min[3];
  double bbox_max[3];
  /* vertices whose largest summed skinning weight belongs to each role,
     indexed by SEAT_ROLE_*; entries >= SEAT_ROLE_COUNT are 0 */
  uint64_t role_vertex_count[SEAT_ROLE_CAPACITY];
  uint32_t max_influences; /* the most non-zero skinning weights of a vertex */
  uint32_t reserved0;
  /* 0.7.0: given normals that point into the body at their vertex, against
     its outward-wound triangles (a warning; more than half of them are
     rejected with SEAT_ERR_INVERTED_MESH). 0 without given normals. */
  uint64_t inward_normal_count;
} seat_body_stats_t;

/* Fills *stats up to stats->struct_size (which must cover at least up to
   mass_kg); bytes past the library's own struct are zeroed. */
SEAT_API seat_status_t seat_body_stats(const seat_body_t* body, seat_body_stats_t* stats);

/* Copy-out of the body's arrays in the caller's units and axes (3 doubles a
   vertex, 3 indices a triangle). dst NULL asks for the size: *written gets
   the number of scalars needed. A capacity (in scalars) that is too small
   gives SEAT_ERR_BUFFER_TOO_SMALL and writes nothing. */
SEAT_API seat_status_t seat_body_copy_positions(const seat_body_t* body, double* dst,
                                                uint64_t capacity, uint64_t* written);
SEAT_API seat_status_t seat_body_copy_normals(const seat_body_t* body, double* dst,
                                              uint64_t capacity, uint64_t* written);
SEAT_API seat_status_t seat_body_copy_triangles(const seat_body_t* body, uint32_t* dst,
                                                uint64_t capacity, uint64_t* written);

/* One joint of a body's skeleton, in the caller's units and axes. */
typedef struct seat_joint_s {
  int32_t parent; /* -1 for a root */
  int32_t role;   /* SEAT_ROLE_* */
  double head[3];
  double tail[3];
} seat_joint_t;

/* Copies the skeleton: capacity and *written count joints. */
SEAT_API seat_status_t seat_body_copy_joints(const seat_body_t* body, seat_joint_t* dst,
                                             uint64_t capacity, uint64_t* written);

/* Copies the skinning weights as `influences` (joint, weight) pairs a vertex,
   largest first, rows padded with joint -1 and weight 0; weights sum to 1.
   capacity and *written count rows (vertices). A vertex with more than
   `influences` non-zero weights gives SEAT_ERR_BUFFER_TOO_SMALL; the stats'
   max_influences says how many are enough. */
SEAT_API seat_status_t seat_body_copy_influences(const seat_body_t* body, uint32_t influences,
                                                 int32_t* joints, double* weights,
                                                 uint64_t capacity, uint64_t* written);

/* ---- posing a body given in its rest pose ---------------------------------- */

enum {
  SEAT_ROTATION_LOCAL = 0, /* relative to the parent joint, composed from the root */
  SEAT_ROTATION_WORLD = 1  /* each bone's rest-to-pose rotation in the world */
};

/*
 * Joint rotations for seat_body_pose (linear blend skinning).
 *   rotations         J rows, one per joint of the rest body (in its joint
 *                     order), f32|f64: a unit quaternion (x, y, z, w; 4
 *                     components) or a row-major 3x3 rotation matrix (9), in
 *                     the rest body's axes. A LOCAL rotation acts in the
 *                     parent's frame relative to the rest pose; a WORLD one is
 *                     the bone's whole rest-to-pose rotation.
 *   space             SEAT_ROTATION_LOCAL (default) or SEAT_ROTATION_WORLD.
 *   root_translation  added to every root joint, in the rest body's units.
 * Posed vertices are v' = sum_j w_j (R_j (v - head_j) + head'_j); normals are
 * recomputed from the posed triangles; the mass is the rest body's.
 */
typedef struct seat_pose_s {
  uint32_t struct_size; /* sizeof(seat_pose_t) */
  uint32_t flags;       /* must be 0 */
  seat_array_t rotations;
  int32_t space;
  int32_t reserved0; /* must be zero */
  double root_translation[3];
  uint8_t reserved[32]; /* must be zero */
} seat_pose_t;

SEAT_API void seat_pose_init(seat_pose_t* pose);
SEAT_API seat_status_t seat_body_pose(seat_context_t* ctx, const seat_body_t* rest,
                                      const seat_pose_t* pose, seat_body_t** out);

/* ---- the built-in manikin ------------------------------------------------ */

/* Named poses of the pose library (docs/poses.md): pinned, append-only. */
enum {
  SEAT_POSE_UPRIGHT = 0,
  SEAT_POSE_RECLINED_100 = 1, /* trunk-thigh angle about 100 degrees */
  SEAT_POSE_RECLINED_110 = 2,
  SEAT_POSE_RECLINED_120 = 3,
  SEAT_POSE_LEGS_ON_FOOTREST = 4,
  SEAT_POSE_ASYMMETRIC_LEGS = 5,
  SEAT_POSE_ONE_LEG_STRETCHED = 6,
  SEAT_POSE_HANDS_ON_LAP = 7,
  SEAT_POSE_FOREARMS_ON_ARMRESTS = 8,
  SEAT_POSE_SLOUCHED = 9,
  SEAT_POSE_CROSSED_LEGS = 10, /* special (thesis 4.3.3) */
  SEAT_POSE_ANKLE_ON_KNEE = 11,
  SEAT_POSE_LEAN_FORWARD_ELBOWS_ON_KNEES = 12,
  SEAT_POSE_LEAN_FORWARD_NO_BACK = 13,
  SEAT_POSE_SIDEWAYS = 14, /* challenge set (thesis 8.2.1) */
  SEAT_POSE_FEET_TUCKED_UNDER = 15,
  SEAT_POSE_HIGH_STOOL_DANGLING = 16,
  SEAT_POSE_HALF_STANDING_WALL = 17,
  SEAT_POSE_CHAISE_LYING_BACK = 18,
  SEAT_POSE_STANDING = 19, /* the rest pose, for measuring */
  SEAT_POSE_COUNT = 20
};

/* The name of a pose ("reclined_110"); NULL for a value that is not one. */
SEAT_API const char* seat_pose_name(int32_t pose);

/* The manikin's defaults and ranges: the one place the library, the
   command-line tool and the docs take them from. */
#define SEAT_MANIKIN_STATURE_DEFAULT_M 1.75
#define SEAT_MANIKIN_STATURE_MIN_M 1.40
#define SEAT_MANIKIN_STATURE_MAX_M 2.10
#define SEAT_MANIKIN_MASS_DEFAULT_KG 75.0
#define SEAT_MANIKIN_MASS_MIN_KG 40.0
#define SEAT_MANIKIN_MASS_MAX_KG 150.0
#define SEAT_MANIKIN_VERTICES_DEFAULT 12000
#define SEAT_MANIKIN_VERTICES_MIN 3000
#define SEAT_MANIKIN_VERTICES_MAX 50000

/*
 * The parametric manikin (docs/manikin.md). Zero fields take the defaults.
 *   female           0 = male (default) .. 1 = female; between blends the
 *                    anthropometric tables.
 *   stature_m        SEAT_MANIKIN_STATURE_MIN_M .. _MAX_M (1.40 .. 2.10,
 *                    default 1.75): standing height.
 *   mass_kg          SEAT_MANIKIN_MASS_MIN_KG .. _MAX_KG (40 .. 150, default
 *                    75); the body's volume x 1010 kg/m^3 matches it in the
 *                    standing pose.
 *   pose             SEAT_POSE_* (default SEAT_POSE_UPRIGHT).
 *   target_vertices  SEAT_MANIKIN_VERTICES_MIN .. _MAX (3000 .. 50000,
 *                    default 12000): the mesh resolution.
 *   joint_rotations  optional, SEAT_ROLE_COUNT x 4, f32|f64: row r is the
 *                    local rotation (unit quaternion x, y, z, w, in the
 *                    output axes) of role r's joint relative to the standing
 *                    rest pose, acting in its parent's frame; row 0 (OTHER) is
 *                    ignored. Replaces `pose`.
 *   bone_directions  optional, SEAT_ROLE_COUNT x 3, f32|f64: row r, when not
 *                    zero, turns role r's bone (head to tail) onto that world
 *                    direction in the output axes (after pose or
 *                    joint_rotations), keeping its inherited twist: the way
 *                    motion capture is retargeted.
 *   units_per_metre, up_axis, forward_axis: the frame of the output body, as
 *                    in seat_body_desc_t.
 * The body is placed with the hip-joint centre at x = y = 0 (internal frame)
 * and its lowest point on the floor, z = 0. Its skeleton has one joint per
 * role (OTHER excepted), in role order.
 */
typedef struct seat_manikin_params_s {
  uint32_t struct_size; /* sizeof(seat_manikin_params_t) */
  uint32_t flags;       /* must be 0 */
  double female;
  double stature_m;
  double mass_kg;
  int32_t pose;
  int32_t target_vertices;
  seat_array_t joint_rotations;
  seat_array_t bone_directions;
  double units_per_metre;
  int32_t up_axis;
  int32_t forward_axis;
  uint8_t reserved[32]; /* must be zero */
} seat_manikin_params_t;

SEAT_API void seat_manikin_params_init(seat_manikin_params_t* params);
/* params may be NULL for the default manikin. */
SEAT_API seat_status_t seat_manikin_create(seat_context_t* ctx, const seat_manikin_params_t* params,
                                           seat_body_t** out);

/* ---- the importance map: where the body wants support ---------------------
 *
 * docs/importance.md. The body is rigid; its weight M g acts at the centre of
 * mass. Support pressure p_i >= 0 acts at candidate vertices along the support
 * direction (into the body: minus the outward normal), with Coulomb friction
 * as a pyramid of K edges. The map minimises the integral of p^2 / k over the
 * surface subject to force and torque balance: the pressure of a perfectly
 * conforming support under the whole lower side of the body. It is solved
 * exactly through its 6-dimensional dual (semismooth Newton, line search).
 *
 * Physical quantities are SI whatever the body's units: pressure in Pa, force
 * in N, torque in N m, area in m^2. Force vectors are in the caller's axes.
 */
typedef struct seat_importance seat_importance_t;

/* params.flags */
enum {
  SEAT_IMPORTANCE_FRICTIONLESS = 1,  /* normal forces only (mu and K unused) */
  SEAT_IMPORTANCE_FLOOR = 2,         /* the feet stand on a floor: see floor_band */
  SEAT_IMPORTANCE_FRONT_SUPPORT = 4, /* let the support push from the front too */
  SEAT_IMPORTANCE_THROUGH_BODY = 8   /* and where the body covers itself: see below */
};

/* params.supported_roles: bit r set = role r may be supported. */
#define SEAT_ROLE_BIT(role) (1u << (role))
/* The thesis's supported parts (3.5): pelvis, spine, clavicles, upper arms,
   forearms, thighs, shins, feet and toes; not the head, neck, hands or OTHER. */
#define SEAT_IMPORTANCE_DEFAULT_ROLES 0x007F9F9Eu
/* A mask that supports no role (0 means the default set). */
#define SEAT_ROLES_NONE 0x80000000u

/*
 * Params (zero fields take the defaults):
 *   flags            SEAT_IMPORTANCE_* bits.
 *   supported_roles  role mask; 0 = SEAT_IMPORTANCE_DEFAULT_ROLES, SEAT_ROLES_NONE
 *                    = none. A vertex's share of each role is its skinning weight.
 *   friction_edges   K, the edges of the friction pyramid: 3 .. 64 (default 8).
 *   friction_mu      the friction coefficient: (0, 2] (default 0.5).
 *   support_cone_deg a vertex is a candidate when its support direction lies
 *                    within this angle of up: (0, 180] (default 100, so
 *                    vertical surfaces such as the back take horizontal loads).
 *                    A seat pushes from below, behind and the sides, never from
 *                    in front: support directions within 60 degrees of pushing
 *                    the person backwards (the front of the chest, shins and
 *                    knees) are not candidates unless the flags have
 *                    SEAT_IMPORTANCE_FRONT_SUPPORT. Nor are vertices that
 *                    the body covers itself: another part of it lies within
 *                    0.2 m in front of them along their normal (the forearms
 *                    of hands on the lap, the upper leg of crossed legs), so
 *                    no seat can reach them; SEAT_IMPORTANCE_THROUGH_BODY
 *                    keeps them.
 *   floor_band       with SEAT_IMPORTANCE_FLOOR: the feet and toes are carried
 *                    straight up by a floor at their lowest vertex, and only
 *                    their vertices within floor_band above it touch it; in the
 *                    body's units, 0 = 0.02 m.
 *   max_iterations   Newton iteration cap: 1 .. 10000 (default 100); reaching
 *                    it gives SEAT_ERR_NO_CONVERGENCE.
 *   role_stiffness   per role, N/m^3 (1e-6 .. 1e12, default 2.5e5): the stiffness of the
 *                    support under that part (the thesis's softness); pressure
 *                    goes preferentially to stiffer parts. Only ratios matter
 *                    here. Entries >= SEAT_ROLE_COUNT must be 0.
 *   importance       optional, V x 1, f32|f64, finite, >= 0, at most 1e150,
 *                    not all 0: the host's own per-vertex importance, which
 *                    then replaces the pressure as the weight the fitting
 *                    uses. Only its ratios matter: any scale gives the same
 *                    seat, and total support scales with it. The pressure and
 *                    forces are still computed, for the metrics.
 */
typedef struct seat_importance_params_s {
  uint32_t struct_size; /* sizeof(seat_importance_params_t) */
  uint32_t flags;
  uint32_t supported_roles;
  uint32_t friction_edges;
  double friction_mu;
  double support_cone_deg;
  double floor_band;
  uint32_t max_iterations;
  uint32_t reserved0; /* must be zero */
  double role_stiffness[SEAT_ROLE_CAPACITY];
  seat_array_t importance;
  uint8_t reserved[32]; /* must be zero */
} seat_importance_params_t;

SEAT_API void seat_importance_params_init(seat_importance_params_t* params);

/* Computes the map of `body` (params NULL for the defaults). Fails with
   SEAT_ERR_UNSUPPORTABLE when no vertex may be supported or the candidates
   cannot balance the body, SEAT_ERR_NO_CONVERGENCE at the iteration cap.
   The map does not refer to the body: either may be destroyed first. */
SEAT_API seat_status_t seat_importance_compute(seat_context_t* ctx, const seat_body_t* body,
                                               const seat_importance_params_t* params,
                                               seat_importance_t** out);
SEAT_API void seat_importance_destroy(seat_importance_t* map);

typedef struct seat_importance_summary_s {
  uint32_t struct_size; /* set by the caller */
  uint32_t iterations;  /* Newton iterations of the dual solve */
  uint64_t vertex_count;
  uint64_t candidate_vertices; /* vertices that may carry load */
  uint64_t loaded_vertices;    /* vertices with pressure > 0 */
  uint64_t peak_vertex;        /* index of the highest pressure */
  int32_t peak_role;           /* the role with most weight at peak_vertex */
  uint32_t reserved0;
  double body_weight_n;        /* M g */
  double force_residual_n;     /* |sum of forces - M g up| */
  double torque_residual_nm;   /* |sum of torques about the centre of mass| */
  double total_normal_force_n; /* sum of pressure x vertex area */
  double loaded_area_m2;       /* surface where the pressure is > 0 */
  double mean_pressure_pa;     /* total_normal_force_n / loaded_area_m2 */
  double peak_pressure_pa;
  double friction_share; /* |sum of tangential forces| / sum of |forces| */
  /* normal force (N) carried by each role, split by the vertices' stiffness
     shares; and the upward (against gravity) part of the force, which sums to
     body_weight_n. Indexed by SEAT_ROLE_*. */
  double load_per_role_n[SEAT_ROLE_CAPACITY];
  double vertical_load_per_role_n[SEAT_ROLE_CAPACITY];
} seat_importance_summary_t;

/* Fills *summary up to summary->struct_size (at least up to peak_pressure_pa);
   bytes past the library's own struct are zeroed. */
SEAT_API seat_status_t seat_importance_summary(const seat_importance_t* map,
                                               seat_importance_summary_t* summary);

/* Per-vertex copy-outs, as for the body: pressure (Pa, 1 a vertex), force (N,
   3 a vertex, caller's axes) and the importance the fitting uses (the
   pressure, or the host's importance; 1 a vertex). dst NULL asks for the size. */
SEAT_API seat_status_t seat_importance_copy_pressure(const seat_importance_t* map, double* dst,
                                                     uint64_t capacity, uint64_t* written);
SEAT_API seat_status_t seat_importance_copy_forces(const seat_importance_t* map, double* dst,
                                                   uint64_t capacity, uint64_t* written);
SEAT_API seat_status_t seat_importance_copy_importance(const seat_importance_t* map, double* dst,
                                                       uint64_t capacity, uint64_t* written);

/* ---- the seat: the template model fitted to the body ----------------------
 *
 * docs/template.md (thesis chapter 4). Planes are fitted to the body's parts
 * by importance-weighted PCA and constrained RANSAC, intersected into a grid
 * of quads (rows from the feet to the upper back, columns from the person's
 * left to right), refined with armrests, a border ring and a ground ring, and
 * scored. The result is one connected quad grid: (rows + 1) x (cols + 1)
 * vertices, row-major, vertex (r, c) at index r * (cols + 1) + c; face (r, c)
 * has the vertices (r, c), (r + 1, c), (r + 1, c + 1), (r, c + 1), ordered so
 * its normal faces the body.
 *
 * Lengths in params are in the body's units (0 takes the default, given in
 * metres); outputs are in the caller's axes and units, except the physical
 * metrics, which are SI.
 */
typedef struct seat_result seat_result_t;

/* params.model */
enum {
  SEAT_MODEL_ADVANCED = 0, /* the 3 x 7 grid (thesis 4.3) */
  SEAT_MODEL_INITIAL = 1   /* one strip of free faces (thesis 4.2): no rings; its
                              armrests are faces outside the grid (since 0.6.0) */
};

/* params.flags */
enum {
  SEAT_GENERATE_NO_ARMRESTS = 1,      /* never add armrests */
  SEAT_GENERATE_NO_BORDER = 2,        /* no border or ground rings: the fitted grid only
                                         (always so for SEAT_MODEL_INITIAL) */
  SEAT_GENERATE_NO_SPECIAL_CASES = 4, /* neither drop back rows nor merge crossed legs */
  SEAT_GENERATE_HEADREST = 8,         /* SEAT_MODEL_INITIAL only: add a headrest face */
  SEAT_GENERATE_FLOOR_HEIGHT = 16,    /* floor_height is given (else the body's lowest point) */
  SEAT_GENERATE_ALLOW_INVALID = 32,   /* return a seat that cuts into the body or is
                                         invalid (flagged in the metrics) instead of
                                         SEAT_ERR_UNSUPPORTED_POSE */
  SEAT_GENERATE_NO_OPTIMIZE = 64,     /* skip the mesh optimisation: the fitted grid */
  /* 0.7.0: the weighted fitting (docs/subdivide.md) */
  SEAT_GENERATE_NO_WEIGHTED_FITTING = 128, /* skip it: the surface is the control mesh itself */
  SEAT_GENERATE_GRID_CAGE = 256,           /* fit the grid itself (the thesis's variant), not
                                              the grid refined once */
  /* 0.8.0 */
  SEAT_GENERATE_GENERIC_PATCH = 512 /* fit from a generic rectangular patch spanning the body
                                       instead of the template's control mesh, for the
                                       thesis's comparison (7.2.4; docs/subdivide.md, "Generic
                                       patch comparison"): same params, same fit, same guard.
                                       With SEAT_GENERATE_NO_WEIGHTED_FITTING it has nothing
                                       to act on: SEAT_ERR_INVALID_ARGUMENT */
};

/* Template rows, from the floor up (thesis 4.3.1). */
enum {
  SEAT_ROW_FEET = 0,
  SEAT_ROW_SHINS = 1,
  SEAT_ROW_THIGHS = 2,
  SEAT_ROW_SEAT = 3,
  SEAT_ROW_LOWER_BACK = 4,
  SEAT_ROW_MIDDLE_BACK = 5,
  SEAT_ROW_UPPER_BACK = 6,
  SEAT_ROW_COUNT = 7,
  SEAT_PART_ARMREST_LEFT = 7, /* seat_face_t.part of armrest faces */
  SEAT_PART_ARMREST_RIGHT = 8,
  SEAT_PART_HEADREST = 9,
  SEAT_PART_NONE = -1
};

/* seat_face_t.kind */
enum {
  SEAT_FACE_SUPPORT = 0,   /* lies on a plane fitted to a body part */
  SEAT_FACE_CONNECTOR = 1, /* joins supporting faces (the middle of the leg rows, bridges,
                              the initial model's armrests to its seat face) */
  SEAT_FACE_ARMREST = 2,
  SEAT_FACE_BORDER = 3, /* the extruded border ring */
  SEAT_FACE_GROUND = 4  /* the ring down to the floor rectangle */
};

/*
 * Params (zero fields take the defaults; docs/template.md gives each
 * constant's source in the thesis):
 *   flags                 SEAT_GENERATE_* bits.
 *   model                 SEAT_MODEL_*.
 *   seed                  the RANSAC sampling seed (default 0 is a seed like
 *                         any other).
 *   ransac_iterations     vertex triples per plane: 1 .. 100000 (default 300).
 *   supporting_distance   t^u: a body vertex counts as supported up to this far
 *                         in front of a face: (0, body size] (default 0.02 m).
 *   softness              t^s per role: how far a face may sink into that part:
 *                         [0, body size] (0 = the default table: 0.03 m under
 *                         the pelvis and thighs, 0.02 m on the back and legs,
 *                         0.01 m elsewhere). Entries >= SEAT_ROLE_COUNT must be 0.
 *   skin_threshold        tau^s of eq. 4.1: (0, 1] (default 0.5).
 *   importance_threshold  tau^r of eq. 4.1, as a fraction of the largest
 *                         importance: [0, 1) (default 0.01).
 *   reference_penalty     lambda^r of eq. 4.9: [0, 1] (default 1).
 *   angle_penalty         lambda^a of eq. 4.9: [0, 1] (default 1).
 *   reference_angle_deg   the angle where p^r reaches 0 (eq. 4.7): (0, 180] (default 45).
 *   parent_angle_deg      the angle where p^a and p^d reach 0 (eq. 4.8, 4.10,
 *                         m^alpha): (0, 180] (default 30).
 *   inner_width_fraction  s^w: half the inner column's width as a fraction of
 *                         the row's width: (0, 0.5) (default 0.2).
 *   border_width          the width of the outer columns beyond the column
 *                         lines and of the border ring (default 0.13 m).
 *   crossed_legs_distance legs closer than this are one plane (default 0.15 m).
 *   back_row_share        a back row whose importance is below this share of
 *                         the total is dropped, with every row above it, and
 *                         the seat becomes a stool: [0, 1) (default 0.01).
 *   min_edge_length       edges shorter than this are flagged (default 0.01 m).
 *   floor_height          with SEAT_GENERATE_FLOOR_HEIGHT: the floor's height
 *                         along the body's up axis, in its units, at or below
 *                         the body's lowest point; otherwise ignored and the
 *                         floor is at the body's lowest point (the manikin's
 *                         floor).
 *
 * The mesh optimisation (thesis chapter 5, docs/optimize.md), after the fit
 * unless SEAT_GENERATE_NO_OPTIMIZE; every factor must be finite and >= 0, and
 * 0 takes the default (to weaken a term give a small factor, not 0):
 *   smoothing_factor      f_S = lambda_S of eq. 5.1 (default 1, thesis 7.2.1).
 *   data_factor           f_D = lambda_D of eq. 5.1 (default 5; the thesis's
 *                         alternative is 2).
 *   laplacian_factor, regular_angle_factor, max_angle_factor,
 *   vertex_distance_factor, plane_distance_factor
 *                         multiply the default weight of S_L (eq. 5.2), the
 *                         two parts of S_A (eq. 5.3), D_V (eq. 5.4) and D_P
 *                         (eq. 5.5) (default 1 each; docs/optimize.md gives
 *                         the weights they scale).
 *   min_base_height       the ground rectangle may sink no lower than this
 *                         above the floor, body units: [0, body size]
 *                         (default 0: on the floor).
 *   optimize_iterations   the solver's iteration budget: 1 .. 1000 (default 15).
 * The optimised grid is handed back only if it cuts into the body nowhere,
 * stays a valid grid and keeps the supported share of body weight within one
 * percentage point; otherwise the fitted one is, and the metrics say why
 * (seat_metrics_t.optimize_status).
 */
typedef struct seat_generate_params_s {
  uint32_t struct_size; /* sizeof(seat_generate_params_t) */
  uint32_t flags;
  uint32_t model;
  uint32_t ransac_iterations;
  uint64_t seed;
  double supporting_distance;
  double softness[SEAT_ROLE_CAPACITY];
  double skin_threshold;
  double importance_threshold;
  double reference_penalty;
  double angle_penalty;
  double reference_angle_deg;
  double parent_angle_deg;
  double inner_width_fraction;
  double border_width;
  double crossed_legs_distance;
  double back_row_share;
  double min_edge_length;
  double floor_height;
  uint8_t reserved[64]; /* must be zero */
  /* 0.5.0 */
  double smoothing_factor;
  double data_factor;
  double laplacian_factor;
  double regular_angle_factor;
  double max_angle_factor;
  double vertex_distance_factor;
  double plane_distance_factor;
  double min_base_height;
  uint32_t optimize_iterations;
  uint32_t reserved_0_5; /* must be zero */
  /* 0.7.0: the weighted fitting */
  uint32_t subdivision_levels;
  uint32_t fit_iterations;
  double fit_smoothing;
  double fit_point_weight;
  double fit_plane_weight;
  double fit_penetration_weight;
  double fit_pull_weight;
} seat_generate_params_t;

SEAT_API void seat_generate_params_init(seat_generate_params_t* params);

/*
 * Fits the template model to the body. importance may be NULL for the
 * default map (seat_importance_compute with default params); otherwise it
 * must have been computed on this body. params may be NULL for the defaults.
 * A pose the template cannot seat gives SEAT_ERR_UNSUPPORTED_POSE and the
 * reason; *out is then NULL. The result owns copies of everything it reports.
 */
SEAT_API seat_status_t seat_generate(seat_context_t* ctx, const seat_body_t* body,
                                     const seat_importance_t* importance,
                                     const seat_generate_params_t* params, seat_result_t** out);
SEAT_API void seat_result_destroy(seat_result_t* result);

/* The grid's size in faces; it has (rows + 1) x (cols + 1) vertices. */
SEAT_API seat_status_t seat_result_grid_dims(const seat_result_t* result, uint32_t* rows,
                                             uint32_t* cols);
/* Vertices: 3 doubles each, caller's axes and units. dst NULL asks for the size. */
SEAT_API seat_status_t seat_result_copy_vertices(const seat_result_t* result, double* dst,
                                                 uint64_t capacity, uint64_t* written);
/* Quads: 4 vertex indices each, in the order the comment above gives. */
SEAT_API seat_status_t seat_result_copy_quads(const seat_result_t* result, uint32_t* dst,
                                              uint64_t capacity, uint64_t* written);

typedef struct seat_face_s {
  int32_t kind;   /* SEAT_FACE_* */
  int32_t part;   /* SEAT_ROW_* or SEAT_PART_* it supports; SEAT_PART_NONE */
  int32_t plane;  /* index into the planes, or -1 */
  int32_t column; /* 0 left, 1 middle, 2 right within the fitted grid; -1 outside it */
} seat_face_t;

/* One seat_face_t per face, row-major. */
SEAT_API seat_status_t seat_result_copy_faces(const seat_result_t* result, seat_face_t* dst,
                                              uint64_t capacity, uint64_t* written);

typedef struct seat_plane_s {
  double centre[3]; /* caller's axes and units */
  double normal[3]; /* unit, towards the body */
  int32_t part;     /* SEAT_ROW_* or SEAT_PART_* */
  int32_t column;   /* 0, 1, 2, or -1 for a whole-row plane */
  int32_t method;   /* SEAT_FIT_* */
  int32_t reserved;
  double supported_weight; /* w_P of eq. 4.6: the importance it supports */
} seat_plane_t;

/* seat_plane_t.method */
enum {
  SEAT_FIT_PCA = 0,
  SEAT_FIT_RANSAC = 1,
  SEAT_FIT_FIXED_RANSAC = 2,
  SEAT_FIT_SKELETON = 3 /* too little importance to fit to: the plane faces the
                           part's support side (from its bone) and touches it */
};

SEAT_API seat_status_t seat_result_copy_planes(const seat_result_t* result, seat_plane_t* dst,
                                               uint64_t capacity, uint64_t* written);

/*
 * Faces outside the grid (since 0.6.0). The initial model keeps its armrests
 * apart from the strip, as the thesis does (4.2.4): each is a rectangle on
 * its forearm's plane (SEAT_FACE_ARMREST, part SEAT_PART_ARMREST_*) joined to
 * the seat face by one non-planar quad (SEAT_FACE_CONNECTOR, part
 * SEAT_PART_NONE) that shares the seat face's side edge, so it stands where
 * the advanced model's armrest columns could not (thesis figure 7.9). They
 * are not part of the grid, which alone stays the manifold control mesh; the
 * seat face's side edge is then used by three faces. Their vertices number on
 * from the grid's: extra vertex i has the index (rows + 1) x (cols + 1) + i,
 * and their quads (4 indices each, the normal facing the body) use those and
 * grid vertices. One seat_face_t each, column -1. The metrics cover them like
 * the grid's faces (the elastic bed excepted: it rests the body on the grid).
 * The advanced model has none (0 written). dst NULL asks for the size.
 */
SEAT_API seat_status_t seat_result_copy_extra_vertices(const seat_result_t* result, double* dst,
                                                       uint64_t capacity, uint64_t* written);
SEAT_API seat_status_t seat_result_copy_extra_quads(const seat_result_t* result, uint32_t* dst,
                                                    uint64_t capacity, uint64_t* written);
SEAT_API seat_status_t seat_result_copy_extra_faces(const seat_result_t* result, seat_face_t* dst,
                                                    uint64_t capacity, uint64_t* written);

/*
 * The smooth seat (since 0.7.0; docs/subdivide.md): what a host builds. The
 * weighted fitting moves the control mesh (the grid the calls above hand
 * out, which is the template grid refined once unless
 * SEAT_GENERATE_GRID_CAGE) so that its Catmull-Clark limit surface meets
 * the body where the importance map wants support, then samples that
 * surface at the vertices of the grid refined subdivision_levels times. The
 * surface is a grid too: rows x cols quads, (rows + 1) x (cols + 1)
 * vertices, row-major, quad (r, c) the vertices (r, c), (r + 1, c),
 * (r + 1, c + 1), (r, c + 1), its normal towards the body, like the grid's.
 * Every quad is valid under either diagonal: no two triangles of any split
 * intersect (sharing a vertex or an edge included) and none folds, and the
 * surface cuts into the body nowhere past the softness, or the library
 * falls back (seat_metrics_t.surface_status says to what); on a seat with a
 * ground ring no surface vertex lies below the floor rectangle (the fitted
 * control mesh's vertices may: they are not on the seat). The metrics
 * describe this surface. With SEAT_GENERATE_NO_WEIGHTED_FITTING the surface
 * is the grid itself. Outputs are in the caller's axes and units; dst NULL
 * asks for the size.
 */
/* The surface's size in quads. */
SEAT_API seat_status_t seat_result_surface_dims(const seat_result_t* result, uint32_t* rows,
                                                uint32_t* cols);
/* Vertices: 3 doubles each. */
SEAT_API seat_status_t seat_result_copy_surface_vertices(const seat_result_t* result, double* dst,
                                                         uint64_t capacity, uint64_t* written);
/* The limit surface's unit normals at the vertices, towards the body: 3 doubles each. */
SEAT_API seat_status_t seat_result_copy_surface_normals(const seat_result_t* result, double* dst,
                                                        uint64_t capacity, uint64_t* written);
/* Quads: 4 vertex indices each. */
SEAT_API seat_status_t seat_result_copy_surface_quads(const seat_result_t* result, uint32_t* dst,
                                                      uint64_t capacity, uint64_t* written);
/* Per quad, the index of the control mesh's face (seat_result_copy_faces)
   it lies on: its kind and part are that face's. */
SEAT_API seat_status_t seat_result_copy_surface_control_faces(const seat_result_t* result,
                                                              uint32_t* dst, uint64_t capacity,
                                                              uint64_t* written);
/* Per vertex, 1 where it is locked (no free control vertex moves it: the
   floor rectangle of the ground ring), else 0. */
SEAT_API seat_status_t seat_result_copy_surface_locked(const seat_result_t* result, uint8_t* dst,
                                                       uint64_t capacity, uint64_t* written);
/* Per control-mesh vertex, 1 where the fit kept it in place (the thesis's
   vertex colours: the floor rectangle), else 0. */
SEAT_API seat_status_t seat_result_copy_locked(const seat_result_t* result, uint8_t* dst,
                                               uint64_t capacity, uint64_t* written);
/* The elastic bed's contact pressure on the surface handed back, Pa, one a
   surface vertex: shared out as seat_result_copy_seat_contact_pressure
   shares it onto the grid (below), over the surface's triangles (each quad
   split along its corner 0-2 diagonal); for colouring the smooth seat. */
SEAT_API seat_status_t seat_result_copy_surface_pressure(const seat_result_t* result, double* dst,
                                                         uint64_t capacity, uint64_t* written);

/* seat_metrics_t.validity bits: what makes a grid invalid. */
enum {
  SEAT_INVALID_SELF_INTERSECTION = 1, /* two faces intersect (since 0.7.0: on the triangles
                                         a host makes of them, either diagonal of each
                                         quad, faces that share a vertex or an edge
                                         included; exact predicates) */
  SEAT_INVALID_NON_CONVEX = 2,        /* a face is not a convex quad */
  SEAT_INVALID_SHORT_EDGE = 4         /* an edge is shorter than min_edge_length */
};

/* seat_metrics_t.structure bits: which special cases shaped the seat. */
enum {
  SEAT_STRUCTURE_STOOL = 1,       /* back rows were dropped (forward leaning) */
  SEAT_STRUCTURE_MERGED_FEET = 2, /* crossed legs: one plane for the feet row */
  SEAT_STRUCTURE_MERGED_SHINS = 4,
  SEAT_STRUCTURE_MERGED_THIGHS = 8,
  SEAT_STRUCTURE_ARMREST_LEFT = 16,
  SEAT_STRUCTURE_ARMREST_RIGHT = 32,
  SEAT_STRUCTURE_HEADREST = 64,
  /* 0.7.0: constructions beyond the thesis (docs/template.md, "Beyond the thesis") */
  SEAT_STRUCTURE_LEG_REST = 128, /* stretched-out legs on a leg rest */
  SEAT_STRUCTURE_KNEELING = 256  /* feet under the body: a pad under the shins */
};

/* seat_metrics_t.fit_step (since 0.7.0): the step of the fallback ladder
   that gave the seat (docs/template.md, "The fallback ladder"). When the
   seat the template builds is broken, each step changes the construction
   the way a designer would, on top of the steps before it, and the first
   valid seat is kept. Since 0.8.0 a seat whose control mesh keeps a
   supporting face over 1 % out of plane (control_max_support_planarity)
   counts as broken too: the ladder goes on from its step, and the first
   step whose seat is valid, within 1 %, still held by the elastic bed and
   within the rescued seats' peak pressure is kept (the seat stays as it
   was where none is). */
enum {
  SEAT_FIT_STEP_TEMPLATE = 0,     /* the template as built: no rescue */
  SEAT_FIT_STEP_NO_ARMRESTS = 1,  /* the armrests dropped */
  SEAT_FIT_STEP_MERGED_LEGS = 2,  /* each leg row one plane under both legs */
  SEAT_FIT_STEP_LEG_REST = 3,     /* stretched-out legs on a leg rest */
  SEAT_FIT_STEP_NARROW_OUTER = 4, /* outer columns no wider than the body */
  SEAT_FIT_STEP_SKELETON_ROWS = 5 /* the offending rows on the skeleton's planes */
};
/* "template", "no_armrests", "merged_legs", "leg_rest", "narrow_outer",
   "skeleton_rows"; "unknown" otherwise. Static. */
SEAT_API const char* seat_fit_step_name(int32_t step);

/* seat_metrics_t.armrest_left and armrest_right (since 0.7.0): what became
   of each side's armrest (docs/template.md, "Armrests"). */
enum {
  SEAT_ARMREST_NOT_TRIED = 0, /* SEAT_GENERATE_NO_ARMRESTS, or the step's construction has none */
  SEAT_ARMREST_ACCEPTED = 1,  /* part of the seat */
  SEAT_ARMREST_NO_LOAD = 2,   /* the forearm carries no load */
  SEAT_ARMREST_NOT_LEVEL = 3, /* the forearm's plane is more than 30 degrees from level */
  SEAT_ARMREST_TOO_SMALL = 4, /* the plane supports too few forearm vertices */
  SEAT_ARMREST_OVER_SEAT = 5, /* it lies over the seat and cannot be trimmed clear */
  SEAT_ARMREST_CUTS_BODY = 6, /* it would cut another part of the body (a thigh) */
  SEAT_ARMREST_BLOCKED = 7,   /* initial model: the body blocks its connector */
  SEAT_ARMREST_BROKE_SEAT = 8 /* accepted, but the seat with it was broken: dropped */
};
/* "not_tried", "accepted", "no_load", "not_level", "too_small", "over_seat",
   "cuts_body", "blocked", "broke_seat"; "unknown" otherwise. Static. */
SEAT_API const char* seat_armrest_reason_name(int32_t reason);

/* seat_metrics_t.optimize_status: what became of the mesh optimisation. */
enum {
  SEAT_OPTIMIZE_OFF = 0,              /* SEAT_GENERATE_NO_OPTIMIZE */
  SEAT_OPTIMIZE_APPLIED = 1,          /* the optimised grid is the result */
  SEAT_OPTIMIZE_SKIPPED_BROKEN = 2,   /* the fitted seat cut into the body or was
                                         invalid (SEAT_GENERATE_ALLOW_INVALID): not run */
  SEAT_OPTIMIZE_REJECTED_CUT = 3,     /* the optimised grid cut into the body */
  SEAT_OPTIMIZE_REJECTED_INVALID = 4, /* ... was not a valid grid */
  SEAT_OPTIMIZE_REJECTED_SHARE = 5,   /* ... lost more than one point of the
                                         supported share of body weight */
  SEAT_OPTIMIZE_SOLVER_FAILED = 6,    /* the solver found no step */
  SEAT_OPTIMIZE_REJECTED_UNHELD = 7   /* (0.7.0) the elastic bed held the body on
                                         the fitted grid, not on the optimised one */
};

/* seat_metrics_t.contact_load_share[] (since 0.7.0): the elastic bed's load
   by body part, as shares of contact_load_n. A body vertex counts to the part
   of its largest skinning weight (the independent bed check's grouping). */
enum {
  SEAT_LOAD_SEAT_PAN = 0, /* pelvis and thighs */
  SEAT_LOAD_BACK = 1,     /* spine and clavicles */
  SEAT_LOAD_FEET = 2,     /* feet and toes */
  SEAT_LOAD_SHINS = 3,
  SEAT_LOAD_ARMS = 4,  /* upper arms and forearms */
  SEAT_LOAD_OTHER = 5, /* head, neck, hands and unmapped joints */
  SEAT_LOAD_GROUP_COUNT = 6
};
/* Capacity of the per-part arrays, larger than SEAT_LOAD_GROUP_COUNT. */
#define SEAT_LOAD_GROUP_CAPACITY 8

/* seat_metrics_t.surface_status (since 0.7.0): what became of the weighted
   fitting, and so which surface the seat_result_copy_surface_* calls give. */
enum {
  SEAT_SURFACE_OFF = 0,           /* SEAT_GENERATE_NO_WEIGHTED_FITTING: the surface is the
                                     control mesh's own quads */
  SEAT_SURFACE_FITTED = 1,        /* the fitted limit surface */
  SEAT_SURFACE_REFITTED = 2,      /* the same, fitted again with more smoothing where the
                                     first fit intersected itself or cut into the body */
  SEAT_SURFACE_LIMIT = 3,         /* no fit stayed whole: the unfitted control mesh's own
                                     limit surface */
  SEAT_SURFACE_CONTROL_MESH = 4,  /* even that broke: the control mesh's own quads */
  SEAT_SURFACE_SKIPPED_BROKEN = 5 /* the control mesh cut into the body or was invalid
                                     (SEAT_GENERATE_ALLOW_INVALID): not fitted, the
                                     control mesh's own quads */
};

/*
 * Metrics of the fitted seat (docs/template.md, "Metrics"):
 *   total_support          TS (thesis 7.1.1): the importance of the body
 *                          vertices within the supporting distance of a face's
 *                          plane and inside the face, each vertex counted once.
 *   total_importance       the importance of all vertices; support_fraction =
 *                          total_support / total_importance.
 *   supported_weight_share the vertical components of the importance map's
 *                          support forces at the supported vertices over M g.
 *   supported_force_share  the support force (magnitude) at the supported
 *                          vertices over the total.
 *   penetration_m          the deepest a body vertex lies inside the seat
 *                          beyond its softness (body units: see the name; it
 *                          is in metres), and penetrating_vertices how many do.
 *   contact_*              the elastic bed (docs/metrics.md): the body
 *                          rests on the seat as on springs of the role
 *                          stiffness; load_n is the force the seat carries.
 *   contact_held           (0.7.0) 1 when the bed carried the body: its last
 *                          pass balanced the body's weight and torque without
 *                          the body sinking or turning away (0.2 m, 0.5 rad);
 *                          0 when the contact_* figures describe a body the
 *                          seat did not hold (docs/metrics.md, "Elastic bed").
 *   rows                   rows of the fitted grid kept (7, or fewer for a stool).
 * Since 0.5.0, the mesh optimisation (docs/optimize.md):
 *   optimize_status        SEAT_OPTIMIZE_*. For OFF and SKIPPED_BROKEN (the
 *                          solver did not run) every field below is 0 except
 *                          the two *_before fields, which always hold the
 *                          fitted grid's figures (equal to total_support and
 *                          supported_weight_share unless APPLIED).
 *   visual_error_*         VE = S_L + S_A (thesis 7.1.1) with the
 *                          optimisation's weights, before and after the solve
 *                          (after: of the grid handed back).
 *   total_support_before, supported_weight_share_before
 *                          TS and the share of the fitted grid.
 *   optimize_kept_share    the share of the solver's displacement kept so the
 *                          grid stays valid (1 = all of it).
 *   edge_shortfall_m, base_height_violation_m, base_lift_m
 *                          what the penalties of 5.5 left: how far the
 *                          shortest edge falls below min_edge_length, the base
 *                          above the rest's lowest point or below its
 *                          minimum, and the most a vertex was lifted after the
 *                          solve to close that; order_violations and
 *                          rectangle_deviation_m check what is built in (0).
 * Since 0.7.0 (docs/template.md):
 *   fit_step               SEAT_FIT_STEP_*: which step of the fallback ladder
 *                          gave the seat (0: the template as built).
 *   armrest_left, armrest_right
 *                          SEAT_ARMREST_*: why each side has an armrest or not.
 *   self_intersecting_triangle_pairs
 *                          the triangle pairs behind SEAT_INVALID_SELF_INTERSECTION,
 *                          over both diagonals of every quad.
 *   max_planarity, max_support_planarity
 *                          the least planar quad of the seat and of its
 *                          supporting faces (0 = planar; the supporting faces
 *                          stay within 0.01).
 * Since 0.7.0, the weighted fitting (docs/subdivide.md). The fields above
 * describe the seat handed back, which is the smooth surface
 * (seat_result_copy_surface_*): TS and the shares over its quads (each
 * with its best-fit plane), the penetration into it, the elastic bed on it
 * and its validity (the surface's: either diagonal of every quad, faces
 * sharing a vertex included; edges shorter than 1 mm). Below:
 *   surface_status         SEAT_SURFACE_*.
 *   surface_iterations, surface_refits
 *                          the fit's closest-point iterations and how often
 *                          it was run again with more smoothing where the
 *                          last one broke the surface.
 *   surface_distance_before_m, surface_distance_after_m
 *                          the importance-weighted RMS distance of the body
 *                          vertices the map loads to the control mesh's limit
 *                          surface before the fit and to the fitted surface.
 *   contact_load_share     the bed's load by body part (SEAT_LOAD_*).
 *   control_*              the same figures of the control mesh before the
 *                          weighted fitting (the optimised grid as the
 *                          metrics measured it), for the comparison; its
 *                          max_planarity and max_support_planarity are the
 *                          0.7.0 fields' last.
 * Since 0.8.0:
 *   surface_first_*        the first fit's surface as the guard measured it,
 *                          before any refit or fallback: its validity bits,
 *                          self-intersecting triangle pairs, penetrating
 *                          vertices and deepest cut past the softness (all 0
 *                          where no fit ran: OFF, SKIPPED_BROKEN, or a
 *                          solver that failed). A surface the guard refused
 *                          only for dipping below the floor rectangle has
 *                          these at 0 and surface_status REFITTED or later.
 */
typedef struct seat_metrics_s {
  uint32_t struct_size; /* sizeof(seat_metrics_t) */
  uint32_t validity;    /* SEAT_INVALID_* bits; 0 = valid */
  uint32_t structure;   /* SEAT_STRUCTURE_* bits */
  uint32_t rows;
  uint64_t supported_vertices;
  uint64_t penetrating_vertices;
  uint32_t self_intersecting_faces;
  uint32_t non_convex_faces;
  uint32_t short_edges;
  uint32_t contact_iterations;
  double total_support;
  double total_importance;
  double support_fraction;
  double supported_weight_share;
  double supported_force_share;
  double penetration_m;
  double min_edge_length_m;
  double contact_load_n;
  double contact_weight_share; /* contact_load_n's vertical part over M g */
  double contact_area_m2;
  double contact_mean_pressure_pa;
  double contact_peak_pressure_pa;
  double contact_sink_m; /* how far the body settled into the springs */
  double fit_seconds;    /* wall time of the fit, not deterministic */
  double metrics_seconds;
  /* 0.5.0 */
  uint32_t optimize_status;
  uint32_t optimize_iterations;
  double visual_error_before;
  double visual_error_after;
  double total_support_before;
  double supported_weight_share_before;
  double optimize_kept_share;
  double edge_shortfall_m;
  double base_height_violation_m;
  double base_lift_m;
  double rectangle_deviation_m;
  uint32_t order_violations;
  uint32_t reserved_0_5;   /* 0 */
  double optimize_seconds; /* wall time of the solve, not deterministic */
  /* 0.7.0 */
  uint32_t contact_held; /* 1: the elastic bed carried the body (see above) */
  uint32_t reserved_0_7; /* 0 */
  uint32_t fit_step;     /* SEAT_FIT_STEP_* */
  uint32_t armrest_left; /* SEAT_ARMREST_* */
  uint32_t armrest_right;
  uint32_t self_intersecting_triangle_pairs; /* over both splits of every quad */
  double max_planarity;                      /* the least planar quad: the distance between its
                                                diagonals over their mean length */
  double max_support_planarity;              /* ... of the SEAT_FACE_SUPPORT faces */
  /* 0.7.0: the weighted fitting */
  uint32_t surface_status;
  uint32_t surface_iterations;
  uint32_t surface_refits;
  uint32_t reserved_0_7b; /* 0 */
  double surface_distance_before_m;
  double surface_distance_after_m;
  double contact_load_share[SEAT_LOAD_GROUP_CAPACITY];
  double control_total_support;
  double control_supported_weight_share;
  double control_penetration_m;
  uint64_t control_penetrating_vertices;
  uint32_t control_validity;
  uint32_t control_self_intersecting_faces;
  double control_contact_load_n;
  double control_contact_area_m2;
  double control_contact_mean_pressure_pa;
  double control_contact_peak_pressure_pa;
  double control_contact_sink_m;
  double control_contact_load_share[SEAT_LOAD_GROUP_CAPACITY];
  double surface_seconds;               /* wall time of the weighted fitting, not deterministic */
  double control_max_planarity;         /* max_planarity of the control mesh */
  double control_max_support_planarity; /* max_support_planarity of the control mesh */
  /* 0.8.0: the first fit's surface as the guard found it, before any refit */
  uint32_t surface_first_validity;                         /* SEAT_INVALID_* bits */
  uint32_t surface_first_self_intersecting_triangle_pairs; /* over both splits of every quad */
  uint64_t surface_first_penetrating_vertices;             /* past the softness */
  double surface_first_penetration_m;                      /* the deepest cut past the softness */
} seat_metrics_t;

SEAT_API seat_status_t seat_result_metrics(const seat_result_t* result, seat_metrics_t* metrics);

/* ---- contact pressure per vertex (since 0.7.0) ----------------------------
 *
 * The elastic bed's contact pressure (the contact_* metrics; docs/metrics.md,
 * "Contact pressure per vertex"), in Pa whatever the body's units, for
 * colouring a body or a seat. dst NULL asks for the size.
 *
 * Body: one value per body vertex, what its spring pushes with where the
 * body settled, 0 where it does not touch the seat. The largest is
 * contact_peak_pressure_pa, and the sum of pressure x vertex area (a third of
 * the area of the triangles around it, in m^2) is contact_load_n.
 *
 * Seat: one value per seat vertex, the grid's (seat_result_copy_vertices)
 * then those outside it (seat_result_copy_extra_vertices). Each pressing body
 * vertex's force (pressure x area) and area are shared among the corners of
 * the seat triangle it presses on (the quads split along the v(r, c) -
 * v(r + 1, c + 1) diagonal), by the barycentric coordinates of its closest
 * point; a seat vertex's pressure is the force it received over the area it
 * received, 0 where nothing presses. So it is an area-weighted mean of the
 * body pressures around it and never above the peak. The faces outside the
 * grid get 0: the bed rests the body on the grid. With the weighted fitting
 * (since 0.7.0) the bed rests the body on the smooth surface; each contact
 * is then shared onto the control face that surface quad lies on, at its
 * closest point there.
 */
SEAT_API seat_status_t seat_result_copy_body_contact_pressure(const seat_result_t* result,
                                                              double* dst, uint64_t capacity,
                                                              uint64_t* written);
SEAT_API seat_status_t seat_result_copy_seat_contact_pressure(const seat_result_t* result,
                                                              double* dst, uint64_t capacity,
                                                              uint64_t* written);

/* ---- the printable solid (since 0.7.0) ------------------------------------
 *
 * docs/solid.md. The seat surface (the grid, each quad split as above)
 * thickened away from the body: the surface itself, its offset by the
 * thickness along the angle-weighted vertex normals, and a rim along its
 * boundary; a closed, oriented (counter-clockwise seen from outside),
 * 2-manifold triangle mesh, checked to have no two triangles that meet except
 * where they share vertices, with the exact triangle test the seat's validity
 * uses. The faces outside the grid (the initial model's armrests) are left
 * out: their connector shares an edge with the seat face that three faces
 * use, which no single 2-manifold can keep; the stats count them.
 *
 * A thickness the surface's curvature cannot take is refused with
 * SEAT_ERR_OUT_OF_RANGE and a message that names the largest that works
 * (seat_solid_max_thickness gives it as a number): an offset by t collapses
 * where the surface bends away from the body with a radius below t, measured
 * along its edges (docs/solid.md), and any thickness whose solid is not
 * sound is refused too. SEAT_ERR_INVALID_INPUT: no thickness works (a seat
 * surface that intersects itself, from SEAT_GENERATE_ALLOW_INVALID).
 */
typedef struct seat_solid seat_solid_t;

typedef struct seat_solid_params_s {
  uint32_t struct_size; /* sizeof(seat_solid_params_t) */
  uint32_t flags;       /* must be 0 */
  double thickness;     /* the body's units, > 0; 0 = 0.01 m */
  uint8_t reserved[48]; /* must be zero */
} seat_solid_params_t;

SEAT_API void seat_solid_params_init(seat_solid_params_t* params);
/* params may be NULL for the defaults. The solid does not refer to the
   result: either may be destroyed first. */
SEAT_API seat_status_t seat_solid_create(seat_context_t* ctx, const seat_result_t* result,
                                         const seat_solid_params_t* params, seat_solid_t** out);
SEAT_API void seat_solid_destroy(seat_solid_t* solid);
/* The largest thickness seat_solid_create accepts for this result, in the
   body's units (the figure its refusal names); 0 when none does. */
SEAT_API seat_status_t seat_solid_max_thickness(seat_context_t* ctx, const seat_result_t* result,
                                                double* thickness);

typedef struct seat_solid_stats_s {
  uint32_t struct_size;    /* set by the caller: sizeof(seat_solid_stats_t) */
  uint32_t faces_left_out; /* faces outside the grid not in the solid */
  uint64_t vertex_count;
  uint64_t triangle_count;
  double thickness; /* the body's units */
  double volume;    /* enclosed, units^3 */
  double bbox_min[3];
  double bbox_max[3];
} seat_solid_stats_t;

/* Fills *stats up to stats->struct_size (at least up to volume); bytes past
   the library's own struct are zeroed. */
SEAT_API seat_status_t seat_solid_stats(const seat_solid_t* solid, seat_solid_stats_t* stats);
/* 3 doubles a vertex (caller's axes and units), 3 indices a triangle; dst
   NULL asks for the size. Vertices 0 .. V-1 are the seat surface's (the
   grid's, as seat_result_copy_vertices gives them), V .. 2V-1 their offsets. */
SEAT_API seat_status_t seat_solid_copy_vertices(const seat_solid_t* solid, double* dst,
                                                uint64_t capacity, uint64_t* written);
SEAT_API seat_status_t seat_solid_copy_triangles(const seat_solid_t* solid, uint32_t* dst,
                                                 uint64_t capacity, uint64_t* written);

#ifdef __cplusplus
}
#endif

#endif /* SEAT_H */
