#!/bin/sh
# Start tmsim (CALC's TeachMover simulator) on a private pty link and the
# rvg English shell connected to it; tmsim is stopped (by its pid) when
# the shell ends.  For the top-level `make run`.  Extra arguments go to rvg.
# TMSIM_SPEED scales the arm's motion time (default 0.1: ten times faster).
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
TMP=$(mktemp -d "${TMPDIR:-/tmp}/rvg-run.XXXXXX")
RVG_WORDS=$TMP/words.pl; export RVG_WORDS   # never the user's own words
# tmsim gets a session of its own, so a Ctrl-C typed to the shell (which
# rvg answers by stopping the task before its next motion) does not reach
# the simulated arm; rvg and this script stay in the foreground.
setsid "$ROOT/calc/tmsim" --link "$TMP/tty" --log "$TMP/tmsim.log" --speed-factor "${TMSIM_SPEED:-0.1}" --quiet > "$TMP/tmsim.out" 2>&1 &
TPID=$!
trap 'kill "$TPID" 2>/dev/null; rm -rf "$TMP"' EXIT
trap '' INT
trap 'exit 2' TERM
i=0
while [ ! -e "$TMP/tty" ] && [ $i -lt 100 ]; do sleep 0.05; i=$((i + 1)); done
if [ ! -e "$TMP/tty" ]; then echo "run-shell: tmsim did not start"; cat "$TMP/tmsim.out"; exit 1; fi
echo "tmsim is on $TMP/tty (log $TMP/tmsim.log)"
"$ROOT/rvg-c/rvg" --port "$TMP/tty" "$@"
