#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz/CMakeLists.txt) with clang in their own build folder and
# runs each for SECONDS seconds from a seed corpus: the scenes in scenes/ (each with the file it
# includes), the PNGs and particle states of tests/render/data and the small seeds in tests/fuzz/seeds/
# (a checkpoint of a 20-bead run among them).
#   tests/fuzz/run_fuzzers.sh SECONDS [BUILD_DIR]      (default BUILD_DIR: build-fuzz)
# FUZZ_TIMEOUT (default 10): libFuzzer's per-input limit in wall-clock seconds; raise it on a shared
# machine, where an ordinary input that waits for a core would otherwise count as a timeout.
# Exit 0 when no harness found anything; otherwise 1, with the crashing inputs in
# BUILD_DIR/findings/<harness>/ (make each one a regular test, then fix it).
set -euo pipefail
seconds=${1:?usage: tests/fuzz/run_fuzzers.sh SECONDS [BUILD_DIR]}
root=$(cd "$(dirname "$0")/../.." && pwd)
# Absolute: each harness runs from inside its findings folder.
build=$(realpath -m "${2:-$root/build-fuzz}")
jobs=${FUZZ_BUILD_JOBS:-2}

cmake -S "$root" -B "$build" -DSAWTOOTH_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >/dev/null
harnesses=(scene_reader png_reader series_reader particle_csv checkpoint_reader)
targets=()
for harness in "${harnesses[@]}"; do targets+=("fuzz_${harness}_main"); done
cmake --build "$build" -j"$jobs" --target "${targets[@]}"

# Seed corpora, rebuilt each time from the sources so that they follow the scenes.
corpus=$build/corpus
rm -rf "$corpus"
for harness in "${harnesses[@]}"; do mkdir -p "$corpus/$harness"; done
for scene in "$root"/scenes/*.yaml; do
  inc=$(sed -n 's/^include:[[:space:]]*\([^[:space:]#]*\).*/\1/p' "$scene" | head -n1)
  {
    sed 's/^include:.*/include: inc.yaml/' "$scene"
    if [[ -n $inc && -f $root/scenes/$inc ]]; then
      echo '%%%'
      sed '/^include:/d' "$root/scenes/$inc"
    fi
  } >"$corpus/scene_reader/$(basename "$scene").txt"
done
cp "$root"/tests/fuzz/seeds/scene/* "$corpus/scene_reader/"
cp "$root"/tests/render/data/*.png "$root"/tests/fuzz/seeds/png/* "$corpus/png_reader/"
cp "$root"/tests/fuzz/seeds/series/* "$corpus/series_reader/"
# The particle harness reads its first byte as the mode (odd: species checked against steel, plastic).
for csv in "$root"/tests/render/data/*.csv "$root"/tests/fuzz/seeds/particles/*; do
  { printf '1'; cat "$csv"; } >"$corpus/particle_csv/checked_$(basename "$csv")"
  { printf '0'; cat "$csv"; } >"$corpus/particle_csv/unchecked_$(basename "$csv")"
done
# The checkpoint harness adds the magic line and the checksum itself: its seeds are the bodies between.
for bin in "$root"/tests/fuzz/seeds/checkpoint/*; do
  tail -c +21 "$bin" | head -c -8 >"$corpus/checkpoint_reader/$(basename "$bin")"
done

status=0
for harness in "${harnesses[@]}"; do
  findings=$build/findings/$harness
  mkdir -p "$findings"
  echo "== fuzz_$harness: $seconds s"
  # -rss_limit_mb: a reader taking more than 2 GB for any input is a finding too.
  if ! (cd "$findings" && "$build/tests/fuzz/fuzz_$harness" -max_total_time="$seconds" -rss_limit_mb=2048 \
        -timeout="${FUZZ_TIMEOUT:-10}" -max_len=65536 -print_final_stats=1 "$corpus/$harness" 2>&1 | tail -n 25); then
    status=1
  fi
  if compgen -G "$findings/crash-*" >/dev/null || compgen -G "$findings/leak-*" >/dev/null ||
     compgen -G "$findings/timeout-*" >/dev/null || compgen -G "$findings/oom-*" >/dev/null; then
    echo "fuzz_$harness: findings in $findings"
    status=1
  fi
done
exit $status
