// Marching tetrahedra on Kuhn's cube triangulation (Doi and Koide 1991; Bloomenthal 1994).
#include "body/marching_tetrahedra.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace seat {
namespace {

// Cube corners as (di, dj, dk) bits: corner c has offset (c & 1, c >> 1 & 1, c >> 2 & 1).
// The six tetrahedra of Kuhn's triangulation: paths from corner 0 to corner 7
// through one permutation of the three axes.
constexpr int kTetrahedra[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                                   {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

class Polygonizer {
 public:
  Polygonizer(const GridSpec& grid, const std::vector<float>& samples,
              std::vector<uint32_t>& edge_table, TriangleSoup& soup)
      : grid_(grid), samples_(samples), soup_(soup), edge_vertices_(edge_table) {
    edge_vertices_.assign(static_cast<size_t>(grid_.nx) * grid_.ny * 2 * 7, UINT32_MAX);
  }

  void run() {
    build_cases();
    for (int c = 0; c < 8; ++c) {
      corner_offset_[c] =
          (c & 1) + (c >> 1 & 1) * int64_t(grid_.nx) + (c >> 2 & 1) * int64_t(grid_.nx) * grid_.ny;
    }
    const std::vector<std::pair<int, int>> extent = inside_extents();
    const size_t layer_slots = static_cast<size_t>(grid_.nx) * grid_.ny * 7;
    for (int k = 0; k + 1 < grid_.nz; ++k) {
      // Slab k uses slices k and k + 1; slice k + 1 takes the place of k - 1,
      // whose edges no later slab can reach.
      if (k >= 1) {
        std::fill_n(
            edge_vertices_.begin() + static_cast<std::ptrdiff_t>(((k + 1) % 2) * layer_slots),
            layer_slots, UINT32_MAX);
      }
      for (int j = 0; j + 1 < grid_.ny; ++j) {
        // Only cubes next to an inside sample can hold surface: the union of
        // the inside ranges of the four sample rows the cube row touches.
        int lo = grid_.nx, hi = -1;
        for (int dk = 0; dk < 2; ++dk) {
          for (int dj = 0; dj < 2; ++dj) {
            const auto& e = extent[static_cast<size_t>(k + dk) * grid_.ny + j + dj];
            lo = std::min(lo, e.first);
            hi = std::max(hi, e.second);
          }
        }
        const int64_t row = index(0, j, k);
        for (int i = std::max(0, lo - 1); i <= std::min(hi, grid_.nx - 2); ++i) cube(row + i);
      }
    }
  }

 private:
  int64_t index(int i, int j, int k) const {
    return (static_cast<int64_t>(k) * grid_.ny + j) * grid_.nx + i;
  }
  Eigen::Vector3d position(int64_t id) const {
    const int64_t i = id % grid_.nx, j = (id / grid_.nx) % grid_.ny,
                  k = id / (grid_.nx * int64_t(grid_.ny));
    return grid_.origin + grid_.spacing * Eigen::Vector3d(double(i), double(j), double(k));
  }
  bool inside(int64_t id) const { return samples_[id] < 0.0f; }

  // For each sample row (j, k), the first and last i of an inside sample
  // (nx, -1 when there is none).
  std::vector<std::pair<int, int>> inside_extents() const {
    std::vector<std::pair<int, int>> extent(static_cast<size_t>(grid_.ny) * grid_.nz,
                                            {grid_.nx, -1});
    for (int k = 0; k < grid_.nz; ++k) {
      for (int j = 0; j < grid_.ny; ++j) {
        const int64_t row = index(0, j, k);
        auto& e = extent[static_cast<size_t>(k) * grid_.ny + j];
        for (int i = 0; i < grid_.nx; ++i) {
          if (inside(row + i)) {
            e.first = std::min(e.first, i);
            e.second = i;
          }
        }
      }
    }
    return extent;
  }

  // Most cubes lie wholly outside (or inside): one pass over the corner signs
  // skips them before any tetrahedron is looked at.
  void cube(int64_t base) {
    int inside_count = 0;
    for (int c = 0; c < 8; ++c) inside_count += inside(base + corner_offset_[c]);
    if (inside_count == 0 || inside_count == 8) return;
    for (int t = 0; t < 6; ++t) tetrahedron(base, t);
  }

  // Every edge of Kuhn's tetrahedra joins a sample to one that is 0 or 1
  // step further along each axis: its lower sample and that step pattern
  // (one of seven) name it, so shared edge vertices live in a flat table.
  int edge_type(int64_t a, int64_t b) const {
    const int64_t d = b - a;
    const int64_t layer = int64_t(grid_.nx) * grid_.ny;
    const int dz = d >= layer / 2 ? 1 : 0;
    const int64_t rest = d - dz * layer;
    const int dy = rest >= grid_.nx / 2 ? 1 : 0;
    const int dx = static_cast<int>(rest - dy * grid_.nx);
    return (dx | dy << 1 | dz << 2) - 1;  // 0..6
  }

  // The surface vertex on the edge between samples a and b (one inside).
  uint32_t edge_vertex(int64_t a, int64_t b) {
    if (a > b) std::swap(a, b);
    // The table holds two slices of samples: an edge's lower sample lies in
    // the current slice or the next one, and a slice is cleared before reuse.
    const int64_t layer = int64_t(grid_.nx) * grid_.ny;
    const int64_t slot_sample = (a / layer % 2) * layer + a % layer;
    uint32_t& slot = edge_vertices_[static_cast<size_t>(slot_sample) * 7 + edge_type(a, b)];
    if (slot != UINT32_MAX) return slot;
    const double fa = samples_[a], fb = samples_[b];
    // Keep vertices off the samples so no triangle collapses to a point.
    const double t = std::min(0.98, std::max(0.02, fa / (fa - fb)));
    slot = static_cast<uint32_t>(soup_.vertices.size());
    soup_.vertices.push_back(position(a) + t * (position(b) - position(a)));
    return slot;
  }

  void emit(uint32_t p, uint32_t q, uint32_t r, const Eigen::Vector3d& outward) {
    const Eigen::Vector3d& a = soup_.vertices[p];
    const Eigen::Vector3d n = (soup_.vertices[q] - a).cross(soup_.vertices[r] - a);
    if (n.dot(outward) < 0) std::swap(q, r);
    soup_.triangles.push_back({p, q, r});
  }

  // The triangles of one tetrahedron, looked up by which of its corners are
  // inside: each vertex is an edge (inside corner, outside corner), and the
  // outward direction (from the inside corners' centre to the outside ones',
  // in cube units) depends only on the case, so it is tabulated too.
  struct TetCase {
    int triangles = 0;
    int edge[6][2];  // up to two triangles, three edges each (local corners)
    Eigen::Vector3d outward = Eigen::Vector3d::Zero();
  };

  static Eigen::Vector3d corner_position(int c) {
    return Eigen::Vector3d(c & 1, c >> 1 & 1, c >> 2 & 1);
  }

  static TetCase make_case(const int (&corners)[4], int mask) {
    TetCase tc;
    int in[4], out[4], n_in = 0, n_out = 0;
    for (int c = 0; c < 4; ++c) (mask >> c & 1 ? in[n_in++] : out[n_out++]) = c;
    if (n_in == 0 || n_out == 0) return tc;
    Eigen::Vector3d centre_in = Eigen::Vector3d::Zero(), centre_out = Eigen::Vector3d::Zero();
    for (int c = 0; c < n_in; ++c) centre_in += corner_position(corners[in[c]]) / n_in;
    for (int c = 0; c < n_out; ++c) centre_out += corner_position(corners[out[c]]) / n_out;
    tc.outward = centre_out - centre_in;
    auto set = [&](int k, int a, int b) { tc.edge[k][0] = a, tc.edge[k][1] = b; };
    if (n_in == 1 || n_out == 1) {  // one corner separated from three: one triangle
      const int lone = n_in == 1 ? in[0] : out[0];
      const int* others = n_in == 1 ? out : in;
      for (int k = 0; k < 3; ++k) set(k, lone, others[k]);
      tc.triangles = 1;
    } else {  // two and two: a quad (a, b, c, d) split into two triangles
      set(0, in[0], out[0]), set(1, in[0], out[1]), set(2, in[1], out[1]);
      set(3, in[0], out[0]), set(4, in[1], out[1]), set(5, in[1], out[0]);
      tc.triangles = 2;
    }
    return tc;
  }

  void build_cases() {
    for (int t = 0; t < 6; ++t) {
      for (int mask = 0; mask < 16; ++mask) cases_[t][mask] = make_case(kTetrahedra[t], mask);
    }
  }

  void tetrahedron(int64_t base, int t) {
    const int(&corners)[4] = kTetrahedra[t];
    int64_t v[4];
    int mask = 0;
    for (int c = 0; c < 4; ++c) {
      v[c] = base + corner_offset_[corners[c]];
      mask |= inside(v[c]) << c;
    }
    const TetCase& tc = cases_[t][mask];
    for (int k = 0; k < 3 * tc.triangles; k += 3) {
      uint32_t ids[3];
      for (int e = 0; e < 3; ++e) ids[e] = edge_vertex(v[tc.edge[k + e][0]], v[tc.edge[k + e][1]]);
      emit(ids[0], ids[1], ids[2], tc.outward);
    }
  }

  const GridSpec& grid_;
  const std::vector<float>& samples_;
  TriangleSoup& soup_;
  int64_t corner_offset_[8];
  TetCase cases_[6][16];
  std::vector<uint32_t>& edge_vertices_;
};

}  // namespace

void marching_tetrahedra(const GridSpec& grid, const std::vector<float>& samples,
                         std::vector<uint32_t>& edge_table, TriangleSoup& soup) {
  soup.vertices.clear();
  soup.triangles.clear();
  Polygonizer(grid, samples, edge_table, soup).run();
}

}  // namespace seat
