#!/bin/sh
# tests/calc/test_download.sh: micc --download PORT into tmsim.
#
# Appendix C's program, compiled and downloaded with @QWRITE, dumps back
# with @QDUMP as Appendix E, word for word; run on the arm with @RUN it
# ends where the live assemble ends.  Then the progress bar on a terminal,
# and the failures: no port, a silent arm (tmsim --fault silent@1: no
# reply from the first command on; the wait scaled down with
# TEACHMOVER_REPLY_MS), a program with errors.  tmsim runs --instant: the
# download does not move the arm, and @RUN's moves need no arm time here.
. "$(dirname "$0")/lib.sh"
MICC="$ROOT/micc/micc"
GOLD="$ROOT/tests/golden"
[ -x "$MICC" ] || make -s -C "$ROOT/micc" micc >/dev/null 2>&1
[ -x "$MICC" ] || { bad "micc is built"; finish; exit 1; }

start_tmsim d --instant
"$MICC" --download "$TMP/d" -l "$TMP/c.lst" -o "$TMP/c.opc" "$GOLD/appendix_c.mic" 2>"$TMP/dl.err"
same "$?" 0 "micc --download exits 0"
grep -q "downloaded to $TMP/d and verified" "$TMP/dl.err"
check "micc says the download was verified" [ $? -eq 0 ]
same "$(grep -c ' @QWRITE ' "$TMP/d.log")" 126 "126 @QWRITEs reached the arm"
same "$(grep ' @QWRITE ' "$TMP/d.log" | sed 's/.* @QWRITE \([0-9]*\),.*/\1/' | tr '\n' ' ')" \
     "$(seq 0 125 | tr '\n' ' ')" "in step order 0..125"
"$CALC" --port "$TMP/d" qdump >"$TMP/dump"
check "@QDUMP gives back Appendix E" cmp -s "$TMP/dump" "$GOLD/appendix_e.opc"
out=$("$CALC" --port "$TMP/d" run)
same "$(echo "$out" | cut -d' ' -f1)" ok "@RUN of the downloaded program completes"
same "$(regs d)" "$("$CALC" ik 8 0 5 -90 90 3)" "and ends on the counts of [8,0,5] -90 90 3, as the live task does"

# the progress bar, on a terminal (script(1) gives micc a pty)
if command -v script >/dev/null; then
    script -qec "$MICC --download $TMP/d -l $TMP/c.lst -o $TMP/c.opc $GOLD/appendix_c.mic" "$TMP/typescript" >"$TMP/tty.out" 2>&1
    grep -q "writing *\[#*\] 126/126" "$TMP/tty.out" && grep -q "verified *\[#*\] 126/126" "$TMP/tty.out"
    check "a progress bar on a terminal (writing, verified)" [ $? -eq 0 ]
else
    echo "skip - progress bar: no script(1) to give micc a terminal"
fi
"$MICC" --download "$TMP/d" -l "$TMP/c.lst" -o "$TMP/c.opc" "$GOLD/appendix_c.mic" 2>"$TMP/notty.err"
same "$(grep -c '\[#' "$TMP/notty.err")" 0 "no bar when stderr is not a terminal"

# failures
"$MICC" --download "$TMP/none" -l "$TMP/c.lst" -o "$TMP/c.opc" "$GOLD/appendix_c.mic" 2>"$TMP/none.err"
same "$?" 3 "no such port: exit 3"
grep -q "download failed: .*No such file" "$TMP/none.err"
check "no such port: a plain message" [ $? -eq 0 ]
start_tmsim z --fault silent@1
t0=$(date +%s)
TEACHMOVER_REPLY_MS=300 timeout 20 "$MICC" --download "$TMP/z" -l "$TMP/c.lst" -o "$TMP/c.opc" \
    "$GOLD/appendix_c.mic" 2>"$TMP/frz.err"
rc=$?; t1=$(date +%s)
same "$rc" 3 "silent arm: exit 3"
grep -q "download failed: .*@QWRITE of step 0 .*no reply.*within 300 ms" "$TMP/frz.err"
check "silent arm: names the step that got no reply, within TEACHMOVER_REPLY_MS ($(cat "$TMP/frz.err"))" [ $? -eq 0 ]
check "silent arm: gives up after the short wait, not the default 2 s (within 2 s)" [ $((t1 - t0)) -le 2 ]
same "$(grep -c ' @QWRITE ' "$TMP/z.log")" 1 "silent arm: nothing is resent after the first @QWRITE"
stop_tmsim z
n0=$(grep -c ' @QWRITE ' "$TMP/d.log")
printf 'move (5, 0, 0, -90, 0, 0)\nmove (5, 0,\n' >"$TMP/bad.mic"
"$MICC" --download "$TMP/d" -l "$TMP/bad.lst" -o "$TMP/bad.opc" "$TMP/bad.mic" 2>/dev/null
same "$?" 1 "a program with errors: exit 1"
same "$(grep -c ' @QWRITE ' "$TMP/d.log")" "$n0" "and nothing is downloaded"
stop_tmsim d

finish
