// The solid's checks (docs/solid.md, "The checks").
#include "solid/solid_check.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "geometry/box_tree.h"
#include "geometry/exact_triangles.h"
#include "geometry/triangle_geometry.h"

namespace seat {
namespace {

using Edge = std::pair<uint32_t, uint32_t>;

// Closed, oriented and edge-manifold: every directed edge once, its reverse once.
uint64_t count_unpaired_edges(const TriangleMesh& m) {
  std::vector<Edge> edges;
  edges.reserve(3 * m.triangles.size());
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) edges.emplace_back(t[k], t[(k + 1) % 3]);
  std::sort(edges.begin(), edges.end());
  uint64_t unpaired = 0;
  for (size_t i = 0; i < edges.size(); ++i) {
    const Edge& e = edges[i];
    const bool repeated = i > 0 && edges[i - 1] == e;
    const bool reversed = std::binary_search(edges.begin(), edges.end(), Edge(e.second, e.first));
    unpaired += repeated || !reversed || e.first == e.second;
  }
  return unpaired;
}

// The link of each vertex: per incident triangle the edge opposite it, in
// the triangle's direction. A manifold vertex's links close into one cycle.
uint64_t count_pinched_vertices(const TriangleMesh& m) {
  const size_t n = m.vertices.size();
  std::vector<uint32_t> begin(n + 1, 0);
  for (const auto& t : m.triangles)
    for (uint32_t v : t)
      if (v < n) ++begin[v + 1];
  for (size_t v = 0; v < n; ++v) begin[v + 1] += begin[v];
  std::vector<Edge> link(begin[n]);
  std::vector<uint32_t> fill(begin.begin(), begin.end() - 1);
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] < n) link[fill[t[k]]++] = Edge(t[(k + 1) % 3], t[(k + 2) % 3]);
  uint64_t pinched = 0;
  std::vector<uint8_t> seen;
  for (size_t v = 0; v < n; ++v) {
    const auto first = link.begin() + begin[v], last = link.begin() + begin[v + 1];
    if (first == last) continue;
    std::sort(first, last);
    seen.assign(last - first, 0);
    // Walk from the first link edge, one step per edge, until it closes.
    size_t walked = 0;
    for (auto at = first; at != last && !seen[at - first];) {
      seen[at - first] = 1;
      ++walked;
      const uint32_t to = at->second;
      at = std::lower_bound(first, last, Edge(to, 0));
      if (at != last && at->first != to) at = last;
    }
    pinched += walked != static_cast<size_t>(last - first);
  }
  return pinched;
}

bool degenerate(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double size =
      std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return !((b - a).cross(c - a).norm() > 1e-14 * size);
}

// Whether triangles a and b meet anywhere but where they share vertices:
// the seat validity's exact test (geometry/exact_triangles.h), so the
// solid and the seat it is made of are judged alike.
bool improper_contact(const TriangleMesh& m, uint32_t a, uint32_t b) {
  IndexedTriangle ta, tb;
  for (int i = 0; i < 3; ++i) {
    ta.ids[i] = m.triangles[a][i];
    ta.p[i] = m.vertices[ta.ids[i]];
    tb.ids[i] = m.triangles[b][i];
    tb.p[i] = m.vertices[tb.ids[i]];
  }
  return triangles_meet_exact(ta, tb);
}

void count_intersections(const TriangleMesh& m, SolidDefects& out) {
  std::vector<Box3> boxes(m.triangles.size());
  for (size_t t = 0; t < boxes.size(); ++t) {
    for (uint32_t v : m.triangles[t]) boxes[t].extend(m.vertices[v]);
  }
  if (boxes.empty()) return;
  for_each_overlapping_pair(boxes, [&](uint32_t a, uint32_t b) {
    if (!improper_contact(m, a, b)) return;
    if (out.intersecting_pairs++ == 0) out.first_pair = {std::min(a, b), std::max(a, b)};
  });
}

}  // namespace

std::string SolidDefects::words() const {
  std::string out;
  auto add = [&out](uint64_t count, const char* one, const char* many, const std::string& more) {
    if (count == 0) return;
    if (!out.empty()) out += ", ";
    out += std::to_string(count) + " " + (count == 1 ? one : many) + more;
  };
  add(intersecting_pairs, "pair of triangles intersects", "pairs of triangles intersect",
      " (the first: " + std::to_string(first_pair[0]) + " and " + std::to_string(first_pair[1]) +
          ")");
  add(unpaired_edges, "edge is not shared by exactly two triangles",
      "edges are not shared by exactly two triangles", "");
  add(pinched_vertices, "vertex is pinched", "vertices are pinched", "");
  add(degenerate_triangles, "triangle has no area", "triangles have no area", "");
  return out.empty() ? "sound" : out;
}

SolidDefects check_solid(const TriangleMesh& mesh) {
  SolidDefects out;
  for (const auto& t : mesh.triangles)
    for (uint32_t v : t)
      if (v >= mesh.vertices.size()) {
        out.unpaired_edges = 3 * mesh.triangles.size();  // not a mesh: nothing else to say
        return out;
      }
  out.unpaired_edges = count_unpaired_edges(mesh);
  out.pinched_vertices = count_pinched_vertices(mesh);
  for (const auto& t : mesh.triangles)
    out.degenerate_triangles +=
        degenerate(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
  count_intersections(mesh, out);
  return out;
}

double enclosed_volume(const TriangleMesh& mesh) {
  double six = 0;
  for (const auto& t : mesh.triangles)
    six += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return six / 6;
}

}  // namespace seat
