// What `seat pressure` and `seat bench-pressure` share: the importance-map
// options, the timed computation, load sums per body part, and the pressure
// colour ramp for PLY files and pictures.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "body_io.h"
#include "seat.h"

namespace seat_app {

struct ImportanceOptions {
  bool frictionless = false, floor = false, front_support = false, through_body = false;
  double mu = 0, cone_deg = 0;  // 0: the library's default
  int edges = 0;                // 0: the library's default
  std::string roles;            // comma-separated role names, "none" or "default"
};

// Registers --frictionless, --mu, --edges, --floor, --front-support, --cone and --roles.
void add_importance_options(CLI::App* command, ImportanceOptions& o);

// The parameters the options ask for. False after printing an unknown role.
bool importance_params(const ImportanceOptions& o, seat_importance_params_t* params);

struct ImportanceDeleter {
  void operator()(seat_importance_t* map) const { seat_importance_destroy(map); }
};
using ImportanceHandle = std::unique_ptr<seat_importance_t, ImportanceDeleter>;

struct PressureResult {
  seat_importance_summary_t summary{};
  std::vector<double> pressure;  // Pa, one a vertex
  double compute_ms = 0;         // median over the repeats
};

// Computes the map `repeat` times (after one untimed warm-up run when
// repeat > 1), timing each seat_importance_compute, and keeps the last. False after printing "seat:
// NAME: STATUS: message".
bool compute_pressure(seat_context_t* ctx, const seat_body_t* body,
                      const seat_importance_params_t& params, int repeat, const std::string& name,
                      PressureResult* out);

// Vertical load (N) summed over a set of roles.
double vertical_load(const seat_importance_summary_t& s, const std::vector<int32_t>& roles);

// Named groups of roles, as the bench and the JSON report them.
struct RoleGroup {
  const char* name;
  std::vector<int32_t> roles;
};
const std::vector<RoleGroup>& body_part_groups();

// The ramp: grey for unloaded vertices (p <= 0), else viridis from dark
// purple just above 0 Pa to yellow at scale_pa (and above).
std::vector<uint8_t> pressure_colours(const std::vector<double>& pressure, double scale_pa);

// The body coloured by pressure, with the pressure (Pa) as a vertex property.
bool write_pressure_ply(const std::string& path, const BodyArrays& body,
                        const std::vector<double>& pressure, double scale_pa, std::string* error);

// Four panels: front and left (as `seat body --png`), then from behind and
// from below, where a seated body's load lies.
bool write_pressure_picture(const std::string& path, const std::string& title,
                            const BodyArrays& body, const std::vector<double>& pressure,
                            double scale_pa, std::string* error);

}  // namespace seat_app
