#!/bin/sh
# tests/calc/test_fault_matrix.sh: every link fault, named, with the model
# where the arm is.
#
# One tmsim, one planner (fault_checks.pl): each row of the table injects
# one fault into one moveArm with tmsim --fault-file (deterministic: the
# fault is armed before the move is sent, fires on that move's @STEP, and
# shapes its replies in single writes), and checks that the planner's
# message names the fault and that its world model holds the arm where
# tmsim's registers (--state) say it is.  No row depends on arm time, so
# tmsim runs --instant and the host's waits are short: 250 ms for a reply,
# motion at the smallest timeout scale (0.001 x 1.5 x arm time + 250 ms).
. "$(dirname "$0")/lib.sh"
cd "$(dirname "$0")" || exit 2

start_tmsim m --instant --fault-file "$TMP/fault" --state "$TMP/state" || { bad "tmsim starts"; finish; exit 1; }
TEACHMOVER_REPLY_MS=250 TEACHMOVER_TIMEOUT_SCALE=0.001 \
  timeout 120 "$SWIPL" -q -g run_rows -t halt fault_checks.pl -- \
  "$TMP/m" "$TMP/fault" "$TMP/state" "$TMP/m.log" >"$TMP/matrix.txt" 2>&1
tally "$TMP/matrix.txt"
echo "--- the fault matrix as run (row | injected by tmsim | what the planner said):"
grep '^matrix|' "$TMP/matrix.txt" | cut -d'|' -f2- | sed 's/|/ | /g'
same "$(grep -c '^matrix|' "$TMP/matrix.txt")" 15 "all 15 rows ran"
stop_tmsim m

finish
