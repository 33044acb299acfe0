// The seat surface every exporter of `seat generate` shows (docs/viewer.md,
// "The seat surface"): read here and nowhere else; it is the weighted
// fitting's smooth Catmull-Clark surface (docs/subdivide.md).
#pragma once

#include <cstdint>
#include <vector>

#include "body_io.h"
#include "seat_run.h"

namespace seat_app {

// In seat's frame (metres, Z up, the person facing -X, left at -Y).
struct SurfaceMesh {
  std::vector<double> positions;    // V x 3
  std::vector<double> normals;      // V x 3, unit, towards the body
  std::vector<uint32_t> triangles;  // T x 3, counter-clockwise seen from the body
  std::vector<double> pressure_pa;  // V: the elastic bed's contact pressure there
};

// The weighted fitting's smooth surface (seat_result_copy_surface_*, its
// limit normals and seat_result_copy_surface_pressure) when the library
// handed one out; else (the stage off, or fallen back to the control mesh's
// own quads) the quad grid and the faces outside it, each quad drawn flat
// with its four corners of its own and the quad's normal, split as the
// library's metrics split it (v0 v1 v2, v0 v2 v3), its corners' pressure
// from seat_result_copy_seat_contact_pressure.
SurfaceMesh seat_surface(const SeatRun& run, const BodyFrame& frame);

// The control mesh a user turns into a SubD: the quads as the library hands
// them out (the grid's, then those outside it), vertices shared, in seat's
// frame.
struct ControlMesh {
  std::vector<double> positions;  // V x 3
  std::vector<uint32_t> quads;    // Q x 4, facing the body by the right-hand rule
  std::vector<int32_t> kinds;     // Q: SEAT_FACE_*
};
ControlMesh control_mesh(const SeatRun& run, const BodyFrame& frame);

}  // namespace seat_app
