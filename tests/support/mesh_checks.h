/* Topology and geometry checks of triangle meshes read back through seat.h:
   closed, 2-manifold and consistently oriented (every directed edge once, its
   reverse once), the Euler characteristic, and self-intersections (pairs of
   triangles that share no vertex and cross, found through a uniform grid). */
#ifndef SEAT_TEST_MESH_CHECKS_H
#define SEAT_TEST_MESH_CHECKS_H

#include <stdint.h>

typedef struct mc_topology {
  int closed_and_oriented; /* every directed edge has exactly one reverse */
  uint64_t boundary_edges; /* directed edges without a reverse */
  uint64_t repeated_edges; /* directed edges used twice (non-manifold or flipped) */
  uint64_t edges;          /* undirected */
  int64_t euler;           /* V - E + F */
  uint64_t components;     /* connected pieces (through shared vertices) */
} mc_topology;

mc_topology mc_check_topology(uint64_t vertex_count, const uint32_t* triangles,
                              uint64_t triangle_count);

/* Number of crossing pairs of vertex-disjoint triangles. */
uint64_t mc_count_self_intersections(const double* positions, uint64_t vertex_count,
                                     const uint32_t* triangles, uint64_t triangle_count);

#endif
