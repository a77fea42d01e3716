#!/bin/sh
# tests/calc/test_faults.sh: faults through the calc command line.
#
# Each fault must end in a clear answer that names it, in bounded time,
# without a crash.  The STOP key as a signal (kill -USR1) and tmsim killed
# mid-move (its pty closes) are real events; the rest tmsim injects on
# command (--fault-file), so nothing waits on a sleep: the STOP key and a
# joint limit at an exact half-step, an arm that falls silent mid-move.
# Timeouts are short (TEACHMOVER_REPLY_MS, TEACHMOVER_TIMEOUT_SCALE).
. "$(dirname "$0")/lib.sh"
export TEACHMOVER_REPLY_MS=300 TEACHMOVER_TIMEOUT_SCALE=0.05

# -- STOP key mid-move, by signal ------------------------------------------
# speed 5 (byte 80): 22 ms per half-step, 1095 of them = 24 s of arm time, x0.2
start_tmsim s --speed-factor 0.2
( "$CALC" --port "$TMP/s" --speed 5 move 5 0 5 -90 0 0 >"$TMP/stop.out" 2>"$TMP/stop.err"
  echo $? >"$TMP/stop.rc" ) &
sleep 0.4
kill -USR1 "$(pid_of s)"
i=0; while [ ! -f "$TMP/stop.rc" ] && [ $i -lt 100 ]; do sleep 0.05; i=$((i + 1)); done
same "$(cat "$TMP/stop.rc" 2>/dev/null)" 1 "STOP: calc returns at once, status 1"
out=$(cat "$TMP/stop.out")
same "$(echo "$out" | cut -d' ' -f1)" stopped "STOP: the outcome is 'stopped'"
same "$(cat "$TMP/stop.err")" "calc: STOP key (the move was aborted on the pendant)" "STOP: the reason names the STOP key"
same "$(echo "$out" | awk '{print $2, $3, $4, $5, $6, $7}')" "$(regs s)" "STOP: reported registers = tmsim's registers"
j2=$(echo "$out" | awk '{print $3}')
check "STOP: the partial position is kept (J2 = $j2, between 0 and -1095)" [ "$j2" -lt 0 -a "$j2" -gt -1095 ]
grep -q "# STOP key" "$TMP/s.log"
check "STOP: tmsim logged the key" [ $? -eq 0 ]
same "$(grep -c ' @STEP' "$TMP/s.log")" 1 "STOP: the move was not resent"
out=$(TEACHMOVER_TIMEOUT_SCALE=1 "$CALC" --port "$TMP/s" --speed 15 move 5 0 5 -90 0 0)
same "$(echo "$out" | cut -d' ' -f1)" ok "STOP: the next move goes on from the real position"
same "$(regs s)" "$("$CALC" ik 5 0 5 -90 0 0)" "STOP: and ends on the IK counts"
stop_tmsim s

# -- injected: STOP key and joint limits at exact half-steps -------------------
start_tmsim f --fault-file "$TMP/f.fault"
echo "1 stop 300" >"$TMP/f.fault"
out=$("$CALC" --port "$TMP/f" --speed 15 move 5 0 5 -90 0 0 2>"$TMP/f.err"); rc=$?
same "$rc" 1 "injected STOP: status 1"
same "$(echo "$out" | cut -d' ' -f1-4)" "stopped 0 -300 -144" "injected STOP: 300 half-steps of 1095, as read back"
same "$(cat "$TMP/f.err")" "calc: STOP key (the move was aborted on the pendant)" "injected STOP: named"
echo "2 limit 100" >"$TMP/f.fault"
out=$("$CALC" --port "$TMP/f" --speed 15 move 5 0 5 -90 0 0 2>"$TMP/f.err")
same "$(echo "$out" | cut -d' ' -f1-3)" "stopped 0 -400" "joint limit: cut short 100 half-steps on"
same "$(cat "$TMP/f.err")" "calc: joint limit (the controller cut the move short)" "joint limit: named, not the STOP key"
echo "3 limit 0" >"$TMP/f.fault"
out=$("$CALC" --port "$TMP/f" --speed 15 move 5 0 5 -90 0 0 2>"$TMP/f.err")
same "$(echo "$out" | cut -d' ' -f1-3)" "stopped 0 -400" "joint limit at once: the arm did not move"
same "$(cat "$TMP/f.err")" "calc: joint limit (the controller refused the move)" "joint limit at once: 'refused'"
same "$(regs f)" "$(echo "$out" | cut -d' ' -f2-7)" "joint limit: tmsim's registers are the ones reported"
same "$(grep -c ' @STEP' "$TMP/f.log")" 3 "injected faults: no move resent"
# -- an arm that falls silent mid-move: no reply to the move, none to @READ
echo "4 silent 2" >"$TMP/f.fault"
t0=$(date +%s)
out=$(timeout 20 "$CALC" --port "$TMP/f" --speed 15 move 5 0 5 -90 0 0); rc=$?
t1=$(date +%s)
same "$rc" 1 "silent mid-move: calc exits 1 after the timeouts"
echo "$out" | grep -q "^lost: timeout (no reply to @STEP within [0-9]* ms); position unknown: timeout (no reply to @READ within 300 ms)$"
check "silent mid-move: 'timeout', twice, then position unknown ($out)" [ $? -eq 0 ]
check "silent mid-move: within 2 s" [ $((t1 - t0)) -le 2 ]
stop_tmsim f

# -- the pty closes mid-move ---------------------------------------------------
start_tmsim h --speed-factor 0.5
( timeout 20 "$CALC" --port "$TMP/h" --speed 5 move 5 0 5 -90 0 0 >"$TMP/hup.out" 2>&1
  echo $? >"$TMP/hup.rc" ) &
sleep 0.4
t0=$(date +%s)
stop_tmsim h
i=0; while [ ! -f "$TMP/hup.rc" ] && [ $i -lt 150 ]; do sleep 0.05; i=$((i + 1)); done
t1=$(date +%s)
same "$(cat "$TMP/hup.rc" 2>/dev/null)" 1 "hangup: calc exits 1 (no hang, no crash)"
check "hangup: within 2 s of the pty closing" [ $((t1 - t0)) -le 2 ]
grep -q "^lost: line closed (.*hangup.*); position unknown" "$TMP/hup.out"
check "hangup: 'lost', the line closed, position unknown ($(cat "$TMP/hup.out"))" [ $? -eq 0 ]

# -- an arm that does not answer at all ----------------------------------------
start_tmsim q
kill -STOP "$(pid_of q)"
t0=$(date +%s)
out=$(timeout 20 "$CALC" --port "$TMP/q" read); rc=$?
t1=$(date +%s)
kill -CONT "$(pid_of q)"
same "$rc" 1 "silent arm: read exits 1"
echo "$out" | grep -q "^lost: .*no TeachMover answers: timeout (no reply to @READ within 300 ms)$"
check "silent arm: 'timeout (no reply to @READ within 300 ms)' ($out)" [ $? -eq 0 ]
check "silent arm: gives up within 2 s" [ $((t1 - t0)) -le 2 ]
stop_tmsim q

# -- no such port ---------------------------------------------------------------
out=$("$CALC" --port "$TMP/none" read); rc=$?
same "$rc" 1 "missing port: exit 1"
echo "$out" | grep -q "No such file"
check "missing port: a plain message ($out)" [ $? -eq 0 ]
out=$(TEACHMOVER_PORT= "$CALC" read 2>&1); rc=$?
same "$rc" 2 "no port at all: usage status 2"

finish
