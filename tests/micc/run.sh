#!/bin/sh
# tests/micc/run.sh: micc's test suite.  Usage: sh run.sh path/to/micc
#
# 1. golden: Appendix C (as MOVES.MIC, default output names) must give
#    Appendix E word for word and Appendix D line for line;
# 2. negative corpus neg/*.mic: each NAME.expect holds "rc N" and then
#    the exact stderr; the listing must carry every error and no opcode
#    file may appear;
# 3. positive programs pos/*.mic with their expected outputs;
# 4. usage errors, default names, stdout, atomic writes.
# The last line is "N passed, N failed"; the exit status is 1 on failure.

MICC=$1
case $MICC in /*) ;; *) MICC=$(pwd)/$MICC ;; esac
HERE=$(cd "$(dirname "$0")" && pwd)
GOLD=$HERE/../golden
T=$(mktemp -d "${TMPDIR:-/tmp}/micc-test.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
pass=0
fail=0

ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
check() {   # check DESCRIPTION COMMAND...
  d=$1; shift
  if "$@"; then ok; else bad "$d"; fi
}

# --- 1. golden -----------------------------------------------------------
mkdir "$T/g"
cp "$GOLD/appendix_c.mic" "$T/g/MOVES.MIC"
(cd "$T/g" && "$MICC" MOVES.MIC) 2>"$T/g/err"
rc=$?
check "golden: exit status $rc, want 0" [ $rc -eq 0 ]
check "golden: stderr not empty" [ ! -s "$T/g/err" ]
check "golden: MOVES.OPC missing" [ -f "$T/g/MOVES.OPC" ]
check "golden: MOVES.LST missing" [ -f "$T/g/MOVES.LST" ]
# words: all 126 x 7 compared; the thesis's 42 program steps are 294 words
words=$(awk -F, 'NR == FNR { for (i = 2; i <= NF; i++) w[FNR, i] = $i; next }
  FNR <= 42 { for (i = 2; i <= 8; i++) if ($i == w[FNR, i]) m++ }
  END { print m + 0 }' "$GOLD/appendix_e.opc" "$T/g/MOVES.OPC" 2>/dev/null)
echo "golden: Appendix E words matched: $words/294"
check "golden: Appendix E words $words/294" [ "$words" = 294 ]
check "golden: opcode file differs from appendix_e.opc (126 steps)" \
  cmp -s "$GOLD/appendix_e.opc" "$T/g/MOVES.OPC"
lines=$(awk 'NR == FNR { l[FNR] = $0; n = FNR; next }
  { if ($0 == l[FNR]) m++; k = FNR } END { print m + 0 "/" n }' \
  "$GOLD/appendix_d.lst" "$T/g/MOVES.LST" 2>/dev/null)
echo "golden: Appendix D lines matched: $lines"
check "golden: listing differs from appendix_d.lst" cmp -s "$GOLD/appendix_d.lst" "$T/g/MOVES.LST"

# --- 2. negative corpus --------------------------------------------------
for src in "$HERE"/neg/*.mic; do
  n=$(basename "$src" .mic)
  exp="$HERE/neg/$n.expect"
  if [ ! -f "$exp" ]; then bad "neg/$n: no $n.expect"; continue; fi
  want=$(sed -n '1s/^rc //p' "$exp")
  rm -f "$T/n.lst" "$T/n.opc"
  (cd "$HERE/neg" && "$MICC" -l "$T/n.lst" -o "$T/n.opc" "$n.mic") 2>"$T/n.err"
  rc=$?
  sed 1d "$exp" > "$T/n.want"
  check "neg/$n: exit status $rc, want $want" [ "$rc" = "$want" ]
  if cmp -s "$T/n.want" "$T/n.err"; then ok; else
    bad "neg/$n: stderr differs"; diff "$T/n.want" "$T/n.err" | head -5
  fi
  check "neg/$n: opcode file written despite errors" [ ! -e "$T/n.opc" ]
  check "neg/$n: no listing" [ -f "$T/n.lst" ]
  e1=$(grep -c ' error: ' "$T/n.err")
  e2=$(grep -c '^\*\*\* [A-Z]* ERROR' "$T/n.lst")
  check "neg/$n: $e1 errors on stderr, $e2 in the listing" [ "$e1" = "$e2" ]
done

# --- 3. positive programs ------------------------------------------------
(cd "$HERE/pos" && "$MICC" -l "$T/p.lst" -o "$T/p.opc" points.mic) 2>"$T/p.err"
check "pos/points: exit status" [ $? -eq 0 ]
check "pos/points: listing" cmp -s "$HERE/pos/points.lst.expect" "$T/p.lst"
check "pos/points: opcodes" cmp -s "$HERE/pos/points.opc.expect" "$T/p.opc"
# step 1 = Appendix E step 1 at speed 240: w0 = (255-240)*256 + 1
check "pos/points: speed 240 in step 1" grep -qx '1,3841,-18176,244,-3072,-1280,253,-768' "$T/p.opc"
(cd "$HERE/pos" && "$MICC" -l "$T/c.lst" -o "$T/c.opc" crlf.mic) 2>/dev/null
check "pos/crlf: CRLF source gives the same opcodes" cmp -s "$GOLD/appendix_e.opc" "$T/c.opc"
check "pos/crlf: CRLF source gives the same listing" cmp -s "$GOLD/appendix_d.lst" "$T/c.lst"
(cd "$HERE/pos" && "$MICC" -l "$T/s.lst" -o "$T/s.opc" steps126.mic) 2>/dev/null
check "pos/steps126: 126 steps compile" [ $? -eq 0 ]
check "pos/steps126: step 125 used" grep -q '^125,8705,' "$T/s.opc"
check "pos/steps126: 126 lines" [ "$(wc -l < "$T/s.opc")" -eq 126 ]

# --- 4. usage, names, atomic writes --------------------------------------
"$MICC" >/dev/null 2>&1;                 check "usage: no file -> 2" [ $? -eq 2 ]
"$MICC" a.mic b.mic >/dev/null 2>&1;     check "usage: two files -> 2" [ $? -eq 2 ]
"$MICC" -x a.mic >/dev/null 2>&1;        check "usage: -x -> 2" [ $? -eq 2 ]
"$MICC" --bogus a.mic >/dev/null 2>&1;   check "usage: --bogus -> 2" [ $? -eq 2 ]
"$MICC" a.mic -l >/dev/null 2>&1;        check "usage: -l without name -> 2" [ $? -eq 2 ]
"$MICC" "$T/none.mic" >/dev/null 2>&1;   check "usage: missing file -> 2" [ $? -eq 2 ]
"$MICC" "$T" >/dev/null 2>&1;            check "usage: directory -> 2" [ $? -eq 2 ]
"$MICC" --help >/dev/null 2>&1;          check "usage: --help -> 0" [ $? -eq 0 ]
"$MICC" --version >/dev/null 2>&1;       check "usage: --version -> 0" [ $? -eq 0 ]
"$MICC" -h 2>/dev/null | grep -q '^usage: micc' ; check "usage: -h text" [ $? -eq 0 ]
mkdir "$T/u"
cp "$GOLD/appendix_c.mic" "$T/u/moves.mic"
(cd "$T/u" && "$MICC" moves.mic 2>/dev/null)
check "names: moves.mic -> moves.lst" [ -f "$T/u/moves.lst" ]
check "names: moves.mic -> moves.opc" [ -f "$T/u/moves.opc" ]
cp "$GOLD/appendix_c.mic" "$T/u/prog"
(cd "$T/u" && "$MICC" prog 2>/dev/null)
check "names: prog -> prog.opc" [ -f "$T/u/prog.opc" ]
"$MICC" -l "$T/u/stdout.lst" -o - "$T/u/moves.mic" 2>/dev/null > "$T/u/stdout.opc"
check "names: -o - writes stdout" cmp -s "$GOLD/appendix_e.opc" "$T/u/stdout.opc"
check "names: -o - still writes the listing named by -l" cmp -s "$GOLD/appendix_d.lst" "$T/u/stdout.lst"
# the /dev/null guard of make test catches a device replaced by a file
: > "$T/u/fake-null"
DEVNULL_PATH="$T/u/fake-null" sh "$HERE/../devnull.sh" "a fake suite" 2>"$T/u/devnull.err"
check "devnull guard: a regular file fails" [ $? -eq 1 ]
check "devnull guard: names the suite" grep -q "after suite: a fake suite" "$T/u/devnull.err"
sh "$HERE/../devnull.sh" "micc"
check "devnull guard: /dev/null is a character device" [ $? -eq 0 ]
# a failed compile leaves an earlier opcode file alone
cp "$HERE/neg/out_of_reach.mic" "$T/u/moves.mic"
(cd "$T/u" && "$MICC" moves.mic 2>/dev/null)
check "atomic: errors -> 1" [ $? -eq 1 ]
check "atomic: earlier moves.opc untouched" cmp -s "$GOLD/appendix_e.opc" "$T/u/moves.opc"
# an unwritable target: exit 2, target untouched, no temporary left over
mkdir "$T/u/dir.opc"
"$MICC" -l "$T/u/x.lst" -o "$T/u/dir.opc" "$GOLD/appendix_c.mic" 2>/dev/null
check "atomic: unwritable target -> 2" [ $? -eq 2 ]
check "atomic: no temporary left" [ -z "$(ls "$T/u" | grep 'dir\.opc\.')" ]
"$MICC" -o "$T/nodir/x.opc" -l "$T/nodir/x.lst" "$GOLD/appendix_c.mic" 2>/dev/null
check "atomic: missing directory -> 2" [ $? -eq 2 ]

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
