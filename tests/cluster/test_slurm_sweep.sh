#!/bin/bash
# A sweep on a real single-node Slurm (slurm_local.sh): its array is submitted from another folder
# than the sweep's, into a folder whose name holds a space; one task is cancelled mid-run (scancel);
# the same file is resubmitted. The finished runs must not run again (their files untouched, no
# continuation counted), the cancelled one must continue from its checkpoint, aggregation must fail
# naming it before the resubmission and afterwards equal a local sweep's, bit for bit but the wall
# times. Exits 77 (ctest's skip) with the reason when slurm-wlm or munge is missing or will not start.
# Usage: test_slurm_sweep.sh SAWTOOTH_BINARY SOURCE_DIR
set -uo pipefail
SAWTOOTH=$1
SOURCE_DIR=$2
. "$SOURCE_DIR/tests/cluster/cluster_common.sh"
. "$SOURCE_DIR/tests/cluster/slurm_local.sh"

for c in munged munge unmunge slurmctld slurmd sbatch squeue scancel sinfo; do
  command -v "$c" > /dev/null || skip "$c is not installed (Debian packages: slurm-wlm munge)"
done
T=$(mktemp -d "${TMPDIR:-/tmp}/sawtooth_slurm.XXXXXX")
trap 'slurm_stop; rm -rf "$T"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM  # a ctest timeout: the EXIT trap still stops what was started
slurm_start "$T/slurm" || skip "a local Slurm cannot start here: $SLURM_START_ERROR"
echo "slurm up after ${SECONDS} s"

W="$T/my sweep"
mkdir -p "$W" "$T/elsewhere"
write_tiny_sweep "$W/tiny.yaml"
"$SAWTOOTH" sweep "$W/tiny.yaml" --out "$W/out" --slurm "$W/sweep.sbatch" > "$T/gen.txt" 2>&1 ||
  fail "generating the job file: $(cat "$T/gen.txt")"
grep -q -- '--cpus-per-task=1' "$W/sweep.sbatch" || fail "no --cpus-per-task=1 in the script"
grep -q -- '^#SBATCH --time=' "$W/sweep.sbatch" || fail "no --time in the script"

# The reference: the same sweep run locally.
"$SAWTOOTH" sweep "$W/tiny.yaml" --out "$T/local" --jobs 2 --quiet > "$T/local.txt" 2>&1 ||
  fail "the local sweep: $(cat "$T/local.txt")"
echo "local sweep done after ${SECONDS} s"

# Submitted from another folder; one task cancelled once it has checkpointed.
job=$(cd "$T/elsewhere" && sbatch --parsable "../my sweep/sweep.sbatch") || fail "sbatch refused the script"
victim="$W/out/container.asymmetry=0_seed2"
wait_for 30 mid_run "$victim" || fail "task 1 never ran: $(tail -n 5 "$T/slurm/slurmd.log")"
scancel "${job}_1" || fail "scancel ${job}_1"
wait_for 40 sh -c "[ -z \"\$(squeue -h -j $job)\" ]" || fail "the array did not finish"
echo "first array done after ${SECONDS} s"
grep -q '"status": "completed"' "$victim/run.json" 2>/dev/null && fail "the cancelled run completed anyway"

# Aggregating now must fail, naming the interrupted run.
if "$SAWTOOTH" sweep "$W/tiny.yaml" --out "$W/out" --aggregate-only > "$T/agg1.txt" 2>&1; then
  fail "aggregation succeeded with a run cancelled"
fi
grep -q "container.asymmetry=0_seed2" "$T/agg1.txt" || fail "aggregation did not name the cancelled run: $(cat "$T/agg1.txt")"

declare -A before
for d in "$W"/out/container.*; do
  [ "$d" = "$victim" ] && continue
  [ "$(continues_of "$d")" = 0 ] || fail "$d: continues $(continues_of "$d") before the resubmission"
  before[$d]="$(mtime_of "$d/run.json") $(mtime_of "$d/series.csv")"
done
[ "${#before[@]}" = 3 ] || fail "expected 3 finished runs, found ${#before[@]}"

# The same file again.
job2=$(cd "$T/elsewhere" && sbatch --parsable "../my sweep/sweep.sbatch") || fail "the resubmission was refused"
wait_for 40 sh -c "[ -z \"\$(squeue -h -j $job2)\" ]" || fail "the resubmitted array did not finish"
echo "second array done after ${SECONDS} s"
for d in "${!before[@]}"; do
  [ "${before[$d]}" = "$(mtime_of "$d/run.json") $(mtime_of "$d/series.csv")" ] || fail "$d ran again"
  grep -q "holds this run completed" "$d/log.txt" || fail "$d/log.txt does not say the run was skipped"
done
[ "$(continues_of "$victim")" -ge 1 ] || fail "the cancelled run did not continue from its checkpoint"
grep -q "continuing the run in" "$victim/log.txt" || fail "$victim/log.txt does not record the continuation"
grep -q "tiny: completed in" "$victim/log.txt" || fail "$victim/log.txt has no final line (the run is --quiet)"

"$SAWTOOTH" sweep "$W/tiny.yaml" --out "$W/out" --aggregate-only > "$T/agg2.txt" 2>&1 ||
  fail "aggregation after the resubmission: $(cat "$T/agg2.txt")"
[ "$(results_of "$W/out/aggregate.csv")" = "$(results_of "$T/local/aggregate.csv")" ] ||
  fail "the cluster's aggregate differs from the local one: $(diff <(results_of "$W/out/aggregate.csv") <(results_of "$T/local/aggregate.csv"))"
echo "PASSED in ${SECONDS} s"
