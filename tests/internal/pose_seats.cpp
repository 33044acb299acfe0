#include "pose_seats.h"

#include <cstdlib>
#include <cstring>

#include "body/manikin.h"
#include "body/pose_library.h"
#include "core/error.h"
#include "importance/importance_settings.h"

namespace seat_test {

// SEAT_TEST_QUICK (CI's sanitizer runs): every fourth pose, upright first.
bool quick_run() {
  const char* quick = std::getenv("SEAT_TEST_QUICK");
  return quick != nullptr && quick[0] != '\0' && std::strcmp(quick, "0") != 0;
}

std::vector<PoseSeat> library_seats() {
  std::vector<PoseSeat> out;
  const bool quick = quick_run();
  size_t index = 0;
  for (const seat::NamedPose& pose : seat::named_poses()) {
    if (quick && index++ % 4 != 0) continue;
    PoseSeat s;
    s.pose = pose.id;
    s.name = pose.name;
    seat::ManikinInput in;
    in.pose = pose.id;
    s.body = seat::make_manikin(in);
    seat_importance_params_t ip;
    seat_importance_params_init(&ip);
    s.map = seat::compute_importance_map(s.body, seat::validate_importance_params(ip, s.body),
                                         seat::Progress());
    seat_generate_params_t gp;
    seat_generate_params_init(&gp);
    gp.flags |= SEAT_GENERATE_NO_OPTIMIZE;  // test_optimize runs the optimisation itself
    s.fit = seat::validate_generate_params(gp, s.body);
    s.metrics = seat::metrics_settings_for(s.body, s.fit);
    seat::SeatSettings settings;
    settings.fit = s.fit;
    settings.metrics = s.metrics;
    settings.subdivide.enabled = false;  // the optimisation's tests read the fitted grid
    try {
      s.seat = seat::generate_seat(s.body, &s.map, settings, seat::Progress{});
    } catch (const seat::Error& e) {
      if (e.status() == SEAT_ERR_UNSUPPORTED_POSE) continue;
      throw;
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace seat_test
