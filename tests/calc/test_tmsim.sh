#!/bin/sh
# tests/calc/test_tmsim.sh: tmsim driven by the calc command line.
#
# The pty and its link, @READ at home, a move whose registers are the IK
# counts, a rejected point that sends nothing, the time-stamped log,
# --state, the fault file's grammar, @CLOSE meeting an object named by
# --object-file, @RESET, and arm time scaled by --speed-factor or none
# (--instant).
. "$(dirname "$0")/lib.sh"

start_tmsim a || { bad "tmsim starts"; finish; exit 1; }
ok "tmsim starts"
pty=$(head -1 "$TMP/a.out")
case "$pty" in /dev/pts/*) ok "tmsim prints its pty ($pty)" ;; *) bad "tmsim prints its pty (got '$pty')" ;; esac
same "$(readlink "$TMP/a")" "$pty" "--link is a symlink to the pty"

same "$("$CALC" --port "$TMP/a" read)" \
     "ok 0 0 0 0 0 0 pose 5.0000 0.0000 0.0000 -90.0000 0.0000 0.0000" "read at home"
same "$("$CALC" --port "$pty" read | cut -c1-14)" "ok 0 0 0 0 0 0" "the pty path works as well as the link"

out=$("$CALC" --port "$TMP/a" --speed 15 move 5 0 5 -90 0 0)
same "$out" "ok 0 -1095 -524 0 0 -524 pose 5.0000 0.0000 5.0000 -90.0000 0.0000 0.0000" "move to (5,0,5): Appendix E step 1 counts"
same "$(regs a)" "$("$CALC" ik 5 0 5 -90 0 0)" "tmsim's registers equal the IK of the target"
grep -q ' @STEP 240,0,-1095,-524,0,0,-524$' "$TMP/a.log"
check "the log holds the @STEP as sent" [ $? -eq 0 ]

n0=$(steps_in_log a)
out=$("$CALC" --port "$TMP/a" move 30 0 0 -90 0 0); rc=$?
same "$out" "rejected: beyond reach" "a point beyond reach is rejected"
same "$rc" 1 "rejected exits 1"
same "$(steps_in_log a)" "$n0" "a rejected point sends nothing"

bad_stamps=$(grep -v -E '^[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}\.[0-9]{3}Z ' "$TMP/a.log" | wc -l)
same "$bad_stamps" 0 "every log line has a time stamp"
same "$(grep -c ' @READ$' "$TMP/a.log" | awk '$1>0{print "yes"}')" yes "the log holds the @READs too"

# --state: the registers, rewritten before every reply
stop_tmsim a
start_tmsim a --state "$TMP/a.state" --fault-file "$TMP/a.fault"
same "$(cat "$TMP/a.state")" "0 0 0 0 0 0" "--state holds the registers at start"
"$CALC" --port "$TMP/a" --speed 15 move 5 0 5 -90 0 0 >/dev/null
same "$(cat "$TMP/a.state")" "$(regs a)" "--state holds the registers after a move"
# a fault file that is not understood is logged and fires nothing
echo "1 explode" >"$TMP/a.fault"
same "$("$CALC" --port "$TMP/a" --speed 15 move 5 0 4 -90 0 0 | cut -d' ' -f1)" ok "an unknown fault fires nothing"
grep -q "# fault file: not understood: explode" "$TMP/a.log"
check "and is logged" [ $? -eq 0 ]
echo "2 stop 10 after x" >"$TMP/a.fault"
same "$("$CALC" --port "$TMP/a" --speed 15 move 5 0 5 -90 0 0 | cut -d' ' -f1)" ok "a bad 'after' fires nothing"
# 'after N': the fault waits for the (N+1)th motion command; an ID fires once
echo "3 limit 0 after 1" >"$TMP/a.fault"
same "$("$CALC" --port "$TMP/a" --speed 15 move 5 0 4 -90 0 0 | cut -d' ' -f1)" ok "after 1: the first move passes"
same "$("$CALC" --port "$TMP/a" --speed 15 move 5 0 5 -90 0 0 2>/dev/null | cut -d' ' -f1)" stopped "and the second is cut"
same "$("$CALC" --port "$TMP/a" --speed 15 move 5 0 5 -90 0 0 | cut -d' ' -f1)" ok "the same ID does not fire again"

# @CLOSE meets an object named by --object-file, read at every @CLOSE
stop_tmsim a
start_tmsim g --object-file "$TMP/object"
"$CALC" --port "$TMP/g" --speed 15 move 5 0 0 -90 0 3 >/dev/null
echo 1.5 >"$TMP/object"
out=$("$CALC" --port "$TMP/g" close)
same "$(echo "$out" | awk '{print $7 - $4}')" 556 "@CLOSE stops on a 1.5 in object (556 half-steps open)"
same "$(echo "$out" | awk '{print $14}')" 1.5000 "and CALC reads the grip back as 1.5 in"
rm -f "$TMP/object"
out=$("$CALC" --port "$TMP/g" close)
same "$(echo "$out" | awk '{print $7 - $4}')" 0 "with nothing there @CLOSE closes fully"
same "$("$CALC" --port "$TMP/g" reset | cut -c1-14)" "ok 0 0 0 0 0 0" "@RESET zeroes the registers"
same "$(regs g)" "0 0 0 0 0 0" "and tmsim agrees"
stop_tmsim g

# --instant: no arm time at all
start_tmsim i --instant
t0=$(date +%s.%N)
"$CALC" --port "$TMP/i" --speed 0 move 5 0 5 -90 0 0 >/dev/null
t1=$(date +%s.%N)
check "--instant: a 35 s move at once" awk -v a="$t0" -v b="$t1" 'BEGIN { exit !(b - a < 1) }'
stop_tmsim i

# Arm time: 1095 half-steps at speed 15 (240) take 2.19 s on the real arm,
# 0.438 s at --speed-factor 0.2.  It cannot be quicker; the upper bound
# (real time would be 2.19 s) is wide, for a busy machine.
start_tmsim t --speed-factor 0.2
t0=$(date +%s.%N)
"$CALC" --port "$TMP/t" --speed 15 move 5 0 5 -90 0 0 >/dev/null
t1=$(date +%s.%N)
check "a move takes arm time x speed factor (0.438 s; at least that, well under 2.19 s)" \
    awk -v a="$t0" -v b="$t1" 'BEGIN { d = b - a; exit !(d >= 0.438 && d < 2) }'
stop_tmsim t

finish
