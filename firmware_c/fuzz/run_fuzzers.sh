#!/usr/bin/env bash
# run_fuzzers.sh BIN_DIR OUT_DIR SECONDS NAME... - run each libFuzzer harness fuzz_NAME of
# BIN_DIR for SECONDS (make test-fuzz; docs/quality.md "Fuzzing"), one after the other, at
# low priority (nice).
#
# Per harness: the committed seeds (firmware_c/fuzz/corpus/NAME, never written to) plus a
# working corpus OUT_DIR/corpus/NAME that grows from run to run; its log in OUT_DIR/logs;
# a crashing, leaking or hanging (> 10 s) input is saved in OUT_DIR/crashes/NAME/ (emptied
# when that harness runs again: copy an input out before rerunning) and the run fails.
# Prints the executions each fuzzer reached.
set -u
bin=$1 out=$2 secs=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
fail=0
rows=()
for name in "$@"; do
  exe="$bin/fuzz_$name"
  work="$out/corpus/$name" crashes="$out/crashes/$name" log="$out/logs/$name.log"
  rm -rf "$crashes"
  mkdir -p "$work" "$crashes" "$out/logs"
  extra=()
  # the application logs every parameter change and engage on stderr: keep it out of the
  # log (libFuzzer's own output and the sanitizers' reports still come through)
  [ "$name" = mav_udp ] && extra=(-close_fd_mask=2)
  nice -n 10 "$exe" -max_total_time="$secs" -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$crashes/" "${extra[@]}" "$work" "$here/corpus/$name" >"$log" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1)
  found=$(find "$crashes" -type f | wc -l)
  rows+=("$(printf '%-18s %9s executions in %s s (%s/s), %s, crashing inputs: %s' \
    "fuzz_$name" "${execs:-?}" "$secs" "$(( ${execs:-0} / secs ))" "${cov:-cov: ?}" "$found")")
  if [ "$rc" != 0 ] || [ "$found" != 0 ]; then
    fail=1
    echo "fuzz_$name: FAILED (exit $rc): input(s) in $crashes/, log $log:"
    grep -E 'ERROR|SUMMARY|invariant failed|^ *#[0-9]+ ' "$log" | head -25
    echo "  reproduce: $exe $crashes/<file>"
  fi
done
echo "== fuzzers, $secs s each =="
printf '%s\n' "${rows[@]}"
if [ "$fail" != 0 ]; then
  echo "test-fuzz: a fuzzer found a crashing input (saved under $out/crashes)"
  exit 1
fi
echo "test-fuzz: no crash"
