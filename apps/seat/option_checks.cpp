#include "option_checks.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace seat_app {
namespace {

std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

CLI::Validator finite_number(double lo, double hi, bool above_lo) {
  const std::string range = (above_lo ? "(" : "[") + number_text(lo) + ", " + number_text(hi) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end == text.c_str() || *end != '\0') return text + " is not a number";
        if (!std::isfinite(v)) return text + " is not a finite number";
        if (v < lo || v > hi || (above_lo && v == lo)) return text + " is outside " + range;
        return std::string();
      },
      "NUMBER in " + range);
}

CLI::Validator whole_number(uint64_t lo, uint64_t hi) {
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
          return text + " is not a whole number " + range;
        errno = 0;
        const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
        if (errno == ERANGE || v < lo || v > hi) return text + " is outside " + range;
        return std::string();
      },
      "INTEGER in " + range);
}

}  // namespace seat_app
