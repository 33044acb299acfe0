// seat: the command-line tool. Each subcommand lives in its own cmd_*.cpp.
// Exits non-zero with the library's message when the library rejects input,
// and with 2 for a command line it cannot parse.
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
  seat_app::add_generate_command(app);
  seat_app::add_bench_generate_command(app);
  seat_app::add_bench_optimize_command(app);
  seat_app::add_bench_cancel_command(app);
  seat_app::add_bench_stability_command(app);
  seat_app::add_bench_generic_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {  // a subcommand's own exit status
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints the help, the version or the problem
    return code == 0 ? 0 : 2;
  }
  return 0;
}
