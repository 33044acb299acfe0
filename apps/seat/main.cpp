// seat: the command-line tool. Each subcommand lives in its own cmd_*.cpp.
// Exits non-zero with the library's message when the library rejects input.
#include <CLI/CLI.hpp>
#include <string>

#include "commands.h"
#include "seat.h"

int main(int argc, char** argv) {
  CLI::App app{"seat: personalised seating surfaces from a posed body"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("seat ") + seat_version_string());
  seat_app::add_body_command(app);
  seat_app::add_poses_command(app);
  seat_app::add_pose_check_command(app);
  seat_app::add_pressure_command(app);
  seat_app::add_bench_manikin_command(app);
  seat_app::add_bench_pressure_command(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
