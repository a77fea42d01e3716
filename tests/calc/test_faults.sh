#!/bin/sh
# tests/calc/test_faults.sh: the STOP key, a closed pty, a silent arm.
#
# Each fault must end in a clear answer, in bounded time, without a crash:
# STOP (kill -USR1) gives "stopped" with the registers tmsim really holds,
# and the next move goes on from there; tmsim killed mid-move (its pty
# closes) gives "lost" at once; an arm that stops answering (SIGSTOP) gives
# "lost" after the move's timeout; a missing port gives a plain message.
. "$(dirname "$0")/lib.sh"

# -- STOP key mid-move ---------------------------------------------------
# speed 5 (byte 80): 22 ms per half-step, 1095 of them = 24 s, x0.5 = 12 s
start_tmsim s --speed-factor 0.5
( "$CALC" --port "$TMP/s" --speed 5 move 5 0 5 -90 0 0 >"$TMP/stop.out" 2>"$TMP/stop.err"
  echo $? >"$TMP/stop.rc" ) &
sleep 1.5
kill -USR1 "$(pid_of s)"
i=0; while [ ! -f "$TMP/stop.rc" ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
same "$(cat "$TMP/stop.rc" 2>/dev/null)" 1 "STOP: calc returns at once, status 1"
out=$(cat "$TMP/stop.out")
same "$(echo "$out" | cut -d' ' -f1)" stopped "STOP: the outcome is 'stopped'"
grep -q "STOP key" "$TMP/stop.err"
check "STOP: the reason names the STOP key" [ $? -eq 0 ]
same "$(echo "$out" | awk '{print $2, $3, $4, $5, $6, $7}')" "$(regs s)" "STOP: reported registers = tmsim's registers"
j2=$(echo "$out" | awk '{print $3}')
check "STOP: the partial position is kept (J2 = $j2, between 0 and -1095)" [ "$j2" -lt 0 -a "$j2" -gt -1095 ]
grep -q "# STOP key" "$TMP/s.log"
check "STOP: tmsim logged the key" [ $? -eq 0 ]
same "$(grep -c ' @STEP' "$TMP/s.log")" 1 "STOP: the move was not resent"
out=$("$CALC" --port "$TMP/s" --speed 15 move 5 0 5 -90 0 0)
same "$(echo "$out" | cut -d' ' -f1)" ok "STOP: the next move goes on from the real position"
same "$(regs s)" "$("$CALC" ik 5 0 5 -90 0 0)" "STOP: and ends on the IK counts"
stop_tmsim s

# -- the pty closes mid-move -------------------------------------------------
start_tmsim h --speed-factor 0.5
( timeout 20 "$CALC" --port "$TMP/h" --speed 5 move 5 0 5 -90 0 0 >"$TMP/hup.out" 2>&1
  echo $? >"$TMP/hup.rc" ) &
sleep 1.5
t0=$(date +%s)
stop_tmsim h
i=0; while [ ! -f "$TMP/hup.rc" ] && [ $i -lt 150 ]; do sleep 0.1; i=$((i + 1)); done
t1=$(date +%s)
same "$(cat "$TMP/hup.rc" 2>/dev/null)" 1 "hangup: calc exits 1 (no hang, no crash)"
check "hangup: within 5 s of the pty closing" [ $((t1 - t0)) -le 5 ]
grep -q "^lost: .*hangup.*position unknown" "$TMP/hup.out"
check "hangup: 'lost', with the hangup and 'position unknown' ($(cat "$TMP/hup.out"))" [ $? -eq 0 ]

# -- an arm that stops answering ---------------------------------------------
start_tmsim q
kill -STOP "$(pid_of q)"
t0=$(date +%s)
out=$(timeout 20 "$CALC" --port "$TMP/q" read); rc=$?
t1=$(date +%s)
same "$rc" 1 "silent arm: read exits 1"
echo "$out" | grep -q "^lost: .*no TeachMover answers.*no reply within 2000 ms"
check "silent arm: 'no reply within 2000 ms' ($out)" [ $? -eq 0 ]
check "silent arm: gives up after about 2 s" [ $((t1 - t0)) -le 4 ]
kill -CONT "$(pid_of q)"
stop_tmsim q
# freeze it in the middle of a move (2.2 s of arm time at speed 15): the
# reply timeout (1.5 x 2.2 + 2 s), then @READ (2 s), then lost
start_tmsim q --speed-factor 1
( timeout 30 "$CALC" --port "$TMP/q" --speed 15 move 5 0 5 -90 0 0 >"$TMP/frz.out" 2>&1
  echo $? >"$TMP/frz.rc" ) &
sleep 0.3
kill -STOP "$(pid_of q)"
i=0; while [ ! -f "$TMP/frz.rc" ] && [ $i -lt 250 ]; do sleep 0.1; i=$((i + 1)); done
kill -CONT "$(pid_of q)"
same "$(cat "$TMP/frz.rc" 2>/dev/null)" 1 "frozen mid-move: calc exits 1 after the timeout"
grep -q "^lost: @STEP: no reply within [0-9]* ms; position unknown" "$TMP/frz.out"
check "frozen mid-move: 'no reply', then position unknown ($(cat "$TMP/frz.out"))" [ $? -eq 0 ]
stop_tmsim q

# -- no such port ---------------------------------------------------------------
out=$("$CALC" --port "$TMP/none" read); rc=$?
same "$rc" 1 "missing port: exit 1"
echo "$out" | grep -q "No such file"
check "missing port: a plain message ($out)" [ $? -eq 0 ]
out=$(TEACHMOVER_PORT= "$CALC" read 2>&1); rc=$?
same "$rc" 2 "no port at all: usage status 2"

finish
