// `slamvp sweep`: a scenario's grid of points (vp/config/sweep.h), each an
// ordinary `slamvp run` into its own run directory under the sweep directory,
// executed by local processes, GNU parallel or a Slurm job array; then
// sweep.csv (one row per point: its values, status, error, chosen metrics) and
// the plots (slamvp-trace plot). vp/top/README.md "Sweeps" has the layout.
#pragma once

#include <string>
#include <vector>

#include "vp/config/sweep.h"

namespace vp {

struct SweepOptions {
  std::string scenario_file;
  std::vector<std::string> overrides;        // --set, every point
  std::vector<config::SweepAxis> grid, zip;  // --grid / --zip: replace the section's
  std::vector<std::string> metrics;          // --metric: replace the section's
  std::string out;                           // the sweep directory; empty: runs/NAME-sweep-NNN
  unsigned jobs = 0;                         // 0: the host's core count
  bool jobs_given = false;
  std::string engine = "local";             // local | parallel | slurm
  std::vector<std::string> sshlogins;       // GNU parallel --sshlogin
  std::vector<std::string> sbatch_options;  // passed to sbatch as they are
  bool wait = true;                         // slurm: false returns once submitted
  bool quiet = false;
  bool list = false;  // print the points (each checked) and write nothing
};

// Runs (or resumes) the sweep. Exit codes as `slamvp run`'s: 0 every point
// ok, 1 some point failed or has not run (sweep.csv says which), 2 bad input
// (nothing written).
int run_sweep(const SweepOptions& options);

// Reads DIR's points as they are now and writes DIR/sweep.csv and the plots.
int collect_sweep(const std::string& dir, bool quiet);

}  // namespace vp
