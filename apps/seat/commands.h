// The subcommands of apps/seat. A subcommand's callback ends by throwing
// CLI::RuntimeError(exit_code), which main() turns into the exit status.
#pragma once

#include <CLI/CLI.hpp>

namespace seat_app {

void add_body_command(CLI::App& app);             // cmd_body.cpp
void add_poses_command(CLI::App& app);            // cmd_poses.cpp
void add_bench_manikin_command(CLI::App& app);    // cmd_bench.cpp
void add_pose_check_command(CLI::App& app);       // cmd_pose_check.cpp
void add_pressure_command(CLI::App& app);         // cmd_pressure.cpp
void add_bench_pressure_command(CLI::App& app);   // cmd_pressure.cpp
void add_generate_command(CLI::App& app);         // cmd_generate.cpp
void add_bench_generate_command(CLI::App& app);   // cmd_bench_generate.cpp
void add_bench_optimize_command(CLI::App& app);   // cmd_bench_optimize.cpp
void add_bench_cancel_command(CLI::App& app);     // cmd_bench_cancel.cpp
void add_bench_stability_command(CLI::App& app);  // cmd_bench_stability.cpp
void add_bench_generic_command(CLI::App& app);    // cmd_bench_generic.cpp

}  // namespace seat_app
