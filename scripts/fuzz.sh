#!/bin/sh
# Fuzzes the ELF loader and the scenario loader (tests/fuzz/README.md): builds
# the libFuzzer targets with clang, AddressSanitizer and UBSan in build-fuzz/,
# then runs each for SECONDS (default 60) from its committed corpus. Exits
# non-zero when a target crashes, hangs (10 s per input) or runs out of
# memory; the input that did it is build-fuzz/crash-TARGET-*, to become a
# file of tests/fuzz/corpus/TARGET (the replay tests run it from then on).
#   scripts/fuzz.sh [SECONDS]
set -eu
seconds=${1:-60}
cd "$(dirname "$0")/.."
sh scripts/setup.sh fuzz
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSLAMVP_FUZZ=ON -DSLAMVP_SANITIZE=address,undefined >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target slamvp_fuzz_elf slamvp_fuzz_scenario
for target in elf scenario; do
  # New inputs go to a scratch corpus; the committed ones (and, for the
  # scenario loader, every shipped scenario) are read only.
  found=build-fuzz/corpus-$target
  rm -rf "$found" && mkdir -p "$found"
  seeds="tests/fuzz/corpus/$target"
  [ "$target" = scenario ] && seeds="$seeds scenarios"
  echo "fuzz: $target for ${seconds} s"
  # shellcheck disable=SC2086
  build-fuzz/tests/slamvp_fuzz_$target -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="build-fuzz/crash-$target-" "$found" $seeds 2>build-fuzz/fuzz-$target.log ||
    { tail -40 build-fuzz/fuzz-$target.log >&2; echo "fuzz: $target failed" >&2; exit 1; }
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" build-fuzz/fuzz-$target.log |
    sed "s/^/fuzz: $target /"
done
