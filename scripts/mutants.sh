#!/usr/bin/env bash
# Mutation check: applies each mutant of scripts/mutants/list.txt to the
# source, rebuilds BUILD (default: build), runs the suite, restores the file,
# and prints a table: killed (some test failed) or SURVIVED. Exits 1 if any
# mutant survived or could not be applied. Takes a minute or two per mutant.
# The golden-output tests are left out by default (they catch any change of
# output; the check is whether the tests that derive figures catch it):
# MUTANTS_CTEST_ARGS="" includes them.
# MUTANTS_LIST=FILE applies another list of the same form.
# MUTANTS_TARGETS="a b" rebuilds only those targets (default: everything),
# for a subset of tests that needs only some binaries.
#   scripts/mutants.sh [BUILD] [PATTERN]   # PATTERN: only mutants whose line matches
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
pattern=${2:-}
list=${MUTANTS_LIST:-scripts/mutants/list.txt}
[ -d "$build" ] || { echo "mutants: no build directory $build (build first)" >&2; exit 2; }
status=0
printf '%-9s | %s\n' result mutant
while IFS= read -r line; do
  case "$line" in ''|'#'*) continue ;; esac
  [ -n "$pattern" ] && ! grep -q -- "$pattern" <<<"$line" && continue
  file=${line%% @@ *}
  what=${line##* @@ }
  backup=$(mktemp)
  cp "$file" "$backup"
  if ! python3 - "$line" <<'PY'
import sys
file, old, new, _ = sys.argv[1].split(" @@ ", 3)
old, new = old.replace("\\n", "\n"), new.replace("\\n", "\n")
text = open(file).read()
if text.count(old) != 1:
    sys.exit("mutants: %s: the original text occurs %d times" % (file, text.count(old)))
open(file, "w").write(text.replace(old, new))
PY
  then
    printf '%-9s | %s (%s)\n' "NOT APPLIED" "$what" "$file"; status=1; rm -f "$backup"; continue
  fi
  if ! cmake --build "$build" -j"$(nproc)" ${MUTANTS_TARGETS:+--target $MUTANTS_TARGETS} >/dev/null 2>&1; then
    result=killed  # it does not even build
  elif ctest --test-dir "$build" -j"$(nproc)" ${MUTANTS_CTEST_ARGS--E ^golden\.} >/dev/null 2>&1; then
    result=SURVIVED; status=1
  else
    result=killed
  fi
  cp "$backup" "$file"; rm -f "$backup"
  printf '%-9s | %s (%s)\n' "$result" "$what" "$file"
done <"$list"
cmake --build "$build" -j"$(nproc)" >/dev/null 2>&1
exit $status
