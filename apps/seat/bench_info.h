// What the benchmark commands print about the run itself: the machine, the
// build, and the median of repeated timings.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace seat_app {

// /proc/cpuinfo's first "model name"; "unknown CPU" without one.
std::string cpu_model();

// The logical cores this process may run on.
unsigned cpu_cores();

// CMake's build type, or (meson) whether the build is optimised.
std::string build_type();

// "machine: CPU, N cores; build: TYPE" (one thread), the bench tables' second line.
std::string machine_line();

// {"cpu", "cores", "build", "threads": 1}, the bench commands' "machine" in JSON.
nlohmann::json machine_json();

// The middle value (the upper one of an even count); 0 for none.
double median(std::vector<double> values);

}  // namespace seat_app
