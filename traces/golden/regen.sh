#!/bin/sh
# Regenerates the golden runs and slamvp-trace's expected outputs on them
# (README.md here). Run from the repository root after a build:
#   sh traces/golden/regen.sh build
# Then read the diff: a change to an expected output is a change of behaviour.
set -eu
build=${1:-build}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/slamvp" run scenarios/track_hw_corr.yaml --out "$tmp/hw" -q --set run.frames=2 \
  --set 'run.trace.categories=[all]' --set 'run.trace.counter_window=100 us' --set run.dump_depth=false
"$build/slamvp" run scenarios/track_sw_corr.yaml --out "$tmp/sw" -q --set run.frames=2 \
  --set 'run.trace.categories=[]' --set run.dump_depth=false
cp "$tmp/hw/frames.csv" "$tmp/hw/metrics.json" "$here/track_hw_corr/"
gzip -9 -n -c "$tmp/hw/trace.json" > "$here/track_hw_corr/trace.json.gz"
cp "$tmp/sw/frames.csv" "$tmp/sw/metrics.json" "$here/track_sw_corr/"
cd "$here"
tool="$OLDPWD/$build/slamvp-trace"
"$tool" summary track_hw_corr > expected/summary.txt
"$tool" latency track_hw_corr > expected/latency.txt
"$tool" critical-path track_hw_corr --frame 0 > expected/critical_path_0.txt
"$tool" critical-path track_hw_corr --frame 1 > expected/critical_path_1.txt
"$tool" compare track_hw_corr track_sw_corr > expected/compare.txt
"$tool" plot track_hw_corr --out OUT > expected/plot_run.txt
rm -rf OUT
