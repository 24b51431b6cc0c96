#!/usr/bin/env bash
# The sanitizer stages of CI (`make test` runs them after the release suite; docs/hardening.md has
# what each covers and what it costs):
#
#   asan  AddressSanitizer + UndefinedBehaviorSanitizer build (gcc, -O1 -g1, assertions on; no app,
#         renderer or benchmarks) in $ASAN_DIR of the libraries, tactus-headless, every test program
#         of tests/algorithms, tests/engine and tests/headless except those labelled `long` or
#         `no-asan` or named in the CMake list TACTUS_ASAN_SKIP (target tactus_tests_sanitize), and
#         the fuzz corpus replays; then ctest there
#         without the tests labelled `slow`, `long` or `no-asan`.
#   tsan  ThreadSanitizer build in $TSAN_DIR of the programs labelled `threaded` (target
#         tactus_tests_threaded, which also builds the libraries and tactus-headless), and ctest -L
#         threaded there.
#
# usage: scripts/ci-sanitize.sh [asan|tsan|all]      (default all)
# env:   JOBS (default nproc), ASAN_DIR (build/asan), TSAN_DIR (build/tsan),
#        ASAN_CTEST_ARGS (default "-LE slow|long|no-asan -E _NOT_BUILT$": programs left out of the
#        build leave a placeholder test without labels), CTEST_TIMEOUT (default 900 s per test)
#
# A test program joins a label with a line "// tactus-test-labels: threaded" (or slow, long,
# no-asan) in one of its sources; everything else is picked up as it is added. -g1 (line tables
# only) keeps file:line in the reports at a third less compile time than -g.
set -euo pipefail
cd "$(dirname "$0")/.."

what=${1:-all}
JOBS=${JOBS:-$(nproc)}
ASAN_DIR=${ASAN_DIR:-build/asan}
TSAN_DIR=${TSAN_DIR:-build/tsan}
ASAN_CTEST_ARGS=${ASAN_CTEST_ARGS:--LE slow|long|no-asan -E _NOT_BUILT$}
CTEST_TIMEOUT=${CTEST_TIMEOUT:-900}

common=(-DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1" "-DCMAKE_C_FLAGS_DEBUG=-O1 -g1"
        -DTACTUS_BUILD_APP=OFF -DTACTUS_BUILD_BENCH=OFF -DTACTUS_BUILD_TESTS=ON)

stamp() { printf '[%s] sanitize: %s\n' "$(date +%H:%M:%S)" "$*"; }

# Reports abort the test (UBSan is also built with -fno-sanitize-recover); the CLI processes the
# tests start inherit the same options.
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}

run_asan() {
  stamp "configure $ASAN_DIR (address,undefined)"
  cmake -S . -B "$ASAN_DIR" "${common[@]}" -DTACTUS_SANITIZE=address >/dev/null
  stamp "build $ASAN_DIR (target tactus_tests_sanitize)"
  cmake --build "$ASAN_DIR" -j "$JOBS" --target tactus_tests_sanitize
  stamp "test $ASAN_DIR ($ASAN_CTEST_ARGS)"
  # shellcheck disable=SC2086
  ctest --test-dir "$ASAN_DIR" --output-on-failure -j "$JOBS" --timeout "$CTEST_TIMEOUT" $ASAN_CTEST_ARGS --no-tests=error
}

run_tsan() {
  stamp "configure $TSAN_DIR (thread)"
  cmake -S . -B "$TSAN_DIR" "${common[@]}" -DTACTUS_SANITIZE=thread >/dev/null
  stamp "build $TSAN_DIR (programs labelled threaded)"
  cmake --build "$TSAN_DIR" -j "$JOBS" --target tactus_tests_threaded
  stamp "test $TSAN_DIR (-L threaded)"
  ctest --test-dir "$TSAN_DIR" --output-on-failure -j "$JOBS" --timeout "$CTEST_TIMEOUT" -L threaded --no-tests=error
}

case "$what" in
  asan) run_asan ;;
  tsan) run_tsan ;;
  all) run_asan; run_tsan ;;
  *) echo "usage: $0 [asan|tsan|all]" >&2; exit 2 ;;
esac
stamp "done ($what)"
