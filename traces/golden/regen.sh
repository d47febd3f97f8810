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
"$build/slamvp" sweep scenarios/track_hw_corr.yaml --out "$tmp/sweep" -q --set run.frames=2 \
  --set run.dump_depth=false --grid camera.fps=15,30 --grid ips.correlator.n=5,10,20 \
  --metric frames.fps --metric frames.latency_ms.p50 > /dev/null
mkdir -p "$here/sweep"
cp "$tmp/sweep/sweep.csv" "$here/sweep/"
# Only the keys are read back; the machine's paths are left out.
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); print(json.dumps({"keys": j["keys"], "metrics": j["metrics"]}, indent=2))' \
  "$tmp/sweep/sweep.json" > "$here/sweep/sweep.json"
# metrics.json's host figures (wall time, speed) differ run to run: not kept.
for m in "$here/track_hw_corr/metrics.json" "$here/track_sw_corr/metrics.json"; do
  python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); j.pop("host", None); open(sys.argv[1], "w").write(json.dumps(j, indent=2) + "\n")' "$m"
done
cd "$here"
tool="$OLDPWD/$build/slamvp-trace"
"$tool" summary track_hw_corr > expected/summary.txt
"$tool" latency track_hw_corr > expected/latency.txt
"$tool" critical-path track_hw_corr --frame 0 > expected/critical_path_0.txt
"$tool" critical-path track_hw_corr --frame 1 > expected/critical_path_1.txt
"$tool" compare track_hw_corr track_sw_corr > expected/compare.txt
"$tool" plot track_hw_corr --out OUT > expected/plot_run.txt
"$tool" plot sweep --out OUT > expected/plot_sweep.txt
rm -rf OUT
