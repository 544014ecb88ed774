#!/usr/bin/env bash
# libFuzzer campaigns of the fuzz/ targets (clang). One fuzzing process at a time, whatever the
# cores.
#
#   bash scripts/fuzz.sh                       # every target: 10^7 executions each (parsers),
#                                              # 1 hour for pipeline_fuzzer
#   bash scripts/fuzz.sh scenario_fuzzer       # one target (names: fuzz/*_fuzzer.cc)
#   FUZZ_RUNS=100000 bash scripts/fuzz.sh set_fuzzer
#   FUZZ_SECONDS=600 bash scripts/fuzz.sh pipeline_fuzzer
#   FUZZ_ASAN=1 bash scripts/fuzz.sh ...       # the campaign itself in the ASan build
#   bash scripts/fuzz.sh --ci                  # CI: replay every seed corpus, then fuzz each
#                                              # target for FUZZ_CI_SECONDS (default 15 s)
#   bash scripts/fuzz.sh --merge TARGET        # add the campaign's new coverage to the seed
#                                              # corpus in the repository (fuzz/corpus/NAME)
#
# Two builds. build-asan/ (scripts/sanitize.sh: ASan + UBSan + float-cast-overflow, -O1) runs
# --ci and the replays. A campaign fuzzes in build-fuzz/ (clang -O3, UBSan + float-cast-overflow,
# no ASan: HANDY_SANITIZE_UNDEFINED), which runs 3 to 5 times as many inputs a second, and then
# replays every input of the corpus it grew under build-asan/, so each input that reached new
# code is also checked for memory errors and leaks. (FUZZ_ASAN=1 fuzzes in build-asan/ itself.)
#
# A campaign keeps its corpus in CAMPAIGN/fuzz-corpus/NAME (seeded from fuzz/corpus/NAME) and its
# log in CAMPAIGN/fuzz-logs/NAME.log (CAMPAIGN: build-fuzz, or build-asan with FUZZ_ASAN=1); a
# crash, leak, timeout (hang: -timeout, 10 s) or unexpected exception stops the target, writes
# the input to CAMPAIGN/fuzz-artifacts/ and makes the script exit 1. Replay one with:
# build-asan/fuzz/NAME CAMPAIGN/fuzz-artifacts/FILE
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${SANITIZE_BUILD_DIR:-build-asan}
MODE=campaign
if [ "${1:-}" = "--ci" ]; then MODE=ci; shift; fi
if [ "${1:-}" = "--merge" ]; then MODE=merge; shift; fi
ALL=$(ls fuzz/*_fuzzer.cc | xargs -n1 basename | sed 's/\.cc$//')
TARGETS=${*:-$ALL}

SANITIZE_SCOPE=${SANITIZE_SCOPE:-fuzz} SANITIZE_BUILD_ONLY=1 SANITIZE_BUILD_DIR="$BUILD" \
  bash scripts/sanitize.sh
CAMPAIGN=$BUILD
if [ "$MODE" = campaign ] && [ "${FUZZ_ASAN:-0}" != 1 ]; then
  CAMPAIGN=${FUZZ_BUILD_DIR:-build-fuzz}
  cmake -S . -B "$CAMPAIGN" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release \
    -DHANDY_ASSERTS=ON -DHANDY_SANITIZE_UNDEFINED=ON -DHANDY_BUILD_FUZZERS=ON \
    -DHANDY_BUILD_BENCHMARKS=OFF -DHANDY_BUILD_PYTHON=OFF -DHANDY_BUILD_EXAMPLES=OFF >/dev/null
  # shellcheck disable=SC2086
  cmake --build "$CAMPAIGN" -j "$(nproc)" --target $ALL
fi
mkdir -p "$CAMPAIGN/fuzz-artifacts" "$CAMPAIGN/fuzz-logs" "$CAMPAIGN/fuzz-corpus" "$BUILD/fuzz-artifacts"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
FLAGS=(-dict=fuzz/handy.dict -max_len=4096 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1)
COMMON=("${FLAGS[@]}" -artifact_prefix="$CAMPAIGN/fuzz-artifacts/")

failed=0
for t in $TARGETS; do
  name=${t%_fuzzer}
  exe="$CAMPAIGN/fuzz/$t"
  seeds="fuzz/corpus/$name"
  [ -x "$exe" ] || { echo "fuzz: no target $t (fuzz/${t}.cc)"; exit 2; }
  log="$CAMPAIGN/fuzz-logs/$name.log"
  case $MODE in
    ci)
      # Replay: every seed once (a crash there is a regression of a fixed finding).
      if ! "$exe" "${COMMON[@]}" -runs=0 "$seeds" >"$log" 2>&1; then
        echo "fuzz: $t failed on its seed corpus ($log):"; tail -40 "$log"; failed=1; continue
      fi
      new=$(mktemp -d)
      if ! "$exe" "${COMMON[@]}" -max_total_time="${FUZZ_CI_SECONDS:-15}" "$new" "$seeds" \
        >>"$log" 2>&1; then
        echo "fuzz: $t found a failure ($log):"; tail -40 "$log"; failed=1
      fi
      rm -rf "$new"
      ;;
    campaign)
      corpus="$CAMPAIGN/fuzz-corpus/$name"
      mkdir -p "$corpus"
      if [ "$t" = pipeline_fuzzer ]; then
        budget=(-max_total_time="${FUZZ_SECONDS:-3600}")
      elif [ -n "${FUZZ_SECONDS:-}" ]; then
        budget=(-max_total_time="$FUZZ_SECONDS")
      else
        budget=(-runs="${FUZZ_RUNS:-10000000}")
      fi
      echo "fuzz: $t ${budget[*]} (log $log)"
      start=$(date +%s)
      if ! "$exe" "${COMMON[@]}" "${budget[@]}" "$corpus" "$seeds" >"$log" 2>&1; then
        echo "fuzz: $t found a failure:"; tail -40 "$log"; failed=1
      fi
      execs=$(grep -ho 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
      echo "fuzz: $t: ${execs:-?} executions in $(( $(date +%s) - start )) s," \
        "corpus $(ls "$corpus" | wc -l) inputs"
      if [ "$CAMPAIGN" != "$BUILD" ]; then
        # Every input of the grown corpus once more under ASan + UBSan (-runs=0: the corpus is
        # read and each input run once, the first report stops it).
        if ! "$BUILD/fuzz/$t" "${FLAGS[@]}" -artifact_prefix="$BUILD/fuzz-artifacts/" -runs=0 \
          "$corpus" "$seeds" >"$log.asan" 2>&1; then
          echo "fuzz: $t: an input of the corpus fails under ASan ($log.asan):"
          tail -40 "$log.asan"; failed=1
        else
          replayed=$(grep -ho 'stat::number_of_executed_units: *[0-9]*' "$log.asan" | grep -o '[0-9]*$')
          echo "fuzz: $t: the corpus replayed under ASan + UBSan: ${replayed:-?} inputs, 0 reports"
        fi
      fi
      ;;
    merge)
      corpus="${FUZZ_BUILD_DIR:-build-fuzz}/fuzz-corpus/$name"  # the last campaign's
      [ -d "$corpus" ] || corpus="$BUILD/fuzz-corpus/$name"    # (or one run with FUZZ_ASAN=1)
      "$exe" "${COMMON[@]}" -merge=1 "$seeds" "$corpus" >"$log.merge" 2>&1
      echo "fuzz: $t: seed corpus now $(ls "$seeds" | wc -l) inputs"
      ;;
  esac
done
exit $failed
