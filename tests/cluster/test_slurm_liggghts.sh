#!/bin/bash
# `export liggghts --slurm FILE --ranks 2` on a real single-node Slurm (slurm_local.sh): the job written
# for an export in a folder whose name holds a space is submitted from another folder, runs LIGGGHTS on
# two MPI ranks inside its allocation, and leaves dumps that `import liggghts` reads back. Exits 77
# (ctest's skip) with the reason when slurm-wlm, munge, LIGGGHTS or Open MPI is missing or will not start.
# Usage: test_slurm_liggghts.sh SAWTOOTH_BINARY SOURCE_DIR
set -uo pipefail
SAWTOOTH=$1
SOURCE_DIR=$2
. "$SOURCE_DIR/tests/cluster/cluster_common.sh"
. "$SOURCE_DIR/tests/cluster/slurm_local.sh"

for c in munged munge unmunge slurmctld slurmd sbatch squeue sinfo liggghts mpirun; do
  command -v "$c" > /dev/null || skip "$c is not installed (Debian packages: slurm-wlm munge liggghts openmpi-bin)"
done
T=$(mktemp -d "${TMPDIR:-/tmp}/sawtooth_slurm_liggghts.XXXXXX")
trap 'slurm_stop; rm -rf "$T"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
slurm_start "$T/slurm" || skip "a local Slurm cannot start here: $SLURM_START_ERROR"
cpus=$(sinfo -h -o %c | head -n 1)
[ "${cpus:-1}" -ge 2 ] || skip "the local Slurm node has ${cpus:-1} CPU (two ranks need two)"

W="$T/my export"
mkdir -p "$W" "$T/elsewhere"
cat > "$W/tiny.yaml" <<YAML
name: tiny
include: $SOURCE_DIR/scenes/defaults.yaml
container: {teeth: 3, height: 8 cm}
species: [{name: steel, count: 15}, {name: plastic, count: 15}]
solver: {dt: 1e-5 s, stiffness_cap: 2e7 Pa, duration: 0.003 s, settle_time: 0.01 s}
output: {render: false, snapshots: []}
YAML
"$SAWTOOTH" export liggghts "$W/tiny.yaml" --out "$W/deck" --slurm "$W/job.sbatch" --ranks 2 > "$T/export.txt" 2>&1 ||
  fail "export: $(cat "$T/export.txt")"
grep -q 'slurm: .*a job of 2 ranks' "$T/export.txt" || fail "export did not report the job: $(cat "$T/export.txt")"
grep -q -- '^#SBATCH --ntasks=2$' "$W/job.sbatch" || fail "no --ntasks=2 in the job"
grep -q -- "^#SBATCH --chdir=\"$W/deck\"$" "$W/job.sbatch" || fail "the job's --chdir is not the export's absolute folder"

job=$(cd "$T/elsewhere" && sbatch --parsable "../my export/job.sbatch") || fail "sbatch refused the job"
wait_for 120 sh -c "[ -z \"\$(squeue -h -j $job)\" ]" || fail "the job did not finish: $(squeue -j "$job")"
out="$W/deck/slurm-$job.out"
[ -f "$out" ] || fail "no $out"
# LIGGGHTS' summary of the whole run: every one of the export's 300 steps (3 ms at 10 us), on two ranks.
grep -q "Loop time of .* on 2 procs for 300 steps" "$out" || fail "LIGGGHTS did not run the 300 steps on 2 ranks: $(tail -n 20 "$out")"
ls "$W/deck"/dump.*.liggghts > /dev/null 2>&1 || fail "no dumps in the export folder"
"$SAWTOOTH" import liggghts "$W/deck" --scene "$W/tiny.yaml" --out "$T/imported" > "$T/import.txt" 2>&1 ||
  fail "import: $(cat "$T/import.txt")"
[ -f "$T/imported/series.csv" ] || fail "the import wrote no series.csv"
echo "the Slurm job ran LIGGGHTS on 2 ranks and its dumps import (${SECONDS} s)"
