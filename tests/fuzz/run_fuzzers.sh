#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz/CMakeLists.txt) with clang in their own build folder and
# runs each for SECONDS seconds from a seed corpus: the scenes in scenes/ (each with the file it
# includes), the PNGs of tests/render/data and the small seeds in tests/fuzz/seeds/.
#   tests/fuzz/run_fuzzers.sh SECONDS [BUILD_DIR]      (default BUILD_DIR: build-fuzz)
# Exit 0 when no harness found anything; otherwise 1, with the crashing inputs in
# BUILD_DIR/findings/<harness>/ (make each one a regular test, then fix it).
set -euo pipefail
seconds=${1:?usage: tests/fuzz/run_fuzzers.sh SECONDS [BUILD_DIR]}
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${2:-$root/build-fuzz}
jobs=${FUZZ_BUILD_JOBS:-2}

cmake -S "$root" -B "$build" -DSAWTOOTH_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build "$build" -j"$jobs" --target fuzz_scene_reader_main fuzz_png_reader_main fuzz_series_reader_main

# Seed corpora, rebuilt each time from the sources so that they follow the scenes.
corpus=$build/corpus
rm -rf "$corpus"
mkdir -p "$corpus/scene_reader" "$corpus/png_reader" "$corpus/series_reader"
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

status=0
for harness in scene_reader png_reader series_reader; do
  findings=$build/findings/$harness
  mkdir -p "$findings"
  echo "== fuzz_$harness: $seconds s"
  # -rss_limit_mb: a reader taking more than 2 GB for any input is a finding too.
  if ! (cd "$findings" && "$build/tests/fuzz/fuzz_$harness" -max_total_time="$seconds" -rss_limit_mb=2048 \
        -timeout=10 -max_len=65536 -print_final_stats=1 "$corpus/$harness" 2>&1 | tail -n 25); then
    status=1
  fi
  if compgen -G "$findings/crash-*" >/dev/null || compgen -G "$findings/leak-*" >/dev/null ||
     compgen -G "$findings/timeout-*" >/dev/null || compgen -G "$findings/oom-*" >/dev/null; then
    echo "fuzz_$harness: findings in $findings"
    status=1
  fi
done
exit $status
