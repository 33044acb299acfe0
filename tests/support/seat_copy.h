/* A seat read back through seat.h's copy-outs, for the tests that look at its
   geometry: the grid, then the faces outside it (since 0.6.0), the planes and
   the metrics. Each copy-out's count is checked against the grid's size. */
#ifndef SEAT_TEST_SEAT_COPY_H
#define SEAT_TEST_SEAT_COPY_H

#include "support/expect.h"

typedef struct {
  uint32_t rows, cols;
  uint64_t grid_vertices; /* (rows + 1)(cols + 1) */
  double* vertices;       /* the grid's, then the extra ones, 3 each */
  uint32_t* quads;        /* the grid's, rows cols x 4 */
  uint32_t* extra_quads;  /* indices count on from the grid's vertices */
  seat_face_t* faces;     /* the grid's */
  seat_face_t* extra_faces;
  seat_plane_t* planes;
  uint64_t extra_vertex_count, extra_face_count, plane_count;
  seat_metrics_t m;
} seat_copy;

/* zeroed, and never malloc(0), whose result may be NULL */
static inline void* seat_copy_block(size_t size) { return calloc(size > 0 ? size : 1, 1); }

static inline seat_copy read_seat(const seat_result_t* r) {
  seat_copy c;
  memset(&c, 0, sizeof c);
  uint64_t n = 0;
  assert_int_equal(seat_result_grid_dims(r, &c.rows, &c.cols), SEAT_OK);
  c.grid_vertices = (uint64_t)(c.rows + 1) * (c.cols + 1);
  const uint64_t nq = 4ull * c.rows * c.cols;
  assert_int_equal(seat_result_copy_vertices(r, NULL, 0, &n), SEAT_OK);
  assert_int_equal(n, 3 * c.grid_vertices);
  assert_int_equal(seat_result_copy_extra_vertices(r, NULL, 0, &n), SEAT_OK);
  assert_int_equal(n % 3, 0);
  c.extra_vertex_count = n / 3;
  c.vertices = seat_copy_block(sizeof(double) * 3 * (c.grid_vertices + c.extra_vertex_count));
  assert_int_equal(seat_result_copy_vertices(r, c.vertices, 3 * c.grid_vertices, &n), SEAT_OK);
  assert_int_equal(seat_result_copy_extra_vertices(r, c.vertices + 3 * c.grid_vertices,
                                                   3 * c.extra_vertex_count, &n),
                   SEAT_OK);
  c.quads = seat_copy_block(sizeof(uint32_t) * nq);
  assert_int_equal(seat_result_copy_quads(r, c.quads, nq, &n), SEAT_OK);
  assert_int_equal(n, nq);
  c.faces = seat_copy_block(sizeof(seat_face_t) * c.rows * c.cols);
  assert_int_equal(seat_result_copy_faces(r, c.faces, (uint64_t)c.rows * c.cols, &n), SEAT_OK);
  assert_int_equal(seat_result_copy_extra_faces(r, NULL, 0, &c.extra_face_count), SEAT_OK);
  assert_int_equal(seat_result_copy_extra_quads(r, NULL, 0, &n), SEAT_OK);
  assert_int_equal(n, 4 * c.extra_face_count);
  c.extra_quads = seat_copy_block(sizeof(uint32_t) * 4 * c.extra_face_count);
  c.extra_faces = seat_copy_block(sizeof(seat_face_t) * c.extra_face_count);
  assert_int_equal(seat_result_copy_extra_quads(r, c.extra_quads, 4 * c.extra_face_count, &n),
                   SEAT_OK);
  assert_int_equal(seat_result_copy_extra_faces(r, c.extra_faces, c.extra_face_count, &n), SEAT_OK);
  assert_int_equal(seat_result_copy_planes(r, NULL, 0, &c.plane_count), SEAT_OK);
  c.planes = seat_copy_block(sizeof(seat_plane_t) * c.plane_count);
  assert_int_equal(seat_result_copy_planes(r, c.planes, c.plane_count, &n), SEAT_OK);
  c.m.struct_size = sizeof c.m;
  assert_int_equal(seat_result_metrics(r, &c.m), SEAT_OK);
  return c;
}

static inline void free_seat(seat_copy* c) {
  free(c->vertices);
  free(c->quads);
  free(c->extra_quads);
  free(c->faces);
  free(c->extra_faces);
  free(c->planes);
}

#endif
