// One simulation run: builds the platform from a validated scenario, runs it
// until run.frames frames are done or run.sim_time is reached, and writes
// the run directory (metrics.json, frames.csv, trace.json, console.log,
// scenario.resolved.yaml).
#pragma once

#include <string>

#include "vp/scenario/scenario.h"

namespace vp {

struct RunOptions {
  std::string out;        // --out; empty = runs/<scenario>-NNN
  bool quiet = false;     // no progress line, no warnings
  bool progress = false;  // progress line on stderr (set when stderr is a terminal)
  bool console = false;   // echo the firmware's UART to stdout
};

// Exit codes of `slamvp run`.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitBadInput = 2;

// Returns an exit code; prints the run directory on stdout on success and
// one error line on stderr otherwise.
int run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace vp
