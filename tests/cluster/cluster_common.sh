# Shared by the cluster tests: a tiny two-parameter sweep, waiting, comparing aggregates, and skipping.
# Sourced; expects SAWTOOTH (the binary) and SOURCE_DIR (the repository) in the environment.

SKIP=77   # ctest's SKIP_RETURN_CODE for these tests

skip() { echo "SKIPPED: $*" >&2; exit "$SKIP"; }
fail() { echo "FAILED: $*" >&2; exit 1; }

# A sweep of 4 runs of 20 beads, each about 1.5 s of CPU time (600 000 steps; the sanitizers' build is
# several times slower: there the runs are shorter), checkpointing every 0.1 s of wall time so that a
# run stopped mid-way has a checkpoint to continue from.
write_tiny_sweep() {
  local scene=$1 duration="6 s"
  [ -n "${SAWTOOTH_SANITIZER_BUILD:-}" ] && duration="1 s"
  cat > "$scene" <<YAML
name: tiny
include: $SOURCE_DIR/scenes/defaults.yaml
container: {teeth: 2, height: 8 cm}
gates: {left: {open_time: never}, right: {open_time: never}}
species: [{name: steel, count: 10}, {name: plastic, count: 10}]
solver: {integrator: verlet, dt: 1e-5 s, stiffness_cap: 2e7 Pa, duration: $duration, settle_time: 0.01 s}
output: {render: false, snapshots: [], sample_interval: 0.01 s, checkpoint_interval: 0.1 s}
sweep: {vary: {container.asymmetry: [0, 0.3]}, seeds: 2, average_from: 0.1 s}
YAML
}

# wait_for SECONDS COMMAND...: polls COMMAND every 0.1 s until it succeeds; fails after SECONDS.
wait_for() {
  local limit=$1; shift
  local end=$((SECONDS + limit))
  until "$@"; do
    [ "$SECONDS" -lt "$end" ] || return 1
    sleep 0.1
  done
}

# A run folder that a run has checkpointed in but not finished.
mid_run() { [ -f "$1/checkpoint.bin" ] && [ -f "$1/run.lock" ] && ! grep -q '"status": "completed"' "$1/run.json" 2>/dev/null; }

# aggregate.csv without its timing columns, wall and CPU time (the only ones that differ between two runs).
results_of() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "runtime_s" || $i == "cpu_s") skip[i] = 1 }
           { o = ""; for (i = 1; i <= NF; i++) if (!(i in skip)) o = o (o == "" ? "" : ",") $i; print o }' "$1"
}

# run.json's checkpoints.continues: how many earlier processes the run continues.
continues_of() { sed -n 's/.*"continues": \([0-9]*\).*/\1/p' "$1/run.json"; }

mtime_of() { stat -c %Y.%y "$1"; }
