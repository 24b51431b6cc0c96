#!/usr/bin/env bash
# Fuzzes every loader target of tests/fuzz/targets with libFuzzer (clang, ASan + UBSan, coverage of
# the whole engine) for SECONDS each (default 60); docs/hardening.md has the results of the last run.
#
# usage: scripts/fuzz.sh [SECONDS] [TARGET ...]       (default: 60 s, every target)
# env:   FUZZ_DIR (build/fuzz), JOBS (nproc), FUZZ_TIMEOUT (10 s per input = a hang),
#        FUZZ_RSS_MB (2048), FUZZ_MAX_LEN (65536)
#
# Each target starts from its seed corpus tests/fuzz/corpus/NAME (read only) and keeps what it
# learns in FUZZ_DIR/corpus/NAME. A crash, hang, leak, sanitizer report or "fuzz finding" stops
# that target and leaves the input as FUZZ_DIR/artifacts/NAME/crash-* (or timeout-*, leak-*, oom-*);
# reproduce with FUZZ_DIR/fuzz_NAME FILE, fix the loader, and copy the input into
# tests/fuzz/corpus/NAME/ (name it crash-WHAT) so the corpus replay test keeps it fixed.
# Exit status: 0 if no target found anything, 1 otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-60}
shift || true
FUZZ_DIR=${FUZZ_DIR:-build/fuzz}
JOBS=${JOBS:-$(nproc)}
FUZZ_TIMEOUT=${FUZZ_TIMEOUT:-10}
FUZZ_RSS_MB=${FUZZ_RSS_MB:-2048}
FUZZ_MAX_LEN=${FUZZ_MAX_LEN:-65536}

./scripts/setup.sh fuzz  # clang and libFuzzer, when missing
command -v clang++ >/dev/null || { echo "fuzz: clang++ is missing (apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }

cmake -S . -B "$FUZZ_DIR" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
  "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g" "-DCMAKE_C_FLAGS_DEBUG=-O1 -g" -DTACTUS_SANITIZE=address -DTACTUS_BUILD_FUZZ=ON \
  -DTACTUS_BUILD_TESTS=OFF -DTACTUS_BUILD_APP=OFF -DTACTUS_BUILD_BENCH=OFF >/dev/null
cmake --build "$FUZZ_DIR" -j "$JOBS" --target tactus_fuzz_targets

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for f in tests/fuzz/targets/*.cpp; do targets+=("$(basename "$f" .cpp)"); done
fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=()
summary="$FUZZ_DIR/summary.txt"
: >"$summary"
for t in "${targets[@]}"; do
  exe="$FUZZ_DIR/tests/fuzz/fuzz_$t"
  [ -x "$exe" ] || { echo "fuzz: no target '$t' (tests/fuzz/targets/$t.cpp)" >&2; exit 2; }
  work="$FUZZ_DIR/corpus/$t"
  art="$FUZZ_DIR/artifacts/$t"
  mkdir -p "$work" "$art"
  dict=()
  [ -f "tests/fuzz/dict/$t.dict" ] && dict=("-dict=tests/fuzz/dict/$t.dict")
  log="$FUZZ_DIR/$t.log"
  echo "fuzz: $t for ${seconds}s (log $log)"
  set +e
  "$exe" "$work" "tests/fuzz/corpus/$t" "${dict[@]}" -max_total_time="$seconds" -timeout="$FUZZ_TIMEOUT" \
    -rss_limit_mb="$FUZZ_RSS_MB" -max_len="$FUZZ_MAX_LEN" -artifact_prefix="$art/" -print_final_stats=1 >"$log" 2>&1
  rc=$?
  set -e
  # (|| true: a target that fails on a seed input prints no coverage line, and under pipefail the
  # empty grep would end the whole run instead of recording the finding)
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1 || true)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || true)
  line="$t: exit $rc, ${runs:-?} runs, coverage ${cov:-?} edges, corpus $(ls "$work" | wc -l) files"
  if [ $rc -ne 0 ]; then
    failed+=("$t")
    line="$line -- FINDING: $(ls "$art" | head -3 | tr '\n' ' ')"
    grep -m3 -E 'ERROR: |fuzz finding|runtime error|SUMMARY' "$log" | sed 's/^/    /' || true
  fi
  echo "  $line"
  echo "$line" >>"$summary"
done
echo "fuzz: summary in $summary"
if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz: findings in: ${failed[*]}" >&2
  exit 1
fi
