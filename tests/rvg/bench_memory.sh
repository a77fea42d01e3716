#!/bin/sh
# rvg's memory over a long session: the peak resident size after 1,000 and
# after 50,000 mixed English commands (moves, pick up / put down, questions)
# on a pipe, and their ratio; flat means the embedded Prolog keeps nothing
# per command.  usage: bench_memory.sh RVG [N]   (for make bench)
RVG=${1:-./rvg}
N=${2:-50000}
T=$(mktemp -d "${TMPDIR:-/tmp}/rvg-mem.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT
gen() { awk -v n="$1" 'BEGIN { for (i = 0; i < n; i++) { k = i % 6
  if (k == 0) print "put part1 on part2"; else if (k == 1) print "put part1 at 5 5 0"
  else if (k == 2) print "pick up the red cube"; else if (k == 3) print "put it down"
  else if (k == 4) print "is part1 on the table?"; else print "which cubes are on the table?" } }'; }
peak() {   # resident KB (peak and now) of rvg after $1 commands, and seconds
  gen "$1" > "$T/in"
  want=$(( $1 / 6 * 2 + ($1 % 6 > 4) ))        # the answers to the questions
  rm -f "$T/fifo"; mkfifo "$T/fifo"
  "$RVG" --quiet < "$T/fifo" > "$T/out" 2>&1 &
  pid=$!
  exec 3> "$T/fifo"
  t0=$(date +%s.%N)
  cat "$T/in" >&3
  i=0                                          # wait until every line is answered
  while [ "$(wc -l < "$T/out")" -lt "$want" ] && [ $i -lt 6000 ]; do sleep 0.05; i=$((i + 1)); done
  t1=$(date +%s.%N)
  hwm=$(awk '/^VmHWM/ { print $2 }' /proc/$pid/status)
  exec 3>&-
  wait $pid
  echo "$hwm $t0 $t1"
}
set -- $(peak 1000) $(peak "$N")
awk -v a="$1" -v b="$4" -v t="$(echo "$6 $5" | awk '{ print $1 - $2 }')" -v n="$N" 'BEGIN {
  printf "memory rvg peak RSS: %d KB after 1000 commands, %d KB after %d (%.1f%% more); %.2f ms a command\n",
         a, b, n, (b - a) * 100 / a, t * 1000 / n }'
