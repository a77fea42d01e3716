#!/bin/sh
# tests/calc/test_robot.sh: prolog/robot.pl (calc.so) against tmsim.
#
# Offline checks, moves and the read-back, the STOP key pressed in the
# middle of a robot_move, and tmsim killed in the middle of one (lost,
# motion refused, then robot_connect to a fresh tmsim goes on).
. "$(dirname "$0")/lib.sh"
cd "$(dirname "$0")" || exit 2
run() { timeout 60 "$SWIPL" -q -g "$1" -t halt robot_checks.pl -- "$2" "$3" >"$TMP/$1.txt" 2>&1; }

run offline
tally "$TMP/offline.txt"

start_tmsim m
run moves "$TMP/m"
tally "$TMP/moves.txt"
stop_tmsim m

# speed 4 (byte 64): 24 ms per half-step; 1095 half-steps x 0.5 = 13 s
start_tmsim s --speed-factor 0.5
( sleep 1.5; kill -USR1 "$(pid_of s)" ) &
K=$!
run stop "$TMP/s"
tally "$TMP/stop.txt"
same "$(grep -c ' @STEP' "$TMP/s.log")" 2 "STOP: one @STEP per robot_move, none resent"
stop_tmsim s

start_tmsim l --speed-factor 0.5
( sleep 1.5; stop_tmsim l; start_tmsim l; touch "$TMP/restarted" ) &
K=$!
run lost "$TMP/l" "$TMP/restarted"
tally "$TMP/lost.txt"
wait "$K"
stop_tmsim l

finish
