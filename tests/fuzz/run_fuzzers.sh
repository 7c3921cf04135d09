#!/usr/bin/env bash
# Runs every fuzz target of a libFuzzer build (GREENCAGE_FUZZ=ON) for SECONDS each, starting from
# a temporary copy of its seed corpus (new inputs never go into the tree). Builds nothing.
# Usage: tests/fuzz/run_fuzzers.sh SECONDS [BUILD_FOLDER]   (default build folder: build-fuzz)
# Every target runs; the script fails when one crashed, leaked or hung, printing the reproducer's
# path (replay it with BUILD_FOLDER/fuzz_NAME REPRODUCER).
set -euo pipefail
if [ $# -lt 1 ] || ! [[ "$1" =~ ^[0-9]+$ ]] || [ "$1" -lt 1 ]; then
  echo "usage: $0 SECONDS [BUILD_FOLDER]" >&2
  exit 2
fi
seconds=$1
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${2:-$here/../../build-fuzz}" 2>/dev/null && pwd)" || {
  echo "run_fuzzers: no build folder ${2:-build-fuzz}" >&2
  exit 2
}
list="$build/fuzz_targets.txt"
if [ ! -f "$list" ]; then
  echo "run_fuzzers: $build is not a libFuzzer build (configure it with CC=clang CXX=clang++" \
       "-DGREENCAGE_FUZZ=ON and build the target fuzzers)" >&2
  exit 2
fi

# FUZZ_SEED=N: libFuzzer's random seed (CI fixes it, so that its runs repeat the same mutations);
# unset, a new seed each run.
seed=()
[ -n "${FUZZ_SEED:-}" ] && seed=(-seed="$FUZZ_SEED")

work="$(mktemp -d "${TMPDIR:-/tmp}/greencage_fuzz.XXXXXX")"
status=0
while read -r name; do
  [ -n "$name" ] || continue
  exe="$build/fuzz_$name"
  if [ ! -x "$exe" ]; then
    echo "run_fuzzers: $exe is not built (cmake --build $build --target fuzzers)" >&2
    status=2
    break
  fi
  corpus="$work/corpus_$name"
  mkdir -p "$corpus" "$work/artifacts_$name"
  cp "$here/corpus/$name/"* "$corpus/"
  echo "run_fuzzers: fuzz_$name for $seconds s ($(ls "$corpus" | wc -l) seed inputs)"
  start=$(date +%s)
  # -timeout: one input running 25 s counts as a hang; -rss_limit_mb: 2 GB as a memory blow-up.
  if ! "$exe" -max_total_time="$seconds" -timeout=25 -rss_limit_mb=2048 -print_final_stats=1 \
       "${seed[@]}" -artifact_prefix="$work/artifacts_$name/" "$corpus" > "$work/log_$name.txt" 2>&1; then
    tail -n 60 "$work/log_$name.txt"
    for f in "$work/artifacts_$name/"*; do
      [ -e "$f" ] && echo "run_fuzzers: fuzz_$name FAILED; reproducer: $f (replay: $exe $f)"
    done
    echo "run_fuzzers: fuzz_$name FAILED; log: $work/log_$name.txt" >&2
    status=1
    continue
  fi
  grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb)' "$work/log_$name.txt" |
    tr '\n' ' ' || true
  echo "($(( $(date +%s) - start )) s, $(ls "$corpus" | wc -l) inputs in the working corpus)"
done < "$list"

if [ "$status" -eq 0 ]; then
  rm -rf "$work"
  echo "run_fuzzers: every target ran $seconds s without a crash"
else
  echo "run_fuzzers: FAILED; the working folder $work (reproducers, logs) is kept" >&2
fi
exit "$status"
