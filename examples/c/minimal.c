/* The minimal host program: build a small body in code (a 0.45 x 0.40 x 1.30 m
   block standing for a seated person, with an eight-joint skeleton), hand it
   to seat through the C ABI, and print its statistics. C99, seat.h only. */
#include <stdio.h>
#include <string.h>

#include "seat.h"

static const double positions[8][3] = {
    {-0.225, -0.20, 0.00}, {0.225, -0.20, 0.00}, {0.225, 0.20, 0.00}, {-0.225, 0.20, 0.00},
    {-0.225, -0.20, 1.30}, {0.225, -0.20, 1.30}, {0.225, 0.20, 1.30}, {-0.225, 0.20, 1.30}};
static const uint32_t triangles[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7},
                                          {0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5},
                                          {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};

enum { JOINTS = 8 };
static const int32_t parents[JOINTS] = {-1, 0, 0, 0, 2, 3, 4, 5};
static const int32_t roles[JOINTS] = {SEAT_ROLE_PELVIS,  SEAT_ROLE_SPINE_LOWER, SEAT_ROLE_THIGH_L,
                                      SEAT_ROLE_THIGH_R, SEAT_ROLE_SHIN_L,      SEAT_ROLE_SHIN_R,
                                      SEAT_ROLE_FOOT_L,  SEAT_ROLE_FOOT_R};
/* The person faces -X; the left side is -Y. */
static const double heads[JOINTS][3] = {{0, 0, 0.55},        {0, 0, 0.65},       {0, -0.09, 0.55},
                                        {0, 0.09, 0.55},     {-0.2, -0.09, 0.5}, {-0.2, 0.09, 0.5},
                                        {-0.2, -0.09, 0.08}, {-0.2, 0.09, 0.08}};
static const double tails[JOINTS][3] = {
    {0, 0, 0.65},        {0, 0, 1.1},        {-0.2, -0.09, 0.5},  {-0.2, 0.09, 0.5},
    {-0.2, -0.09, 0.08}, {-0.2, 0.09, 0.08}, {-0.22, -0.09, 0.0}, {-0.22, 0.09, 0.0}};

static seat_array_t view(const void* data, uint64_t count, int32_t type, int32_t n) {
  seat_array_t a;
  memset(&a, 0, sizeof a);
  a.data = data;
  a.count = count;
  a.scalar_type = type;
  a.components = n;
  return a;
}

int main(void) {
  /* One influence a vertex: the pelvis carries the whole block. */
  float weights[8] = {1, 1, 1, 1, 1, 1, 1, 1};
  int32_t weight_joints[8] = {0, 0, 0, 0, 0, 0, 0, 0};

  seat_context_t* ctx = NULL;
  if (seat_context_create(NULL, &ctx) != SEAT_OK) return 1;

  seat_body_desc_t desc;
  seat_body_desc_init(&desc);
  desc.positions = view(positions, 8, SEAT_SCALAR_F64, 3);
  desc.triangles = view(triangles, 12, SEAT_SCALAR_U32, 3);
  desc.skin_weights = view(weights, 8, SEAT_SCALAR_F32, 1);
  desc.skin_joints = view(weight_joints, 8, SEAT_SCALAR_I32, 1);
  desc.joint_parents = view(parents, JOINTS, SEAT_SCALAR_I32, 1);
  desc.joint_roles = view(roles, JOINTS, SEAT_SCALAR_I32, 1);
  desc.joint_heads = view(heads, JOINTS, SEAT_SCALAR_F64, 3);
  desc.joint_tails = view(tails, JOINTS, SEAT_SCALAR_F64, 3);
  desc.mass_kg = 75.0; /* 0 would mean volume x 1010 kg/m^3 */

  seat_body_t* body = NULL;
  seat_status_t status = seat_body_create(ctx, &desc, &body);
  if (status != SEAT_OK) {
    fprintf(stderr, "seat_body_create: %s: %s\n", seat_status_string(status),
            seat_context_last_error(ctx));
    seat_context_destroy(ctx);
    return 1;
  }

  seat_body_stats_t s;
  memset(&s, 0, sizeof s);
  s.struct_size = sizeof s;
  seat_body_stats(body, &s);
  printf("seat %s\n", seat_version_string());
  printf("vertices        %llu\n", (unsigned long long)s.vertex_count);
  printf("triangles       %llu (%llu degenerate)\n", (unsigned long long)s.triangle_count,
         (unsigned long long)s.degenerate_triangle_count);
  printf("joints          %u\n", s.joint_count);
  printf("height          %.4f m\n", s.height);
  printf("surface area    %.4f m^2\n", s.surface_area);
  printf("volume          %.5f m^3\n", s.volume);
  printf("mass            %.2f kg\n", s.mass_kg);
  printf("centre of mass  (%.4f, %.4f, %.4f) m\n", s.centre_of_mass[0], s.centre_of_mass[1],
         s.centre_of_mass[2]);
  printf("pelvis vertices %llu\n", (unsigned long long)s.role_vertex_count[SEAT_ROLE_PELVIS]);

  seat_body_destroy(body);
  seat_context_destroy(ctx);
  return 0;
}
