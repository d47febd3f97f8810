// slamvp: the command line of the virtual platform.
//   slamvp run SCENARIO [--set k=v ...] [--out DIR] [--quiet]
//   slamvp check SCENARIO [--set k=v ...]
//   slamvp sweep SCENARIO [--grid k=v1,v2 ...] [--zip k=v1,v2 ...] [--jobs N]
//                [--engine local|parallel|slurm] [--out DIR] [--no-wait]
//   slamvp sweep --collect DIR
//   slamvp keys
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <systemc>

#include "vp/scenario/scenario.h"
#include "vp/top/run.h"
#include "vp/top/sweep.h"

namespace {

int load(const std::string& file, const std::vector<std::string>& overrides, vp::Scenario* out) {
  try {
    *out = vp::config::load_scenario(file, overrides);
    return vp::kExitOk;
  } catch (const vp::config::ScenarioError& e) {
    for (const auto& line : e.lines()) std::fprintf(stderr, "%s\n", line.c_str());
    return vp::kExitBadInput;
  }
}

}  // namespace

int sc_main(int argc, char* argv[]) {
  CLI::App app{
      "slamvp: SystemC/TLM virtual platform of an embedded visual-SLAM system on a Zynq-7020"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "slamvp 0.1.0");

  std::string scenario_file, out_dir;
  std::vector<std::string> overrides;
  bool quiet = false;

  auto* run = app.add_subcommand("run", "run a scenario and write its run directory");
  run->add_option("SCENARIO", scenario_file, "scenario YAML file")->required();
  run->add_option("--set", overrides, "override a scenario key: path.to.key=value (repeatable)")
      ->type_name("KEY=VALUE");
  auto* out_option = run->add_option(
      "--out", out_dir, "run directory to create (must not exist); default runs/<scenario>-NNN");
  run->add_flag("-q,--quiet", quiet, "no progress line and no warnings on stderr");
  bool console = false;
  run->add_flag("--console", console, "also print the firmware's UART output on stdout as it runs");
  std::string gdb_port;
  run->add_option("--gdb", gdb_port,
                  "start halted and wait for gdb on 127.0.0.1:PORT (platform.cpu.gdb_port)")
      ->type_name("PORT");

  auto* check =
      app.add_subcommand("check", "validate a scenario and print it resolved, defaults filled in");
  check->add_option("SCENARIO", scenario_file, "scenario YAML file")->required();
  check->add_option("--set", overrides, "override a scenario key: path.to.key=value (repeatable)")
      ->type_name("KEY=VALUE");

  vp::SweepOptions sweep_options;
  std::vector<std::string> grid_text, zip_text;
  std::string collect_dir;
  auto* sweep = app.add_subcommand(
      "sweep", "run a scenario's sweep: one run directory per point, sweep.csv and plots");
  sweep->add_option("SCENARIO", sweep_options.scenario_file,
                    "scenario YAML file (its sweep: section, or --grid/--zip)");
  sweep->add_option("--set", sweep_options.overrides, "override a scenario key in every point")
      ->type_name("KEY=VALUE");
  sweep
      ->add_option("--grid", grid_text,
                   "sweep KEY over the values (cartesian product; replaces the section's "
                   "grid and zip; repeatable)")
      ->type_name("KEY=V1,V2,...");
  sweep
      ->add_option("--zip", zip_text,
                   "vary KEY with the other --zip keys, one value of each per step (repeatable)")
      ->type_name("KEY=V1,V2,...");
  sweep->add_option("--metric", sweep_options.metrics,
                    "a metrics.json path for sweep.csv, e.g. frames.fps (repeatable; replaces "
                    "the section's metrics)");
  sweep->add_option("--out", sweep_options.out,
                    "sweep directory (resumed if it holds this sweep); default "
                    "runs/<scenario>-sweep-NNN");
  auto* jobs_option = sweep->add_option("--jobs,-j", sweep_options.jobs,
                                        "points run at once (default: the host's core count)");
  sweep
      ->add_option("--engine", sweep_options.engine,
                   "local (processes here), parallel (GNU parallel), slurm (a job array)")
      ->check(CLI::IsMember({"local", "parallel", "slurm"}));
  sweep->add_option("--sshlogin", sweep_options.sshlogins,
                    "--engine parallel: run points on these hosts too (GNU parallel's "
                    "--sshlogin; the paths must be shared)");
  sweep->add_option("--sbatch-option", sweep_options.sbatch_options,
                    "--engine slurm: an option for sbatch, e.g. --partition=debug (repeatable)");
  bool no_wait = false;
  sweep->add_flag("--no-wait", no_wait,
                  "--engine slurm: return once submitted; gather later with --collect DIR");
  sweep->add_option("--collect", collect_dir,
                    "write sweep.csv and the plots of the sweep in DIR as its points are now");
  sweep->add_flag("-q,--quiet", sweep_options.quiet, "no progress lines on stderr");
  sweep->add_flag("--list", sweep_options.list,
                  "print each point (name and --set values), every one checked; run nothing");

  auto* keys = app.add_subcommand(
      "keys", "list every scenario key with its type, default, range and meaning");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : vp::kExitBadInput;
  }

  if (*keys) {
    std::cout << vp::config::key_reference();
    return vp::kExitOk;
  }

  if (*sweep) {
    if (!collect_dir.empty()) {
      if (!sweep_options.scenario_file.empty()) {
        std::fprintf(stderr, "slamvp: error: sweep: --collect DIR takes no SCENARIO\n");
        return vp::kExitBadInput;
      }
      return vp::collect_sweep(collect_dir, sweep_options.quiet);
    }
    if (sweep_options.scenario_file.empty()) {
      std::fprintf(stderr, "slamvp: error: sweep: SCENARIO is required (or --collect DIR)\n");
      return vp::kExitBadInput;
    }
    if (no_wait && sweep_options.engine != "slurm") {
      std::fprintf(stderr, "slamvp: error: sweep: --no-wait is for --engine slurm\n");
      return vp::kExitBadInput;
    }
    if (jobs_option->count() && sweep_options.jobs == 0) {
      std::fprintf(stderr, "slamvp: error: sweep: --jobs 0: at least one point at a time\n");
      return vp::kExitBadInput;
    }
    sweep_options.jobs_given = jobs_option->count() > 0;
    sweep_options.wait = !no_wait;
    try {
      for (const auto& g : grid_text)
        sweep_options.grid.push_back(vp::config::parse_axis("--grid", g));
      for (const auto& z : zip_text)
        sweep_options.zip.push_back(vp::config::parse_axis("--zip", z));
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "slamvp: error: sweep: %s\n", e.what());
      return vp::kExitBadInput;
    }
    return vp::run_sweep(sweep_options);
  }

  if (*run && out_option->count() && out_dir.empty()) {
    std::fprintf(stderr, "slamvp: error: --out: an empty path names no directory\n");
    return vp::kExitBadInput;
  }

  // --gdb is the scenario key, checked (a number, a port, a CPU) where every key is.
  if (!gdb_port.empty()) overrides.push_back("platform.cpu.gdb_port=" + gdb_port);
  vp::Scenario scenario;
  if (int code = load(scenario_file, overrides, &scenario); code != vp::kExitOk) return code;
  if (*check) {
    std::cout << vp::config::resolved_yaml(scenario);
    return vp::kExitOk;
  }

  vp::RunOptions options;
  options.out = out_dir;
  options.quiet = quiet;
  options.console = console;
  options.progress = ::isatty(STDERR_FILENO) != 0;
  return vp::run_scenario(scenario, options);
}

// libsystemc's own main() prints the kernel's banner before sc_main runs,
// which would mix into outputs users parse (`slamvp check > file`). This
// main silences it and enters the kernel the same way.
int main(int argc, char* argv[]) {
  ::setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  return sc_core::sc_elab_and_sim(argc, argv);
}
