#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the libFuzzer targets of tests/fuzz in the sanitizer build (build/asan: clang,
# AddressSanitizer, UndefinedBehaviorSanitizer) and runs each for SECONDS seconds (default 60), side
# by side:
#   fuzz_choreography  the choreography reader and validation (samba-choreo steady's input)
#   fuzz_frames        the result reader (samba-choreo steadiness's input) and the steadiness error
#   fuzz_link          the WebAssembly module's reader of a file or link's text (readChoreographyText)
# Seeds: the web examples and their results (build-scripts/fuzz-seeds.mjs) and the tests' bad inputs
# (tests/fuzz/seeds/bad). Inputs found to reach new code are kept in build/fuzz/corpus/TARGET, so a
# later run goes on from there; a crash, a sanitizer report or a failed check stops that target's run
# with the input saved as build/fuzz/artifacts/TARGET-crash-*, and the script fails. Each run's
# figures (executions, coverage) are in build/fuzz/TARGET.log and summed up on standard output.
#
#   build-scripts/fuzz.sh [SECONDS [TARGET...]]      (every target when none is named)
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-60}
targets=(fuzz_choreography fuzz_frames fuzz_link)
if [ $# -gt 1 ]; then targets=("${@:2}"); fi
for target in "${targets[@]}"; do
  case $target in
    fuzz_choreography | fuzz_frames | fuzz_link) ;;
    *) echo "fuzz.sh: no fuzz target $target (fuzz_choreography, fuzz_frames, fuzz_link)" >&2; exit 2 ;;
  esac
done

cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_CXX_COMPILER=clang++ -DSAMBA_SANITIZE=ON >/dev/null
cmake --build build/asan -j2 --target "${targets[@]}" samba-choreo

# The example seeds are made with the WebAssembly module's rules (quick when it is up to date).
bash build-scripts/build-wasm.sh >/dev/null
seeds=build/fuzz/seeds
node build-scripts/fuzz-seeds.mjs build/asan/samba-choreo "$seeds"
mkdir -p build/fuzz/artifacts

# Runs one target; its figures, or the end of its log, on standard output or error.
fuzz() {
  local target=$1 inputs
  case $target in
    fuzz_choreography) inputs=("$seeds/examples" "$seeds/results" tests/fuzz/seeds/bad) ;;
    fuzz_frames) inputs=("$seeds/results" tests/fuzz/seeds/bad) ;;
    fuzz_link) inputs=("$seeds/examples" tests/fuzz/seeds/bad) ;;
  esac
  local corpus=build/fuzz/corpus/$target
  mkdir -p "$corpus"
  local log=build/fuzz/$target.log
  # -max_len 16384: room for every seed and for a few hundred dancers; -timeout: an input that takes
  # longer than 10 s counts as a hang.
  if ! "build/asan/tests/fuzz/$target" -max_total_time="$seconds" -max_len=16384 -timeout=10 -rss_limit_mb=2048 \
      -dict=tests/fuzz/json.dict -print_final_stats=1 -artifact_prefix="build/fuzz/artifacts/$target-" \
      "$corpus" "${inputs[@]}" >"$log" 2>&1; then
    tail -n 40 "$log" >&2
    echo "fuzz.sh: $target failed; the input is in build/fuzz/artifacts/ (log: $log)" >&2
    return 1
  fi
  local executions coverage
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  coverage=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$log" | tail -n 1)
  echo "fuzz.sh: $target: $executions executions in ${seconds} s, $coverage, corpus $(ls "$corpus" | wc -l) inputs, no crash"
}

# The targets side by side (each is one process on one core); any failing fails the script.
pids=()
for target in "${targets[@]}"; do
  fuzz "$target" &
  pids+=($!)
done
failed=0
for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
exit "$failed"
