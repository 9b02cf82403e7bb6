#!/bin/bash
# A sweep's GNU parallel job list run from another folder than the sweep's, into a folder whose name
# holds a space, with one run killed (SIGKILL, as a lost machine would) mid-way; then the same list
# again. The finished runs must not run again (their files untouched, no continuation counted), the
# killed one must continue from its last checkpoint, and the aggregate must equal a local sweep's,
# bit for bit but the wall times. Exits 77 (ctest's skip) when GNU parallel is not installed.
# Usage: test_parallel_sweep.sh SAWTOOTH_BINARY SOURCE_DIR
set -uo pipefail
SAWTOOTH=$1
SOURCE_DIR=$2
. "$SOURCE_DIR/tests/cluster/cluster_common.sh"

command -v parallel > /dev/null || skip "GNU parallel is not installed (Debian package: parallel)"
parallel --version 2>/dev/null | grep -q "GNU parallel" || skip "parallel is not GNU parallel (Debian package: parallel)"
T=$(mktemp -d "${TMPDIR:-/tmp}/sawtooth_parallel.XXXXXX")
PARALLEL_PID=
trap '[ -n "$PARALLEL_PID" ] && kill "$PARALLEL_PID" 2>/dev/null; wait 2>/dev/null; rm -rf "$T"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM  # a ctest timeout: the EXIT trap still stops what was started

W="$T/my sweep"
mkdir -p "$W" "$T/elsewhere"
write_tiny_sweep "$W/tiny.yaml"
"$SAWTOOTH" sweep "$W/tiny.yaml" --out "$W/out" --parallel "$W/jobs.txt" > "$T/gen.txt" 2>&1 ||
  fail "generating the job list: $(cat "$T/gen.txt")"
"$SAWTOOTH" sweep "$W/tiny.yaml" --out "$T/local" --jobs 2 --quiet > "$T/local.txt" 2>&1 ||
  fail "the local sweep: $(cat "$T/local.txt")"
echo "local sweep done after ${SECONDS} s"

# The list, two at a time; the second run is killed once it has checkpointed (its pid is in run.lock).
(cd "$T/elsewhere" && exec parallel --will-cite --jobs 2 < "../my sweep/jobs.txt" > "$T/par1.txt" 2>&1) &
PARALLEL_PID=$!
victim="$W/out/container.asymmetry=0_seed2"
wait_for 30 mid_run "$victim" || fail "the second run never ran: $(cat "$T/par1.txt")"
kill -KILL "$(cat "$victim/run.lock")" || fail "cannot kill the run"
wait "$PARALLEL_PID" && fail "parallel reported success with a run killed"
PARALLEL_PID=
echo "first pass done after ${SECONDS} s"
grep -q '"status": "completed"' "$victim/run.json" 2>/dev/null && fail "the killed run completed anyway"
if "$SAWTOOTH" sweep --aggregate-only --out "$W/out" > "$T/agg1.txt" 2>&1; then
  fail "aggregation succeeded with a run killed"
fi
grep -q "container.asymmetry=0_seed2" "$T/agg1.txt" || fail "aggregation did not name the killed run: $(cat "$T/agg1.txt")"

declare -A before
for d in "$W"/out/container.*; do
  [ "$d" = "$victim" ] && continue
  [ "$(continues_of "$d")" = 0 ] || fail "$d: continues $(continues_of "$d") before the second pass"
  before[$d]="$(mtime_of "$d/run.json") $(mtime_of "$d/series.csv")"
done
[ "${#before[@]}" = 3 ] || fail "expected 3 finished runs, found ${#before[@]}"

(cd "$T/elsewhere" && parallel --will-cite --jobs 2 < "../my sweep/jobs.txt" > "$T/par2.txt" 2>&1) ||
  fail "the second pass: $(cat "$T/par2.txt")"
echo "second pass done after ${SECONDS} s"
for d in "${!before[@]}"; do
  [ "${before[$d]}" = "$(mtime_of "$d/run.json") $(mtime_of "$d/series.csv")" ] || fail "$d ran again"
done
[ "$(continues_of "$victim")" -ge 1 ] || fail "the killed run did not continue from its checkpoint"
grep -q "tiny: completed in" "$victim/log.txt" || fail "$victim/log.txt has no final line (the run is --quiet)"

"$SAWTOOTH" sweep "$W/tiny.yaml" --out "$W/out" --aggregate-only > "$T/agg2.txt" 2>&1 ||
  fail "aggregation after the second pass: $(cat "$T/agg2.txt")"
[ "$(results_of "$W/out/aggregate.csv")" = "$(results_of "$T/local/aggregate.csv")" ] ||
  fail "the aggregate differs from the local one: $(diff <(results_of "$W/out/aggregate.csv") <(results_of "$T/local/aggregate.csv"))"
echo "PASSED in ${SECONDS} s"
