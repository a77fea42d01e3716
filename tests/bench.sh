#!/bin/sh
# bench.sh -- `make bench`: every benchmark, then their goals as one table.
#
# The planner's bench (tests/prolog/bench.pl) and each part's `make
# bench` (calc, micc, rvg-c) print their figures as they always have;
# each figure that has a goal (issue 11) is also printed as one row,
#     goal | what | figure | baseline and its figure | ratio | target | met
# with its baseline measured in the same run.  This script collects the
# rows and prints them last as a Markdown table, headed with the date,
# the machine and its load, so docs/bench.md can keep it as printed.
# A benchmark that fails stops the run with its status.
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
SWIPL=${SWIPL:-swipl}
MAKE=${MAKE:-make}
LOG=$(mktemp "${TMPDIR:-/tmp}/rvg-bench.XXXXXX") || exit 1
OUT=$(mktemp "${TMPDIR:-/tmp}/rvg-bench-step.XXXXXX") || exit 1
trap 'rm -f "$LOG" "$OUT"' EXIT INT TERM
LOAD0=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)

step() {
    "$@" > "$OUT" 2>&1
    rc=$?
    cat "$OUT"
    cat "$OUT" >> "$LOG"
    if [ "$rc" -ne 0 ]; then
        echo "bench: '$*' failed with status $rc" >&2
        exit "$rc"
    fi
}

cd "$ROOT" || exit 1
step "$SWIPL" -q -g main -t halt tests/prolog/bench.pl
for p in calc micc rvg-c; do
    step "$MAKE" -s --no-print-directory -C "$p" bench
done

CPU=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -1)
echo
echo "## make bench, $(date -u '+%Y-%m-%d %H:%M UTC')"
echo
echo "Machine: $(nproc 2>/dev/null || echo '?') cores, ${CPU:-unknown CPU}; load average $LOAD0 at the start, $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null) at the end."
echo
echo "| goal | figure | baseline (same run) | ratio | target | status |"
echo "|---|---|---|---|---|---|"
# micc's bench runs calc's kinematics bench again: each goal once, the first
grep '^goal | ' "$LOG" | awk -F' [|] ' '!seen[$2]++' > "$OUT"
sed 's/^goal | //; s/^/| /; s/$/ |/' "$OUT"
n=$(grep -c . "$OUT")
m=$(grep -c '| met$' "$OUT")
echo
echo "$m of $n goals met."
