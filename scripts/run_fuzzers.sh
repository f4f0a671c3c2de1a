#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs the four libFuzzer targets of tests/fuzz for SECONDS/2 each (so the four take as long as the
# first two took at SECONDS each) on the seed corpus of tests/fuzz/corpus.
# BUILD_DIR is a build configured with -DDEMCP_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++, or a new folder
# that is configured so here (fuzz targets only); the targets are built here if needed. New inputs go
# to BUILD_DIR/fuzz/corpus/<target>, crash reproducers to BUILD_DIR/fuzz/artifacts/<target>/. Exit status 1 if any target found a problem.
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: $0 BUILD_DIR SECONDS" >&2
  exit 2
fi
source_dir=$(realpath "$(dirname "$0")/..")
if [[ ! -f "$1/CMakeCache.txt" ]]; then
  cmake -S "$source_dir" -B "$1" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DDEMCP_FUZZ=ON \
    -DDEMCP_TESTS=OFF -DDEMCP_BENCH=OFF -DDEMCP_PYTHON_MODULE=OFF
fi
build=$(realpath "$1")
seconds=$(( $2 / 2 > 0 ? $2 / 2 : 1 ))
seeds=$source_dir/tests/fuzz/corpus

cmake --build "$build" -j"$(nproc)" --target fuzz_checkpoint fuzz_config fuzz_packing_file fuzz_vtu make_checkpoint_seed
find_binary() { find "$build" -type f -name "$1" -perm -u+x | head -n 1; }

work=$build/fuzz
for name in checkpoint config packing vtu; do mkdir -p "$work/corpus/$name" "$work/artifacts/$name"; done
# The checkpoint seed is written by the current code, so it follows the current format version.
"$(find_binary make_checkpoint_seed)" "$work/corpus/checkpoint/seed_small.bin"

status=0
run() {
  local name=$1 target=$2
  shift 2
  echo "== $target: ${seconds} s"
  # stdin from /dev/null: an input whose base: names /dev/stdin must not wait for a terminal.
  if ! "$(find_binary "$target")" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$work/artifacts/$name/" "$@" \
      "$work/corpus/$name" "$seeds/$name" </dev/null; then
    echo "== $target found a problem: see $work/artifacts/$name/" >&2
    status=1
  fi
}
run checkpoint fuzz_checkpoint
run config fuzz_config -dict="$source_dir/tests/fuzz/config.dict"
run packing fuzz_packing_file -dict="$source_dir/tests/fuzz/packing.dict"
run vtu fuzz_vtu -dict="$source_dir/tests/fuzz/vtu.dict"
exit $status
