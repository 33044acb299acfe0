// Which vertices the body covers itself (docs/importance.md, "Reach"): a
// seat can only push where it can get to. The forearm of a hand on the lap,
// the upper leg of crossed legs, the inside of an arm against the torso and
// the deep creases face another part of the body, close in front of them
// along their normal; no seat surface can lie there, so they are not support
// candidates. A refinement of the thesis's pressure model (3.5), which takes
// every vertex of a supported part that faces the support.
#pragma once

#include <cstdint>
#include <vector>

#include "body/posed_body.h"
#include "core/progress.h"

namespace seat {

// For each vertex v with ask[v] set, the smallest t in (kCoverMinDistance,
// reach] at which its ray x_v + t n_v meets a body triangle of another part
// (the strongest role of the triangle's first vertex against v's) that does
// not touch v; infinity where there is none (and for the vertices not asked).
// Exact on the triangles, so the answer does not depend on how finely a
// surface is meshed. Cost: one walk through a uniform grid of the triangles
// per asked vertex, stopping at the first cell with a hit; cells holding
// only v's own part are passed over.
std::vector<double> distance_to_body(const PosedBody& body, const std::vector<uint8_t>& ask,
                                     double reach, const Progress& progress);

// Hits nearer than this (m) are the vertex's own neighbourhood seen along a
// noisy normal, not another part.
constexpr double kCoverMinDistance = 0.005;

}  // namespace seat
