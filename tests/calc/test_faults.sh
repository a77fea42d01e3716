#!/bin/sh
# tests/calc/test_faults.sh: faults through the calc command line.
#
# Each fault must end in a clear answer that names it, without a crash, and
# no answer may depend on timing: tmsim injects every fault at a command
# (--fault KIND[=ARG]@N, or --fault-file for the next motion command),
# never after a sleep.  The STOP key as a real signal (SIGUSR1) is sent once
# tmsim's log says the move is in flight, on a move whose first half-step
# takes 32 s, so the signal cannot miss it however late it comes.  Real
# timeouts are short (TEACHMOVER_REPLY_MS, TEACHMOVER_TIMEOUT_SCALE).
. "$(dirname "$0")/lib.sh"
export TEACHMOVER_REPLY_MS=300 TEACHMOVER_TIMEOUT_SCALE=0.05

# -- the STOP key, by signal -----------------------------------------------
# speed 0: 32 ms a half-step, 1095 of them; --speed-factor 1000 makes each
# half-step 32 s.  The host waits for the reply as long as it takes (the
# timeout scale at its largest), under timeout(1) in case it never comes.
start_tmsim s --speed-factor 1000
( TEACHMOVER_TIMEOUT_SCALE=1000 timeout 60 "$CALC" --port "$TMP/s" --speed 0 \
      move 5 0 5 -90 0 0 >"$TMP/stop.out" 2>"$TMP/stop.err"
  echo $? >"$TMP/stop.rc" ) &
job=$!
await_log s "# move: 1095 half-steps"
check "STOP: tmsim says the move is in flight" [ $? -eq 0 ]
kill -USR1 "$(pid_of s)"
wait "$job"
same "$(cat "$TMP/stop.rc")" 1 "STOP: calc returns, status 1 (not its timeout's 124)"
out=$(cat "$TMP/stop.out")
same "$(echo "$out" | cut -d' ' -f1)" stopped "STOP: the outcome is 'stopped'"
same "$(cat "$TMP/stop.err")" "calc: STOP key (the move was aborted on the pendant)" "STOP: the reason names the STOP key"
same "$(echo "$out" | awk '{print $2, $3, $4, $5, $6, $7}')" "$(regs s)" "STOP: reported registers = tmsim's registers"
j2=$(echo "$out" | awk '{print $3}')
check "STOP: stopped on the way (J2 = $j2, in -1095 < J2 <= 0)" [ "$j2" -le 0 -a "$j2" -gt -1095 ]
grep -q "# STOP key$" "$TMP/s.log"
check "STOP: tmsim logged the key" [ $? -eq 0 ]
same "$(grep -c ' @STEP' "$TMP/s.log")" 1 "STOP: the move was not resent"
stop_tmsim s

# -- injected by the fault file: STOP key and joint limits at exact half-steps
start_tmsim f --fault-file "$TMP/f.fault"
echo "1 stop 300" >"$TMP/f.fault"
out=$("$CALC" --port "$TMP/f" --speed 15 move 5 0 5 -90 0 0 2>"$TMP/f.err"); rc=$?
same "$rc" 1 "injected STOP: status 1"
same "$(echo "$out" | cut -d' ' -f1-4)" "stopped 0 -300 -144" "injected STOP: 300 half-steps of 1095, as read back"
same "$(cat "$TMP/f.err")" "calc: STOP key (the move was aborted on the pendant)" "injected STOP: named"
same "$(regs f)" "$(echo "$out" | cut -d' ' -f2-7)" "injected STOP: the partial position is tmsim's"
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
out=$(timeout 20 "$CALC" --port "$TMP/f" --speed 15 move 5 0 5 -90 0 0 2>"$TMP/f.err"); rc=$?
t1=$(date +%s)
same "$rc" 1 "silent mid-move: calc exits 1 after the timeouts"
echo "$out" | grep -q "^lost: timeout (no reply to @STEP within [0-9]* ms); position unknown: timeout (no reply to @READ within 300 ms)$"
check "silent mid-move: 'timeout', twice, then position unknown ($out)" [ $? -eq 0 ]
same "$(cat "$TMP/f.err")" "calc: ${out#lost: }" "silent mid-move: the reason on stderr too, after the program's name"
check "silent mid-move: the short timeouts, not the default 2 s ones (within 4 s)" [ $((t1 - t0)) -le 4 ]
# the arm answers again: a new calc goes on from where it really is
out=$("$CALC" --port "$TMP/f" --speed 15 move 5 0 5 -90 0 0)
same "$(echo "$out" | cut -d' ' -f1)" ok "after the faults, the next move goes on from the real position"
same "$(regs f)" "$("$CALC" ik 5 0 5 -90 0 0)" "and ends on the IK counts"
stop_tmsim f

# -- the line closes mid-move: 300 half-steps into the move (command 2) ------
# The timeouts are a minute, so an answer within timeout(1)'s 30 s is the
# hangup noticed, not a timeout waited out.  The arm itself runs on to the
# end of the move, as a real one does when its cable is pulled.
start_tmsim h --fault hangup=300@2 --state "$TMP/h.state"
first=$(head -1 "$TMP/h.out")
out=$(TEACHMOVER_REPLY_MS=60000 TEACHMOVER_TIMEOUT_SCALE=1000 timeout 30 \
        "$CALC" --port "$TMP/h" --speed 15 move 5 0 5 -90 0 0 2>"$TMP/hup.err"); rc=$?
same "$rc" 1 "hangup mid-move: calc exits 1 (no hang: the timeouts were a minute)"
echo "$out" | grep -q "^lost: line closed (.*hangup.*); position unknown$"
check "hangup mid-move: 'lost', the line closed, position unknown ($out)" [ $? -eq 0 ]
await_log h "# move done; its reply was lost with the line"
check "hangup mid-move: the move ran on to its end in tmsim" [ $? -eq 0 ]
same "$(cat "$TMP/h.state")" "$("$CALC" ik 5 0 5 -90 0 0)" "hangup mid-move: the arm is at the target"
check "hangup mid-move: the link now leads to a new pty" [ "$(readlink "$TMP/h")" != "$first" ]
same "$(regs h)" "$("$CALC" ik 5 0 5 -90 0 0)" "hangup mid-move: on the new line, @READ finds it there"
stop_tmsim h

# -- an arm that does not answer at all: silent from command 1 on ------------
start_tmsim q --fault silent@1
t0=$(date +%s)
out=$(timeout 20 "$CALC" --port "$TMP/q" read 2>"$TMP/q.err"); rc=$?
t1=$(date +%s)
same "$rc" 1 "silent arm: read exits 1"
echo "$out" | grep -q "^lost: .*no TeachMover answers: timeout (no reply to @READ within 300 ms)$"
check "silent arm: 'timeout (no reply to @READ within 300 ms)' ($out)" [ $? -eq 0 ]
check "silent arm: gives up after the short timeout, not the default 2 s (within 2 s)" [ $((t1 - t0)) -le 2 ]
same "$(grep -c '# fault: silent' "$TMP/q.log")" 1 "silent arm: tmsim ignored the one @READ"
stop_tmsim q

# -- no such port ---------------------------------------------------------------
out=$("$CALC" --port "$TMP/none" read 2>"$TMP/none.err"); rc=$?
same "$rc" 1 "missing port: exit 1"
echo "$out" | grep -q "No such file"
check "missing port: a plain message ($out)" [ $? -eq 0 ]
out=$(TEACHMOVER_PORT= "$CALC" read 2>&1); rc=$?
same "$rc" 2 "no port at all: usage status 2"

finish
