#include "bench_info.h"

#include <algorithm>
#include <fstream>
#include <thread>

namespace seat_app {

std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      const size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  }
  return "unknown CPU";
}

unsigned cpu_cores() { return std::max(1u, std::thread::hardware_concurrency()); }

std::string build_type() {
#ifdef SEAT_APP_BUILD_TYPE
  if (*SEAT_APP_BUILD_TYPE) return SEAT_APP_BUILD_TYPE;
#endif
    // Without CMake's build type (meson), say at least whether it is optimised.
#if defined(__OPTIMIZE__) && defined(NDEBUG)
  return "optimised, NDEBUG";
#elif defined(__OPTIMIZE__)
  return "optimised, assertions on";
#else
  return "unoptimised";
#endif
}

std::string machine_line() {
  return "machine: " + cpu_model() + ", " + std::to_string(cpu_cores()) +
         " cores; build: " + build_type();
}

nlohmann::json machine_json() {
  return {{"cpu", cpu_model()}, {"cores", cpu_cores()}, {"build", build_type()}, {"threads", 1}};
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

}  // namespace seat_app
