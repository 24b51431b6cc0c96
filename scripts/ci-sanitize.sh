#!/usr/bin/env bash
# The sanitizer stages of CI: `make test` runs both after the release suite (docs/hardening.md has
# what each covers, what it costs and the measurements behind these choices).
#
#   asan  AddressSanitizer + UndefinedBehaviorSanitizer build in $ASAN_DIR of the libraries
#         (algorithms, engine, CLI), tactus-headless, the test programs of tests/algorithms,
#         tests/engine, tests/headless and tests/threaded except those labelled `long` or `no-asan`
#         or named in the CMake list TACTUS_ASAN_SKIP (target tactus_tests_sanitize), and the fuzz
#         corpus replays; then ctest there without the tests labelled `slow`, `long`, `no-asan`
#         and without the slow single tests of ASAN_GTEST_EXCLUDE below (each module stays covered).
#   tsan  ThreadSanitizer build in $TSAN_DIR of the libraries and the programs labelled `threaded`
#         (target tactus_tests_threaded; no CLI), and ctest -L threaded there without the tests of
#         TSAN_EXCLUDE and TSAN_GTEST_EXCLUDE (empty now).
#
# usage: scripts/ci-sanitize.sh [asan|tsan|all]      (default all)
# env:   JOBS (default nproc), ASAN_DIR (build/san-asan), TSAN_DIR (build/san-tsan),
#        SAN_CC / SAN_CXX (default clang / clang++; gcc / g++ work too, only slower to build),
#        ASAN_CTEST_ARGS / TSAN_CTEST_ARGS (replace the default selection), CTEST_TIMEOUT (900 s)
#
# Compiler: clang (scripts/setup.sh installs it): 15 to 25 % less CPU per file than gcc here.
# -O1 with line tables only (-gline-tables-only; -g1 with gcc) for file:line in the reports; -O0
# only for the CLI test programs and the corpus replays (CMake TACTUS_SANITIZE_O0_REGEX). Not -O0
# for the in-process test programs, although cheaper to compile: their out-of-line Eigen
# instantiations win at link time over the libraries' -O1 ones and made Eigen-heavy tests 50 times
# slower. No unity build: it saved little on the algorithms library and breaks on any two file-local
# names that happen to be equal (docs/hardening.md "Cost" has the figures).
#
# A test program joins a label with a line "// tactus-test-labels: threaded" (or slow, long,
# no-asan) in one of its sources; everything else is picked up as it is added.
set -euo pipefail
cd "$(dirname "$0")/.."

what=${1:-all}
JOBS=${JOBS:-$(nproc)}
ASAN_DIR=${ASAN_DIR:-build/san-asan}
TSAN_DIR=${TSAN_DIR:-build/san-tsan}
SAN_CC=${SAN_CC:-clang}
SAN_CXX=${SAN_CXX:-clang++}
CTEST_TIMEOUT=${CTEST_TIMEOUT:-900}

# Single tests left out of the ASan run: the slowest there, each a longer run of code that faster
# tests of the same module exercise under ASan as well (docs/hardening.md lists what covers what).
# The programs labelled `one-process` (scraping, scrape_control, inhand_actions, the studio's
# learning) are one ctest test each, so their left-out tests are a GoogleTest filter
# (TACTUS_GTEST_EXCLUDE, patterns joined by ':'); their suite fixture is built once per program,
# which is what made the others too slow to keep before.
ASAN_EXCLUDE=(
  'SensorCli.FitOfASynthesisedLogRecoversTheKnownSensor'  # 300 s under ASan: algorithms_sensor_fit's fits (SensorFit.*)
  'HoldSceneTool'  # 61 simulated s per scene: PadTorsion.*, HoldTool.* (the same grip, 10 s) run under ASan
)
ASAN_GTEST_EXCLUDE=(
  'Scraping.LearningBeatsZeroFeedbackOnTheElevatedTable'  # learning: ThreadedLearning.*, ScrapingCli
  'Scraping.LearningGivesTheSameBytesOnOneOrTwoThreads'   # ThreadedLearning.EpisodesOnTwoThreads...
  'Scraping.VotingAlignmentLocalizesEachFirstImage*'      # voting: tests/headless/localize, localization replay
  'ArmTasks.LearningOnTheArmBeatsNoFeedbackOnTheElevatedTable'  # 50 arm episodes: RobotCli.TeachBuildLearnWithTheArm
)
# Under TSan nothing is left out now that InHandActions builds its fixture once.
TSAN_EXCLUDE=()
TSAN_GTEST_EXCLUDE=()
join_re() { local IFS='|'; printf '%s' "$*"; }
join_filter() { local IFS=':'; printf '%s' "$*"; }
asan_exclude_re=_NOT_BUILT\$
if [ ${#ASAN_EXCLUDE[@]} -gt 0 ]; then asan_exclude_re="$asan_exclude_re|$(join_re "${ASAN_EXCLUDE[@]}")"; fi
ASAN_CTEST_ARGS=${ASAN_CTEST_ARGS:--LE slow|long|no-asan -E $asan_exclude_re}
TSAN_CTEST_ARGS=${TSAN_CTEST_ARGS:--L threaded${TSAN_EXCLUDE:+ -E $(join_re "${TSAN_EXCLUDE[@]}")}}

stamp() { printf '[%s] sanitize: %s\n' "$(date +%H:%M:%S)" "$*"; }

if ! command -v "$SAN_CXX" >/dev/null 2>&1 || ! command -v "$SAN_CC" >/dev/null 2>&1; then
  echo "sanitize: $SAN_CXX / $SAN_CC not found (scripts/setup.sh installs clang; or SAN_CC=gcc SAN_CXX=g++)" >&2
  exit 2
fi
case "$("$SAN_CXX" --version 2>/dev/null | head -n1)" in
  *clang*) dbg="-O1 -gline-tables-only" ;;
  *) dbg="-O1 -g1" ;;
esac
common=(-DCMAKE_BUILD_TYPE=Debug "-DCMAKE_C_COMPILER=$SAN_CC" "-DCMAKE_CXX_COMPILER=$SAN_CXX"
        "-DCMAKE_CXX_FLAGS_DEBUG=$dbg" "-DCMAKE_C_FLAGS_DEBUG=$dbg"
        -DTACTUS_BUILD_APP=OFF -DTACTUS_BUILD_BENCH=OFF -DTACTUS_BUILD_TESTS=ON)

# Reports abort the test (UBSan is also built with -fno-sanitize-recover); the CLI processes the
# tests start inherit the same options.
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}
# Reports inside uninstrumented Debian libraries that are not ours (each entry says why).
TSAN_OPTIONS="$TSAN_OPTIONS:suppressions=$PWD/scripts/tsan-suppressions.txt"
# llvm-14 (scripts/setup.sh) has the symbolizer outside PATH unless Debian's `llvm` is installed.
if ! command -v llvm-symbolizer >/dev/null 2>&1 && [ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]; then
  export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
  export TSAN_SYMBOLIZER_PATH=$ASAN_SYMBOLIZER_PATH UBSAN_SYMBOLIZER_PATH=$ASAN_SYMBOLIZER_PATH
fi

# The tests run with address-space randomization off where the system allows it: the sanitizer
# runtimes of clang 14 / gcc 12 can fail to map their shadow memory on kernels with more mmap
# randomization bits (vm.mmap_rnd_bits = 32), which would make CI depend on the machine.
norandom=()
if setarch "$(uname -m)" -R true >/dev/null 2>&1; then
  norandom=(setarch "$(uname -m)" -R)
fi

run_ctest() {  # dir, selection args...
  local dir=$1
  shift
  # shellcheck disable=SC2068
  "${norandom[@]}" ctest --test-dir "$dir" --output-on-failure -j "$JOBS" --timeout "$CTEST_TIMEOUT" --no-tests=error $@
}

run_asan() {
  stamp "configure $ASAN_DIR ($SAN_CXX, address,undefined, $dbg)"
  cmake -S . -B "$ASAN_DIR" "${common[@]}" -DTACTUS_SANITIZE=address \
    "-DTACTUS_GTEST_EXCLUDE=$(join_filter "${ASAN_GTEST_EXCLUDE[@]}")" >/dev/null
  stamp "build $ASAN_DIR (target tactus_tests_sanitize)"
  cmake --build "$ASAN_DIR" -j "$JOBS" --target tactus_tests_sanitize
  stamp "test $ASAN_DIR ($ASAN_CTEST_ARGS)"
  # shellcheck disable=SC2086
  run_ctest "$ASAN_DIR" $ASAN_CTEST_ARGS
}

run_tsan() {
  stamp "configure $TSAN_DIR ($SAN_CXX, thread, $dbg)"
  cmake -S . -B "$TSAN_DIR" "${common[@]}" -DTACTUS_SANITIZE=thread \
    "-DTACTUS_GTEST_EXCLUDE=$(join_filter "${TSAN_GTEST_EXCLUDE[@]}")" >/dev/null
  stamp "build $TSAN_DIR (programs labelled threaded)"
  cmake --build "$TSAN_DIR" -j "$JOBS" --target tactus_tests_threaded
  stamp "test $TSAN_DIR ($TSAN_CTEST_ARGS)"
  # shellcheck disable=SC2086
  run_ctest "$TSAN_DIR" $TSAN_CTEST_ARGS
}

case "$what" in
  asan) run_asan ;;
  tsan) run_tsan ;;
  all) run_asan; run_tsan ;;
  *) echo "usage: $0 [asan|tsan|all]" >&2; exit 2 ;;
esac
stamp "done ($what)"
