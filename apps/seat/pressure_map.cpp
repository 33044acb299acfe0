#include "pressure_map.h"
#include "option_checks.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "body_source.h"
#include "colour_scale.h"
#include "four_views.h"
#include "render_png.h"

namespace seat_app {
namespace {

// Role bits from "pelvis,thigh_l,..."; 0 after printing an unknown name.
uint32_t role_mask_from_text(const std::string& text) {
  if (text == "none") return SEAT_ROLES_NONE;
  if (text == "default") return SEAT_IMPORTANCE_DEFAULT_ROLES;
  uint32_t mask = 0;
  std::stringstream list(text);
  std::string name;
  while (std::getline(list, name, ',')) {
    int32_t role = 0;
    while (seat_role_name(role) && name != seat_role_name(role)) ++role;
    if (!seat_role_name(role)) {
      std::fprintf(
          stderr,
          "seat: unknown role \"%s\" in --roles (roles: pelvis, thigh_l, ...; none; default)\n",
          name.c_str());
      return 0;
    }
    mask |= SEAT_ROLE_BIT(role);
  }
  if (mask == 0) std::fprintf(stderr, "seat: --roles names no role (use none for no role)\n");
  return mask;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Mid grey: unlike any colour of the ramp, so "no load" reads as such.
constexpr uint8_t kUnloadedGrey = 150;

std::string ramp_description(double scale_pa) {
  char text[200];
  std::snprintf(text, sizeof text,
                "colour = support pressure, viridis ramp linear from 0 Pa (dark purple) to %.6g Pa "
                "(yellow, and above); grey = unloaded; property pressure in Pa",
                scale_pa);
  return text;
}

}  // namespace

void add_importance_options(CLI::App* c, ImportanceOptions& o) {
  c->add_flag("--frictionless", o.frictionless, "normal forces only (no Coulomb friction)");
  c->add_option("--mu", o.mu, "friction coefficient (0-2], default 0.5")
      ->check(finite_number(0, 2, true));
  c->add_option("--edges", o.edges, "edges of the friction pyramid (3-64), default 8")
      ->check(whole_number(3, 64));
  c->add_flag("--floor", o.floor, "the feet stand on a floor, which carries them straight up");
  c->add_flag("--front-support", o.front_support,
              "let the support push from in front too (chest, shins, knees)");
  c->add_flag("--through-body", o.through_body,
              "support vertices the body covers itself too (a hand on the lap)");
  c->add_option("--cone", o.cone_deg, "support cone in degrees from up (0-180], default 100")
      ->check(finite_number(0, 180, true));
  c->add_option("--roles", o.roles,
                "roles that may be supported: comma-separated role names, none, or default");
}

bool importance_params(const ImportanceOptions& o, seat_importance_params_t* p) {
  seat_importance_params_init(p);
  if (o.frictionless) p->flags |= SEAT_IMPORTANCE_FRICTIONLESS;
  if (o.floor) p->flags |= SEAT_IMPORTANCE_FLOOR;
  if (o.front_support) p->flags |= SEAT_IMPORTANCE_FRONT_SUPPORT;
  if (o.through_body) p->flags |= SEAT_IMPORTANCE_THROUGH_BODY;
  if (o.mu > 0) p->friction_mu = o.mu;
  if (o.edges > 0) p->friction_edges = static_cast<uint32_t>(o.edges);
  if (o.cone_deg > 0) p->support_cone_deg = o.cone_deg;
  if (!o.roles.empty()) {
    p->supported_roles = role_mask_from_text(o.roles);
    if (p->supported_roles == 0) return false;
  }
  return true;
}

bool compute_pressure(seat_context_t* ctx, const seat_body_t* body,
                      const seat_importance_params_t& params, int repeat, const std::string& name,
                      PressureResult* out) {
  std::vector<double> times;
  ImportanceHandle map;
  // With repeats, one untimed run first: a host calling on every slider move
  // runs warm, and the first call of a process pays its first-touch faults.
  const int runs = repeat > 1 ? repeat + 1 : 1;
  for (int r = 0; r < runs; ++r) {
    seat_importance_t* raw = nullptr;
    const auto t0 = std::chrono::steady_clock::now();
    const seat_status_t status = seat_importance_compute(ctx, body, &params, &raw);
    const auto t1 = std::chrono::steady_clock::now();
    if (!check(status, ctx, name)) return false;
    map.reset(raw);
    if (runs == 1 || r > 0)
      times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  out->compute_ms = median(times);
  out->summary.struct_size = sizeof out->summary;
  if (!check(seat_importance_summary(map.get(), &out->summary), ctx, name)) return false;
  uint64_t n = 0;
  seat_importance_copy_pressure(map.get(), nullptr, 0, &n);
  out->pressure.resize(n);
  return check(seat_importance_copy_pressure(map.get(), out->pressure.data(), n, &n), ctx, name);
}

double vertical_load(const seat_importance_summary_t& s, const std::vector<int32_t>& roles) {
  double sum = 0;
  for (int32_t role : roles) sum += s.vertical_load_per_role_n[role];
  return sum;
}

const std::vector<RoleGroup>& body_part_groups() {
  static const std::vector<RoleGroup> groups = {
      {"pelvis", {SEAT_ROLE_PELVIS}},
      {"thighs", {SEAT_ROLE_THIGH_L, SEAT_ROLE_THIGH_R}},
      {"shins", {SEAT_ROLE_SHIN_L, SEAT_ROLE_SHIN_R}},
      {"feet", {SEAT_ROLE_FOOT_L, SEAT_ROLE_FOOT_R, SEAT_ROLE_TOES_L, SEAT_ROLE_TOES_R}},
      {"back", {SEAT_ROLE_SPINE_LOWER, SEAT_ROLE_SPINE_MIDDLE, SEAT_ROLE_SPINE_UPPER}},
      {"arms",
       {SEAT_ROLE_CLAVICLE_L, SEAT_ROLE_CLAVICLE_R, SEAT_ROLE_UPPER_ARM_L, SEAT_ROLE_UPPER_ARM_R,
        SEAT_ROLE_FOREARM_L, SEAT_ROLE_FOREARM_R}},
  };
  return groups;
}

std::vector<uint8_t> pressure_colours(const std::vector<double>& pressure, double scale_pa) {
  std::vector<uint8_t> rgb(3 * pressure.size(), kUnloadedGrey);
  if (!(scale_pa > 0)) return rgb;
  for (size_t v = 0; v < pressure.size(); ++v) {
    if (pressure[v] > 0) viridis(pressure[v] / scale_pa, &rgb[3 * v]);
  }
  return rgb;
}

bool write_pressure_ply(const std::string& path, const BodyArrays& body,
                        const std::vector<double>& pressure, double scale_pa, std::string* error) {
  const PlyScalar scalar{"pressure", pressure.data()};
  return write_coloured_ply(path, body, pressure_colours(pressure, scale_pa),
                            ramp_description(scale_pa), &scalar, error);
}

bool write_pressure_picture(const std::string& path, const std::string& title,
                            const BodyArrays& body, const std::vector<double>& pressure,
                            double scale_pa, std::string* error) {
  const std::vector<uint8_t> colours = pressure_colours(pressure, scale_pa);
  RenderMesh mesh;
  mesh.positions = body.positions.data();
  mesh.vertex_count = body.positions.size() / 3;
  mesh.triangles = body.triangles.data();
  mesh.triangle_count = body.triangles.size() / 3;
  mesh.vertex_rgb = colours.data();
  RenderOptions options;
  options.panel_width = 360;  // larger than seat body's pictures: the load patterns are small
  options.height = 400;
  return write_four_view_png(path, title, {mesh}, {}, options, error);
}

}  // namespace seat_app
