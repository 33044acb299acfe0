/* Analytic test bodies built in code (box, UV sphere) with a minimal skeleton
   that has every required role, dense skinning weights, and a seat_body_desc_t
   that points into them. Coordinates are built in the library's internal
   frame (metres, Z up, facing -X, left at -Y) and can be re-expressed in any
   caller frame with tb_to_frame(). Only seat.h is used. */
#ifndef SEAT_TEST_BODIES_H
#define SEAT_TEST_BODIES_H

#include <stdint.h>

#include "seat.h"

enum {
  TB_PELVIS = 0,
  TB_SPINE,
  TB_THIGH_L,
  TB_THIGH_R,
  TB_SHIN_L,
  TB_SHIN_R,
  TB_FOOT_L,
  TB_FOOT_R,
  TB_OTHER,
  TB_JOINTS
};

typedef struct tb_body {
  double* positions; /* V x 3 */
  double* normals;   /* V x 3, or NULL */
  uint32_t vertex_count;
  uint32_t* triangles; /* T x 3 */
  uint32_t triangle_count;
  double* weights; /* V x TB_JOINTS, dense */
  int32_t parents[TB_JOINTS];
  int32_t roles[TB_JOINTS];
  double heads[TB_JOINTS * 3];
  double tails[TB_JOINTS * 3];
  seat_body_desc_t desc;
} tb_body;

/* Axis-aligned box centred at (0, 0, sz / 2): sx along X, sy along Y, sz up. */
void tb_make_box(tb_body* b, double sx, double sy, double sz);
/* The same box with each face tiled by an n x n grid of its own vertices (no
   vertex shared between faces), so every vertex has its face's exact normal
   and area: the body for uniform-pressure checks. */
void tb_make_tiled_box(tb_body* b, double sx, double sy, double sz, int n);
/* UV sphere of radius r centred at (0, 0, r). */
void tb_make_sphere(tb_body* b, double r, int stacks, int slices);
/* Re-points desc at the arrays (after arrays were replaced or resized). */
void tb_update_desc(tb_body* b);
/* Re-expresses every position, normal and joint in a caller frame with the
   given up/forward axes and units, and sets the desc fields to match. */
void tb_to_frame(tb_body* b, int32_t up_axis, int32_t forward_axis, double units_per_metre);
/* Reverses the winding of every triangle. */
void tb_flip_winding(tb_body* b);
void tb_free(tb_body* b);

/* The caller-frame unit vector of a SEAT_AXIS_* value. */
void tb_axis(int32_t axis, double out[3]);

#endif
