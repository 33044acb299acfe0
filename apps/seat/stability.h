// What `seat bench-stability` measures (docs/stability.md): a body rebuilt
// through seat.h from its own arrays, moved by a small rigid motion or
// noise, its seat generated again and mapped back into the body's own frame,
// and the two seats compared: the largest vertex move, the largest metric
// change, and the decisions (rows, structure, plane methods) that flipped.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "body_io.h"
#include "seat.h"
#include "seat_run.h"

namespace seat_app {

struct Perturbation {
  enum class Kind { kTranslate, kRotate, kNoise };
  Kind kind = Kind::kTranslate;
  std::string label;  // "t1nm", "r0.1", ...
  double amount = 0;  // metres (translation, noise amplitude) or degrees (rotation)
};

// The bench's perturbations: translations of 1 nm, 1 um and 1 mm, rotations of
// 0.001 and 0.1 degrees about the pelvis, and 1 um of noise on every vertex.
std::vector<Perturbation> stability_perturbations();

// A body as arrays in metres and seat's axes, ready to be rebuilt.
struct StableBody {
  BodyArrays arrays;
  std::array<double, 3> pivot{};  // the pelvis joint's head
};

// Copies a body out (the pelvis head as the pivot of the rotations).
StableBody stable_body(const seat_body_t* body);

// The moved copy of a body, and how to take a seat vertex back.
struct MovedBody {
  BodyArrays arrays;
  double size = 0;  // the largest distance a body vertex moved (m): the perturbation's size e
  std::array<std::array<double, 3>, 3> rotation{};  // of the rigid motion (identity for noise)
  std::array<double, 3> pivot{}, translation{};
  // x_back = pivot + R^T (x - pivot - translation)
  std::array<double, 3> back(const double* x) const;
};

// The body moved by p (the identity for amount 0). The noise is seeded, so
// every run moves the same vertices by the same amounts.
MovedBody move_body(const StableBody& body, const Perturbation& p);

// Builds a body from the arrays: positions, triangles, skeleton and
// influences, the mass of the original, normals computed by seat.
seat_status_t create_body(seat_context_t* ctx, const BodyArrays& arrays, seat_body_t** out);

// One seat's comparison with the unmoved one.
struct SeatChange {
  bool compared = false;  // both seated with the same vertex count
  double move = 0;        // the largest vertex move, in the body's frame (m)
  double metric = 0;      // the largest relative change of a metric
  std::string metric_name;
  std::vector<std::string> flips;  // the decisions that differ, in words
};

SeatChange compare_seats(const SeatRun& base, const SeatRun& moved, const MovedBody& how);

}  // namespace seat_app
