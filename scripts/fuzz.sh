#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, ASan + UBSan + LeakSanitizer) and runs each on its
# committed seed corpus, then prints a Markdown table: executions, seconds, crashes, peak RSS.
#   scripts/fuzz.sh [SECONDS_PER_TARGET]     smoke run (default 10 s each)
#   FUZZ_RUNS=1000000 scripts/fuzz.sh        at least that many executions per target
#   FUZZ_TARGETS="native view_file" ...      only these targets (default: every fuzz_* built)
# The targets are those of tests/fuzz/CMakeLists.txt. New inputs go to a scratch corpus under
# build/fuzz/corpus (the committed seeds stay small); a crash, leak, timeout (> 10 s for one
# input) or allocation above 512 MB leaves its input in build/fuzz/artifacts/ and makes the
# script exit 1. Logs: build/fuzz/logs/<target>.log.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-10}
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
bin=build/fuzz/tests/fuzz
if [ -n "${FUZZ_TARGETS:-}" ]; then
  read -r -a targets <<<"$FUZZ_TARGETS"
else
  mapfile -t targets < <(find "$bin" -maxdepth 1 -type f -executable -name 'fuzz_*' -printf '%f\n' |
    sed 's/^fuzz_//' | sort)
fi
mkdir -p build/fuzz/artifacts build/fuzz/logs
failed=0
table="| target | executions | seconds | crashes | peak RSS (MB) | new corpus units |\n|---|---:|---:|---:|---:|---:|\n"
for target in "${targets[@]}"; do
  work=build/fuzz/corpus/$target
  seeds=tests/fuzz/corpus/$target
  [ -d "$seeds" ] || { echo "no seed corpus $seeds" >&2; exit 1; }
  mkdir -p "$work"
  args=(-max_len=4096 -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=512 -print_final_stats=1
    -artifact_prefix="build/fuzz/artifacts/$target-")
  if [ -n "${FUZZ_RUNS:-}" ]; then args+=(-runs="$FUZZ_RUNS"); else args+=(-max_total_time="$seconds"); fi
  log=build/fuzz/logs/$target.log
  echo "== fuzz_$target"
  start=$(date +%s.%N)
  status=0
  "$bin/fuzz_$target" "${args[@]}" "$work" "$seeds" >"$log" 2>&1 || status=$?
  end=$(date +%s.%N)
  runs=$(grep -oP 'stat::number_of_executed_units:\s+\K[0-9]+' "$log" || echo "?")
  rss=$(grep -oP 'stat::peak_rss_mb:\s+\K[0-9]+' "$log" || echo "?")
  units=$(grep -oP 'stat::new_units_added:\s+\K[0-9]+' "$log" || echo "?")
  crashes=0
  if [ "$status" -ne 0 ]; then
    crashes=1
    failed=1
    grep -E "ERROR|SUMMARY|Test unit written" "$log" | head -5 >&2 || true
  fi
  elapsed=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }')
  table+="| $target | $runs | $elapsed | $crashes | $rss | $units |\n"
done
printf '\n%b' "$table"
exit "$failed"
