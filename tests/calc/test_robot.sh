#!/bin/sh
# tests/calc/test_robot.sh: prolog/robot.pl (calc.so) against tmsim.
#
# Offline checks, moves and the read-back, and faults tmsim injects into a
# robot_move on command (--fault-file): the STOP key, a joint limit, a
# controller restart (the read-back grip then disagrees with the held part),
# the line closing (lost, motion refused, then robot_connect goes on).
. "$(dirname "$0")/lib.sh"
cd "$(dirname "$0")" || exit 2
run() { timeout 60 "$SWIPL" -q -g "$1" -t halt robot_checks.pl -- "$2" "$3" >"$TMP/$1.txt" 2>&1; }

run offline
tally "$TMP/offline.txt"

start_tmsim m
run moves "$TMP/m"
tally "$TMP/moves.txt"
stop_tmsim m

# short timeouts: the restart is noticed by a move's silence
start_tmsim s --fault-file "$TMP/s.fault"
TEACHMOVER_REPLY_MS=300 TEACHMOVER_TIMEOUT_SCALE=0.05 run stop "$TMP/s" "$TMP/s.fault"
tally "$TMP/stop.txt"
same "$(grep -c ' @STEP' "$TMP/s.log")" 7 "one @STEP per robot_move that was sent, none resent"
stop_tmsim s

start_tmsim l --fault-file "$TMP/l.fault"
run lost "$TMP/l" "$TMP/l.fault"
tally "$TMP/lost.txt"
stop_tmsim l

finish
