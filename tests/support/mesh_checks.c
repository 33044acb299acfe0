#include "mesh_checks.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int compare_u64(const void* a, const void* b) {
  uint64_t x = *(const uint64_t*)a, y = *(const uint64_t*)b;
  return x < y ? -1 : x > y;
}

static int contains(const uint64_t* sorted, uint64_t n, uint64_t key) {
  uint64_t lo = 0, hi = n;
  while (lo < hi) {
    uint64_t mid = lo + (hi - lo) / 2;
    if (sorted[mid] < key)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo < n && sorted[lo] == key;
}

static uint32_t find_root(uint32_t* parent, uint32_t v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

static uint64_t count_components(uint64_t vertex_count, const uint32_t* t,
                                 uint64_t triangle_count) {
  uint32_t* parent = malloc(sizeof(uint32_t) * (vertex_count ? vertex_count : 1));
  for (uint64_t v = 0; v < vertex_count; ++v) parent[v] = (uint32_t)v;
  for (uint64_t i = 0; i < 3 * triangle_count; i += 3) {
    for (int c = 1; c < 3; ++c) parent[find_root(parent, t[i + c])] = find_root(parent, t[i]);
  }
  uint64_t roots = 0;
  for (uint64_t v = 0; v < vertex_count; ++v) roots += find_root(parent, (uint32_t)v) == v;
  free(parent);
  return roots;
}

mc_topology mc_check_topology(uint64_t vertex_count, const uint32_t* t, uint64_t triangle_count) {
  mc_topology r;
  memset(&r, 0, sizeof r);
  uint64_t n = 3 * triangle_count;
  uint64_t* e = malloc(sizeof(uint64_t) * (n ? n : 1));
  for (uint64_t i = 0; i < triangle_count; ++i) {
    for (int c = 0; c < 3; ++c) {
      uint64_t a = t[3 * i + c], b = t[3 * i + (c + 1) % 3];
      e[3 * i + c] = a << 32 | b;
    }
  }
  qsort(e, n, sizeof *e, compare_u64);
  for (uint64_t i = 0; i < n; ++i) {
    if (i + 1 < n && e[i + 1] == e[i]) ++r.repeated_edges;
    uint64_t reverse = (e[i] & 0xFFFFFFFFu) << 32 | e[i] >> 32;
    if (!contains(e, n, reverse)) ++r.boundary_edges;
  }
  r.closed_and_oriented = r.boundary_edges == 0 && r.repeated_edges == 0;
  r.edges = n / 2;
  r.euler = (int64_t)vertex_count - (int64_t)r.edges + (int64_t)triangle_count;
  r.components = count_components(vertex_count, t, triangle_count);
  free(e);
  return r;
}

/* ---- self-intersections */

typedef struct {
  double v[3];
} vec3;

static vec3 sub(vec3 a, vec3 b) {
  vec3 r = {{a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2]}};
  return r;
}
static vec3 cross(vec3 a, vec3 b) {
  vec3 r = {{a.v[1] * b.v[2] - a.v[2] * b.v[1], a.v[2] * b.v[0] - a.v[0] * b.v[2],
             a.v[0] * b.v[1] - a.v[1] * b.v[0]}};
  return r;
}
static double dot(vec3 a, vec3 b) { return a.v[0] * b.v[0] + a.v[1] * b.v[1] + a.v[2] * b.v[2]; }

static vec3 point(const double* p, uint32_t i) {
  vec3 r = {{p[3 * i], p[3 * i + 1], p[3 * i + 2]}};
  return r;
}

/* Does segment pq cross triangle abc (Moller-Trumbore, strictly inside)? */
static int segment_hits(vec3 p, vec3 q, vec3 a, vec3 b, vec3 c) {
  vec3 d = sub(q, p), e1 = sub(b, a), e2 = sub(c, a);
  vec3 h = cross(d, e2);
  double det = dot(e1, h);
  if (fabs(det) < 1e-20) return 0;
  double inv = 1.0 / det;
  vec3 s = sub(p, a);
  double u = dot(s, h) * inv;
  if (u <= 0 || u >= 1) return 0;
  vec3 qq = cross(s, e1);
  double v = dot(d, qq) * inv;
  if (v <= 0 || u + v >= 1) return 0;
  double t = dot(e2, qq) * inv;
  return t > 0 && t < 1;
}

static int triangles_cross(const double* pos, const uint32_t* s, const uint32_t* o) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      if (s[i] == o[j]) return 0; /* neighbours */
  }
  vec3 a = point(pos, s[0]), b = point(pos, s[1]), c = point(pos, s[2]);
  vec3 x = point(pos, o[0]), y = point(pos, o[1]), z = point(pos, o[2]);
  return segment_hits(a, b, x, y, z) || segment_hits(b, c, x, y, z) ||
         segment_hits(c, a, x, y, z) || segment_hits(x, y, a, b, c) ||
         segment_hits(y, z, a, b, c) || segment_hits(z, x, a, b, c);
}

typedef struct {
  double lo[3], hi[3];
} box;

static box triangle_box(const double* pos, const uint32_t* t) {
  box b;
  for (int c = 0; c < 3; ++c) {
    b.lo[c] = b.hi[c] = pos[3 * t[0] + c];
    for (int k = 1; k < 3; ++k) {
      double v = pos[3 * t[k] + c];
      if (v < b.lo[c]) b.lo[c] = v;
      if (v > b.hi[c]) b.hi[c] = v;
    }
  }
  return b;
}

typedef struct {
  box all;
  double cell;
  int dims[3];
} grid;

/* Cell index range of a box along each axis. */
static void cell_range(const grid* g, const box* b, int range[6]) {
  for (int c = 0; c < 3; ++c) {
    range[c] = (int)((b->lo[c] - g->all.lo[c]) / g->cell);
    range[3 + c] = (int)((b->hi[c] - g->all.lo[c]) / g->cell);
  }
}

/* Calls visit(k) for every cell k the box touches. */
#define FOR_CELLS(g, range, k)                                                               \
  for (int z_ = (range)[2]; z_ <= (range)[5]; ++z_)                                          \
    for (int y_ = (range)[1]; y_ <= (range)[4]; ++y_)                                        \
      for (int x_ = (range)[0]; x_ <= (range)[3]; ++x_)                                      \
        for (uint64_t k = ((uint64_t)z_ * (g)->dims[1] + y_) * (g)->dims[0] + x_, once_ = 1; \
             once_; once_ = 0)

/* A pair is tested only in the cell that holds the low corner of the overlap
   of its boxes, so each pair is tested once. */
static int owns_pair(const grid* g, const box* p, const box* q, uint64_t k) {
  uint64_t cell[3] = {k % g->dims[0], (k / g->dims[0]) % g->dims[1],
                      k / ((uint64_t)g->dims[0] * g->dims[1])};
  for (int c = 0; c < 3; ++c) {
    double lo = fmax(p->lo[c], q->lo[c]), hi = fmin(p->hi[c], q->hi[c]);
    if (lo > hi || (uint64_t)(int)((lo - g->all.lo[c]) / g->cell) != cell[c]) return 0;
  }
  return 1;
}

uint64_t mc_count_self_intersections(const double* pos, uint64_t vertex_count, const uint32_t* t,
                                     uint64_t triangle_count) {
  (void)vertex_count;
  if (triangle_count == 0) return 0;
  grid g;
  g.all = triangle_box(pos, t);
  double extent = 0;
  box* boxes = malloc(sizeof(box) * triangle_count);
  for (uint64_t i = 0; i < triangle_count; ++i) {
    boxes[i] = triangle_box(pos, t + 3 * i);
    for (int c = 0; c < 3; ++c) {
      g.all.lo[c] = fmin(g.all.lo[c], boxes[i].lo[c]);
      g.all.hi[c] = fmax(g.all.hi[c], boxes[i].hi[c]);
      extent += boxes[i].hi[c] - boxes[i].lo[c];
    }
  }
  g.cell = 2.0 * extent / (3.0 * (double)triangle_count) + 1e-12;
  for (int c = 0; c < 3; ++c) g.dims[c] = (int)((g.all.hi[c] - g.all.lo[c]) / g.cell) + 1;
  const uint64_t cells = (uint64_t)g.dims[0] * g.dims[1] * g.dims[2];
  /* bucket the triangles by cell (a counting sort) */
  uint64_t* start = calloc(cells + 1, sizeof(uint64_t));
  int range[6];
  for (uint64_t i = 0; i < triangle_count; ++i) {
    cell_range(&g, &boxes[i], range);
    FOR_CELLS(&g, range, k)++ start[k + 1];
  }
  for (uint64_t k = 0; k < cells; ++k) start[k + 1] += start[k];
  uint64_t* entries = malloc(sizeof(uint64_t) * (start[cells] ? start[cells] : 1));
  uint64_t* filled = calloc(cells, sizeof(uint64_t));
  for (uint64_t i = 0; i < triangle_count; ++i) {
    cell_range(&g, &boxes[i], range);
    FOR_CELLS(&g, range, k) entries[start[k] + filled[k]++] = i;
  }
  uint64_t crossings = 0;
  for (uint64_t k = 0; k < cells; ++k) {
    for (uint64_t a = start[k]; a < start[k + 1]; ++a) {
      for (uint64_t b = a + 1; b < start[k + 1]; ++b) {
        uint64_t i = entries[a], j = entries[b];
        if (owns_pair(&g, &boxes[i], &boxes[j], k) && triangles_cross(pos, t + 3 * i, t + 3 * j)) {
          ++crossings;
        }
      }
    }
  }
  free(filled);
  free(entries);
  free(start);
  free(boxes);
  return crossings;
}
