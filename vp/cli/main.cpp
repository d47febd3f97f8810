// slamvp: the command line of the virtual platform.
//   slamvp run SCENARIO [--set k=v ...] [--out DIR] [--quiet]
//   slamvp check SCENARIO [--set k=v ...]
//   slamvp keys
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <systemc>

#include "vp/scenario/scenario.h"
#include "vp/top/run.h"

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

  auto* check =
      app.add_subcommand("check", "validate a scenario and print it resolved, defaults filled in");
  check->add_option("SCENARIO", scenario_file, "scenario YAML file")->required();
  check->add_option("--set", overrides, "override a scenario key: path.to.key=value (repeatable)")
      ->type_name("KEY=VALUE");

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

  if (*run && out_option->count() && out_dir.empty()) {
    std::fprintf(stderr, "slamvp: error: --out: an empty path names no directory\n");
    return vp::kExitBadInput;
  }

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
