/* libFuzzer harness for the command-line tool's BVH reader (apps/seat/bvh.cpp):
   the input is a BVH file. Whatever the bytes, reading it, assigning roles
   from the built-in tables and posing its first frames either succeeds with
   finite joints or throws std::runtime_error with a message: never another
   exception, a crash, a hang or undefined behaviour. */
#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

#include "../apps/seat/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    seat_app::BvhClip clip = seat_app::read_bvh(in, "fuzz.bvh");
    seat_app::assign_roles(clip, "auto", "");
    const double metres_per_unit = seat_app::guess_metres_per_unit(clip);
    for (int frame = 0; frame < std::min(clip.frame_count, 2); ++frame) {
      for (const seat_app::PosedJoint& j :
           seat_app::pose_frame(clip, frame, metres_per_unit, nullptr)) {
        if (!j.head.allFinite() || !j.tail.allFinite()) abort();
      }
    }
  } catch (const std::runtime_error& e) {
    if (e.what()[0] == '\0') abort();
  }
  return 0;
}
