#!/usr/bin/env bash
# Builds demcp under sanitizers, each in its own build folder, and runs the unit and cli tests there
# (cli: determinism on 1 and 2 threads, resume, SIGKILL, bad input); any report stops the test that
# made it and fails the script. Left out: the physics tests (labels physics and long: minutes each
# under ASan, e.g. LatticeElastic.T1 420 s against 6 s in Release; long ones not even built), soak,
# Cli.ManyBodyFit* (a many-body fit and a probe, about a minute in Release) and
# Cli.EveryExampleConfigRuns (it packs every example's specimen, the 50 000-element benchmark's too:
# the largest entry of the address build's CTest cost data, 248 s; the Release suite runs it).
#   address: AddressSanitizer + UndefinedBehaviorSanitizer (GCC) in build-asan/.
#   thread:  ThreadSanitizer (clang, LLVM's libomp with its Archer tool) in build-tsan/: the tests
#            that run code on several threads (below).
# Usage: scripts/test_sanitizers.sh [address|thread]... (default: both)
set -euo pipefail
cd "$(dirname "$0")/.."
kinds=("$@")
[ ${#kinds[@]} -eq 0 ] && kinds=(address thread)
jobs=$(nproc)
# -O2 (Eigen is slow without inlining), line tables only (-g1: readable stacks, a quicker build),
# assertions on (no NDEBUG).
common=(-DCMAKE_BUILD_TYPE=Sanitize "-DCMAKE_CXX_FLAGS_SANITIZE=-O2 -g1" -DDEMCP_BENCH=OFF -DDEMCP_LONG_TESTS=OFF
        -DDEMCP_PYTHON_MODULE=OFF)
skip=(-E '^Cli\.ManyBodyFit|^Cli\.EveryExampleConfigRuns$')

for kind in "${kinds[@]}"; do
  case "$kind" in
    address)
      # Only the unit and cli tests are built: they are the ones run here.
      cmake -S . -B build-asan "${common[@]}" -DDEMCP_SANITIZE=address,undefined "-DDEMCP_TEST_LABELS=unit;cli"
      cmake --build build-asan -j"$jobs"
      ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:strict_string_checks=1 \
      UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
        ctest --test-dir build-asan --output-on-failure -j"$jobs" -L 'unit|cli' "${skip[@]}"
      ;;
    thread)
      # GCC's libgomp is not built with ThreadSanitizer, which then reports its barriers and reductions
      # as races (two false reports on a race-free parallel loop here). LLVM's libomp announces its
      # synchronisation to TSan through the OMPT tool Archer (libarcher, package libomp-dev), so the
      # OpenMP code is checked as it runs in production, threads and all.
      archer=$(find /usr/lib/llvm-*/lib -name libarcher.so 2>/dev/null | sort -V | tail -n 1)
      if [ -z "$archer" ]; then
        echo "test_sanitizers.sh: libarcher.so not found (apt-get install libomp-dev)" >&2
        exit 1
      fi
      # Only code that runs on several threads can race. The step's loops go parallel above 4 096
      # items, which the cli tests reach (6 000-element runs on 1 and 2 threads, VTU fields) and,
      # for the many-body stage, ManyBodyPipeline.OneAndTwoThreadsGiveTheSameBits (5 324 elements);
      # grain assignment is always parallel (test_grains). The other unit tests run serial code
      # only, so they are not built here (ctest leaves out what is not built when it filters by label).
      cmake -S . -B build-tsan "${common[@]}" -DCMAKE_CXX_COMPILER=clang++ -DDEMCP_SANITIZE=thread
      cmake --build build-tsan -j"$jobs" --target demcp test_cli test_manybody_pipeline test_grains
      OMP_TOOL_LIBRARIES="$archer" \
      TSAN_OPTIONS="halt_on_error=1 ignore_noninstrumented_modules=1 second_deadlock_stack=1" \
        ctest --test-dir build-tsan --output-on-failure -j"$jobs" -L 'unit|cli' "${skip[@]}"
      OMP_TOOL_LIBRARIES="$archer" \
      TSAN_OPTIONS="halt_on_error=1 ignore_noninstrumented_modules=1 second_deadlock_stack=1" \
        ctest --test-dir build-tsan --output-on-failure -R '^ManyBodyPipeline\.OneAndTwoThreadsGiveTheSameBits$'
      ;;
    *)
      echo "usage: $0 [address|thread]..." >&2
      exit 2
      ;;
  esac
done
