#!/usr/bin/env bash
# The project's test command (README's second command; .ci/run calls it unchanged).
#  1. installs the Debian packages (tools/install-deps.sh),
#  2. builds everything with g++ (warnings are errors) and runs every GoogleTest through ctest,
#  2a. the arm64 stage (tools/test-arm64.sh): a Release cross build for arm64, the decoder and
#     ring tests and an estimator drive under qemu-aarch64, drift compared with amd64's;
#     LINS_SKIP_ARM64=1 skips it, except in CI (CI=true), where a missing qemu fails the run.
#  3. with clang present: builds the libFuzzer targets (ASan+UBSan) and runs each for a bounded time,
#  4. builds the pipeline tests under ThreadSanitizer and runs them.
#  5. optional (LINS_ASAN_SUITE=1): the whole GoogleTest suite again under ASan+UBSan (build-asan);
#  6. optional (LINS_TSAN_SUITE=1): every pipeline and daemon test (the in-process threaded
#     pipeline with all five threads, the live daemon) under TSan, not only the ring stress tests
#     (build-tsan).
# Environment: LINS_FUZZ_SECONDS (default 20 per target), LINS_SKIP_SANITIZERS=1 to skip 3 to 6,
# LINS_JOBS (default 2), LINS_SKIP_ARM64=1 to skip 2a (not in CI), LINS_ARM64_PACKAGE=1 to also
# build and check the arm64 .deb packages in 2a.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
jobs=${LINS_JOBS:-2}

bash tools/install-deps.sh

echo "== build (g++, RelWithDebInfo)"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"$jobs"

echo "== unit, golden and end-to-end tests"
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 900

if [ "${LINS_SKIP_ARM64:-0}" = "1" ] && [ "${CI:-}" != "true" ]; then
  echo "== arm64 stage skipped (LINS_SKIP_ARM64=1)"
else
  echo "== arm64: Release cross build, tests under qemu-aarch64"
  bash tools/test-arm64.sh
fi

if [ "${LINS_SKIP_SANITIZERS:-0}" = "1" ]; then
  echo "== sanitizer and fuzz stages skipped (LINS_SKIP_SANITIZERS=1)"
  exit 0
fi

if command -v clang++ >/dev/null 2>&1; then
  echo "== fuzzers (clang, libFuzzer + ASan + UBSan)"
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DLINS_BUILD_FUZZERS=ON -DLINS_BUILD_TESTS=OFF -DLINS_BUILD_BENCHMARKS=OFF -DLINS_WERROR=OFF >/dev/null
  mapfile -t fuzzers < <(cmake --build build-fuzz --target help | sed -n 's/^\(fuzz_[A-Za-z0-9_]*\):.*/\1/p' | sort -u)
  if [ ${#fuzzers[@]} -gt 0 ]; then
    cmake --build build-fuzz -j"$jobs" --target "${fuzzers[@]}"
    # One fuzzer per core: each is single-threaded, so two run side by side in the same wall time.
    run_fuzzer() {
      local f=$1 exe corpus seeds log
      exe=$(find build-fuzz -type f -name "$f" -perm -u+x | head -1)
      corpus="build-fuzz/corpus/$f"; mkdir -p "$corpus"
      seeds=$(find tests -type d -name "${f}_corpus" | head -1)  # committed seeds, read only
      log="build-fuzz/$f.log"
      if ! "$exe" -max_total_time="${LINS_FUZZ_SECONDS:-20}" -print_final_stats=1 \
           -artifact_prefix="build-fuzz/$f-" "$corpus" $seeds >"$log" 2>&1; then
        tail -40 "$log"; echo "fuzzer $f failed (artifact in build-fuzz/)"; return 1
      fi
      echo "-- $f: ${LINS_FUZZ_SECONDS:-20} s, $(grep -E "stat::number_of_executed_units" "$log" || echo "no stats")"
    }
    pids=()
    failed=0
    for f in "${fuzzers[@]}"; do
      run_fuzzer "$f" &
      pids+=($!)
      if [ ${#pids[@]} -ge "$jobs" ]; then
        wait "${pids[0]}" || failed=1
        pids=("${pids[@]:1}")
      fi
    done
    for p in "${pids[@]}"; do wait "$p" || failed=1; done
    if [ "$failed" = 1 ]; then echo "a fuzzer failed"; exit 1; fi
  else
    echo "no fuzz targets defined"
  fi
else
  echo "== clang not found: fuzzers skipped"
fi

echo "== ThreadSanitizer: rings and pools (threaded stress tests)"
cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLINS_SANITIZE=thread \
  -DLINS_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-tsan -j"$jobs" --target pipeline_ring_test
TSAN_OPTIONS="halt_on_error=1" ctest --test-dir build-tsan -R pipeline_ring_test --output-on-failure -j1

if [ "${LINS_TSAN_SUITE:-0}" = "1" ]; then
  echo "== ThreadSanitizer: pipeline, daemon and live tests (LINS_TSAN_SUITE=1)"
  cmake --build build-tsan -j"$jobs" --target pipeline_ring_test pipeline_test estimate_fuser_test \
    daemon_alloc_test live_test linsd lins-sim lins-listen
  TSAN_OPTIONS="halt_on_error=1" ctest --test-dir build-tsan --output-on-failure -j1 --timeout 2700 \
    -R '^(pipeline_|estimate_fuser_test|daemon_alloc_test|live_test)'
fi

if [ "${LINS_ASAN_SUITE:-0}" = "1" ]; then
  echo "== AddressSanitizer + UndefinedBehaviorSanitizer: the whole suite (LINS_ASAN_SUITE=1)"
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLINS_SANITIZE=address \
    -DLINS_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-asan -j"$jobs"
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 2700
fi
echo "== all test stages passed"
