#include "test_bodies.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void* tb_alloc(size_t bytes) {
  void* p = calloc(1, bytes ? bytes : 1);
  if (!p) abort(); /* test helper only */
  return p;
}

static void set3(double* d, double x, double y, double z) {
  d[0] = x;
  d[1] = y;
  d[2] = z;
}

/* A skeleton spread over the body's box, legs towards -X, left at -Y. */
static void make_skeleton(tb_body* b) {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (uint32_t i = 0; i < b->vertex_count; ++i) {
    for (int c = 0; c < 3; ++c) {
      double v = b->positions[3 * i + c];
      if (v < lo[c]) lo[c] = v;
      if (v > hi[c]) hi[c] = v;
    }
  }
  double cx = 0.5 * (lo[0] + hi[0]), cy = 0.5 * (lo[1] + hi[1]);
  double cz = 0.5 * (lo[2] + hi[2]);
  double w = hi[1] - lo[1], d = hi[0] - lo[0], h = hi[2] - lo[2];
  static const int32_t parents[TB_JOINTS] = {-1, 0, 0, 0, 2, 3, 4, 5, 1};
  static const int32_t roles[TB_JOINTS] = {
      SEAT_ROLE_PELVIS,  SEAT_ROLE_SPINE_LOWER, SEAT_ROLE_THIGH_L,
      SEAT_ROLE_THIGH_R, SEAT_ROLE_SHIN_L,      SEAT_ROLE_SHIN_R,
      SEAT_ROLE_FOOT_L,  SEAT_ROLE_FOOT_R,      SEAT_ROLE_OTHER};
  memcpy(b->parents, parents, sizeof parents);
  memcpy(b->roles, roles, sizeof roles);
  set3(b->heads + 3 * TB_PELVIS, cx, cy, cz);
  set3(b->tails + 3 * TB_PELVIS, cx, cy, cz + 0.1 * h);
  set3(b->heads + 3 * TB_SPINE, cx, cy, cz + 0.1 * h);
  set3(b->tails + 3 * TB_SPINE, cx, cy, cz + 0.4 * h);
  for (int side = 0; side < 2; ++side) {
    double y = cy + (side ? 0.25 : -0.25) * w;
    set3(b->heads + 3 * (TB_THIGH_L + side), cx, y, cz);
    set3(b->tails + 3 * (TB_THIGH_L + side), cx - 0.4 * d, y, cz);
    set3(b->heads + 3 * (TB_SHIN_L + side), cx - 0.4 * d, y, cz);
    set3(b->tails + 3 * (TB_SHIN_L + side), cx - 0.4 * d, y, lo[2] + 0.05 * h);
    set3(b->heads + 3 * (TB_FOOT_L + side), cx - 0.4 * d, y, lo[2] + 0.05 * h);
    set3(b->tails + 3 * (TB_FOOT_L + side), cx - 0.5 * d, y, lo[2]);
  }
  set3(b->heads + 3 * TB_OTHER, cx, cy, cz + 0.4 * h);
  set3(b->tails + 3 * TB_OTHER, cx, cy, hi[2]);
  b->weights = tb_alloc(sizeof(double) * b->vertex_count * TB_JOINTS);
  for (uint32_t i = 0; i < b->vertex_count; ++i) b->weights[i * TB_JOINTS] = 1.0;
}

static seat_array_t array(const void* data, uint64_t count, int32_t type, int32_t components) {
  seat_array_t a;
  memset(&a, 0, sizeof a);
  a.data = data;
  a.count = count;
  a.scalar_type = type;
  a.components = components;
  return a;
}

void tb_update_desc(tb_body* b) {
  seat_body_desc_t keep = b->desc;
  seat_body_desc_init(&b->desc);
  b->desc.units_per_metre = keep.units_per_metre ? keep.units_per_metre : 1.0;
  b->desc.up_axis = keep.up_axis ? keep.up_axis : SEAT_AXIS_POS_Z;
  b->desc.forward_axis = keep.forward_axis ? keep.forward_axis : SEAT_AXIS_NEG_X;
  b->desc.positions = array(b->positions, b->vertex_count, SEAT_SCALAR_F64, 3);
  if (b->normals) b->desc.normals = array(b->normals, b->vertex_count, SEAT_SCALAR_F64, 3);
  b->desc.triangles = array(b->triangles, b->triangle_count, SEAT_SCALAR_U32, 3);
  b->desc.skin_weights = array(b->weights, b->vertex_count, SEAT_SCALAR_F64, TB_JOINTS);
  b->desc.joint_parents = array(b->parents, TB_JOINTS, SEAT_SCALAR_I32, 1);
  b->desc.joint_roles = array(b->roles, TB_JOINTS, SEAT_SCALAR_I32, 1);
  b->desc.joint_heads = array(b->heads, TB_JOINTS, SEAT_SCALAR_F64, 3);
  b->desc.joint_tails = array(b->tails, TB_JOINTS, SEAT_SCALAR_F64, 3);
}

static void finish(tb_body* b) {
  make_skeleton(b);
  memset(&b->desc, 0, sizeof b->desc);
  tb_update_desc(b);
}

void tb_make_box(tb_body* b, double sx, double sy, double sz) {
  static const uint32_t faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7},
                                        {0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5},
                                        {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  memset(b, 0, sizeof *b);
  b->vertex_count = 8;
  b->triangle_count = 12;
  b->positions = tb_alloc(sizeof(double) * 24);
  b->triangles = tb_alloc(sizeof(uint32_t) * 36);
  for (int i = 0; i < 8; ++i) {
    double x = ((i & 1) ^ ((i >> 1) & 1)) ? 0.5 : -0.5; /* 0,1,2,3 around */
    double y = (i & 2) ? 0.5 : -0.5;
    double z = (i & 4) ? 1.0 : 0.0;
    set3(b->positions + 3 * i, x * sx, y * sy, z * sz);
  }
  memcpy(b->triangles, faces, sizeof faces);
  finish(b);
}

/* One face of the tiled box: the grid spans corner + u * s + v * t for s, t in
   [0, 1], wound so that u x v points outward. */
static void tile_face(tb_body* b, const double corner[3], const double u[3], const double v[3],
                      int n, uint32_t* next_vertex, uint32_t** tri) {
  const uint32_t base = *next_vertex;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      double* p = b->positions + 3 * (*next_vertex)++;
      for (int c = 0; c < 3; ++c) p[c] = corner[c] + u[c] * i / n + v[c] * j / n;
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      uint32_t a = base + (uint32_t)(i * (n + 1) + j), c = a + (uint32_t)(n + 1);
      uint32_t* t = *tri;
      t[0] = a;
      t[1] = c;
      t[2] = c + 1;
      t[3] = a;
      t[4] = c + 1;
      t[5] = a + 1;
      *tri += 6;
    }
  }
}

void tb_make_tiled_box(tb_body* b, double sx, double sy, double sz, int n) {
  memset(b, 0, sizeof *b);
  b->vertex_count = (uint32_t)(6 * (n + 1) * (n + 1));
  b->triangle_count = (uint32_t)(12 * n * n);
  b->positions = tb_alloc(sizeof(double) * 3 * b->vertex_count);
  b->triangles = tb_alloc(sizeof(uint32_t) * 3 * b->triangle_count);
  const double x0 = -0.5 * sx, y0 = -0.5 * sy;
  /* corner, u, v with u x v outward: bottom, top, -X, +X, -Y, +Y */
  const double faces[6][3][3] = {
      {{x0, y0, 0}, {0, sy, 0}, {sx, 0, 0}}, {{x0, y0, sz}, {sx, 0, 0}, {0, sy, 0}},
      {{x0, y0, 0}, {0, 0, sz}, {0, sy, 0}}, {{-x0, y0, 0}, {0, sy, 0}, {0, 0, sz}},
      {{x0, y0, 0}, {sx, 0, 0}, {0, 0, sz}}, {{x0, -y0, 0}, {0, 0, sz}, {sx, 0, 0}}};
  uint32_t next = 0;
  uint32_t* tri = b->triangles;
  for (int f = 0; f < 6; ++f) tile_face(b, faces[f][0], faces[f][1], faces[f][2], n, &next, &tri);
  finish(b);
}

void tb_make_sphere(tb_body* b, double r, int stacks, int slices) {
  memset(b, 0, sizeof *b);
  const double pi = 3.14159265358979323846;
  b->vertex_count = (uint32_t)(2 + (stacks - 1) * slices);
  b->triangle_count = (uint32_t)(2 * slices * (stacks - 1));
  b->positions = tb_alloc(sizeof(double) * 3 * b->vertex_count);
  b->triangles = tb_alloc(sizeof(uint32_t) * 3 * b->triangle_count);
  set3(b->positions, 0, 0, 0);                                 /* south pole */
  set3(b->positions + 3 * (b->vertex_count - 1), 0, 0, 2 * r); /* north pole */
  for (int s = 1; s < stacks; ++s) {
    double theta = pi * s / stacks; /* from the south pole */
    for (int k = 0; k < slices; ++k) {
      double phi = 2 * pi * k / slices;
      uint32_t v = (uint32_t)(1 + (s - 1) * slices + k);
      set3(b->positions + 3 * v, r * sin(theta) * cos(phi), r * sin(theta) * sin(phi),
           r - r * cos(theta));
    }
  }
  uint32_t* t = b->triangles;
  const uint32_t north = b->vertex_count - 1;
  for (int k = 0; k < slices; ++k) {
    uint32_t k1 = (uint32_t)((k + 1) % slices);
    /* seen from outside (below), counter-clockwise */
    t[0] = 0;
    t[1] = 1 + k1;
    t[2] = 1 + (uint32_t)k;
    t += 3;
    uint32_t top = (uint32_t)(1 + (stacks - 2) * slices);
    t[0] = north;
    t[1] = top + (uint32_t)k;
    t[2] = top + k1;
    t += 3;
  }
  for (int s = 1; s < stacks - 1; ++s) {
    for (int k = 0; k < slices; ++k) {
      uint32_t k1 = (uint32_t)((k + 1) % slices);
      uint32_t a = (uint32_t)(1 + (s - 1) * slices + k), b2 = (uint32_t)(1 + (s - 1) * slices) + k1;
      uint32_t c = a + (uint32_t)slices, d = b2 + (uint32_t)slices;
      t[0] = a;
      t[1] = b2;
      t[2] = d;
      t += 3;
      t[0] = a;
      t[1] = d;
      t[2] = c;
      t += 3;
    }
  }
  finish(b);
}

void tb_axis(int32_t axis, double out[3]) {
  out[0] = out[1] = out[2] = 0;
  switch (axis) {
    case SEAT_AXIS_POS_X:
      out[0] = 1;
      break;
    case SEAT_AXIS_NEG_X:
      out[0] = -1;
      break;
    case SEAT_AXIS_POS_Y:
      out[1] = 1;
      break;
    case SEAT_AXIS_NEG_Y:
      out[1] = -1;
      break;
    case SEAT_AXIS_POS_Z:
      out[2] = 1;
      break;
    default:
      out[2] = -1;
      break;
  }
}

/* caller = x_int * (-forward) + y_int * (up x -forward) + z_int * up */
static void to_caller(const double up[3], const double fw[3], double scale, double* p) {
  double ex[3] = {-fw[0], -fw[1], -fw[2]};
  double ey[3] = {up[1] * ex[2] - up[2] * ex[1], up[2] * ex[0] - up[0] * ex[2],
                  up[0] * ex[1] - up[1] * ex[0]};
  double q[3];
  for (int c = 0; c < 3; ++c) q[c] = scale * (p[0] * ex[c] + p[1] * ey[c] + p[2] * up[c]);
  memcpy(p, q, sizeof q);
}

void tb_to_frame(tb_body* b, int32_t up_axis, int32_t forward_axis, double units) {
  double up[3], fw[3];
  tb_axis(up_axis, up);
  tb_axis(forward_axis, fw);
  for (uint32_t i = 0; i < b->vertex_count; ++i) {
    to_caller(up, fw, units, b->positions + 3 * i);
    if (b->normals) to_caller(up, fw, 1.0, b->normals + 3 * i);
  }
  for (int j = 0; j < TB_JOINTS; ++j) {
    to_caller(up, fw, units, b->heads + 3 * j);
    to_caller(up, fw, units, b->tails + 3 * j);
  }
  b->desc.up_axis = up_axis;
  b->desc.forward_axis = forward_axis;
  b->desc.units_per_metre = units;
}

void tb_flip_winding(tb_body* b) {
  for (uint32_t t = 0; t < b->triangle_count; ++t) {
    uint32_t tmp = b->triangles[3 * t + 1];
    b->triangles[3 * t + 1] = b->triangles[3 * t + 2];
    b->triangles[3 * t + 2] = tmp;
  }
}

void tb_free(tb_body* b) {
  free(b->positions);
  free(b->normals);
  free(b->triangles);
  free(b->weights);
  memset(b, 0, sizeof *b);
}
