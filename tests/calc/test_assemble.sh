#!/bin/sh
# tests/calc/test_assemble.sh: the issue's acceptance test, end to end.
#
# Appendix A's assemble with connected(yes) on tmsim: the planner's final
# arm point is [8,0,5] pitch -90 roll 90 grip 3, tmsim's registers equal
# its kinematics, and tmsim's log holds one @STEP per move of Appendix B
# (every move/open/grip of Appendix C's MOVES.MIC after the first line,
# which records where the arm started).  The @STEPs, summed, visit exactly
# the absolute counts micc writes in Appendix E, so CALC and micc agree
# count for count.  Then the same task with the STOP key pressed, and with
# the pty closed, part way through.
. "$(dirname "$0")/lib.sh"
cd "$(dirname "$0")" || exit 2
GOLD="$ROOT/tests/golden"
run() { timeout 120 "$SWIPL" -q -g "$1" -t halt assemble_checks.pl -- "$2" "$3" >"$TMP/$1.txt" 2>&1; }

start_tmsim a --speed-factor 0.001
run full "$TMP/a"
tally "$TMP/full.txt"
grep -q "Assembly Task: Completed" "$TMP/full.txt"
check "the planner reports the task completed" [ $? -eq 0 ]
same "$(regs a)" "$("$CALC" ik 8 0 5 -90 90 3)" "tmsim's registers = calc ik 8 0 5 -90 90 3"
moves=$(( $(grep -c -E '^(move|open|grip)\b' "$GOLD/appendix_c.mic") - 1 ))
same "$(steps_in_log a)" "$moves" "one @STEP per move of Appendix B ($moves)"
# absolute counts visited = Appendix E steps 1..41
awk -F'[ ,]' '/ @STEP / { for (i = 1; i <= 6; i++) c[i] += $(i + 3)
                          print c[1], c[2], c[3], c[4], c[5], c[6] }' "$TMP/a.log" >"$TMP/visited"
awk -F, 'NR > 1 && $2 != 0 {
    for (i = 0; i < 6; i++) u[i] = ($(i + 3) + 65536) % 65536
    for (k = 0; k < 3; k++) {
        lo[2*k] = u[k] % 256; lo[2*k+1] = int(u[k] / 256)
        hi[2*k] = u[k+3] % 256; hi[2*k+1] = int(u[k+3] / 256)
    }
    s = ""
    for (m = 0; m < 6; m++) { j = lo[m] + 256 * hi[m]; if (j >= 32768) j -= 65536; s = s (m ? " " : "") j }
    print s }' "$GOLD/appendix_e.opc" >"$TMP/appendix_e"
check "the @STEPs visit exactly Appendix E's counts, steps 1..$moves" cmp -s "$TMP/visited" "$TMP/appendix_e"
stop_tmsim a

# range checking first: nothing is sent for a rejected point
start_tmsim r
run reject "$TMP/r"
tally "$TMP/reject.txt"
same "$(steps_in_log r)" 0 "reject: no @STEP reached the arm"
grep -q "Task failed: .*30,0,0.*beyond reach" "$TMP/reject.txt"
check "reject: the planner gives the reason" [ $? -eq 0 ]
grep -q "cannot connect to /nonexistent/teachmover: .*No such file" "$TMP/reject.txt"
check "no arm: the planner says why it cannot connect" [ $? -eq 0 ]
stop_tmsim r

# STOP key part way through the task: at the 6th @STEP
start_tmsim s --speed-factor 0.001 --fault-file "$TMP/s.fault"
echo "1 stop after 5" >"$TMP/s.fault"
run stop "$TMP/s"
tally "$TMP/stop.txt"
grep -q "the arm stopped at \[.*\] before reaching \[.*\]: STOP key" "$TMP/stop.txt"
check "STOP: the planner reports where the arm stopped, and the STOP key" [ $? -eq 0 ]
same "$(steps_in_log s)" 7 "STOP: six moves, then one after connected(yes); none resent"
stop_tmsim s

# the line closes part way through the task (and tmsim opens a new one on
# the same link: the cable put back)
start_tmsim l --speed-factor 0.001 --fault-file "$TMP/l.fault"
echo "1 hangup after 5" >"$TMP/l.fault"
run lost "$TMP/l"
tally "$TMP/lost.txt"
grep -q "lost contact with the arm: line closed" "$TMP/lost.txt"
check "hangup: the planner says contact was lost, and that the line closed" [ $? -eq 0 ]
stop_tmsim l

finish
