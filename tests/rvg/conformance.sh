#!/bin/sh
# Peer conformance: rvg --syntax-only --strategy backtrack must print, for
# every sentence of the reference's expected.tsv, exactly its result line.
# usage: conformance.sh RVG PEERDIR        (PEERDIR = ../shared/peer-rvg)
RVG=${1:-./rvg}
PEER=${2:-../../shared/peer-rvg}
pass=0; fail=0
# The peer data lives beside the project (../shared), not in it: a user's
# fresh clone has none, and then this suite is skipped, said once and
# counted; CI has it beside its clone, and the suite runs.
if [ ! -f "$PEER/expected.tsv" ]; then
  echo "conformance: SKIPPED: no peer data at $PEER (it is beside the project, not in it)"
  echo "0 passed, 0 failed, 1 skipped"; exit 0
fi
tmp=${TMPDIR:-/tmp}/rvg-conf.$$
cut -f1 "$PEER/expected.tsv" > "$tmp.in"
cut -f2 "$PEER/expected.tsv" > "$tmp.want"
"$RVG" --syntax-only --grammar "$PEER/bregs.syn" --lexicon "$PEER/bregs.lex" \
  --strategy backtrack < "$tmp.in" > "$tmp.got" 2> "$tmp.err" || { cat "$tmp.err"; fail=$((fail+1)); }
n=$(wc -l < "$tmp.want")
i=1
while [ "$i" -le "$n" ]; do
  w=$(sed -n "${i}p" "$tmp.want"); g=$(sed -n "${i}p" "$tmp.got")
  if [ "$w" = "$g" ]; then pass=$((pass+1)); else
    fail=$((fail+1)); echo "conformance: line $i: $(sed -n "${i}p" "$tmp.in")"
    echo "  want: $w"; echo "  got:  $g"; fi
  i=$((i+1))
done
# the sentin files themselves (comment lines skipped) give the same lines
for f in bregs wh rel; do
  "$RVG" --syntax-only --grammar "$PEER/bregs.syn" --lexicon "$PEER/bregs.lex" \
    --strategy backtrack < "$PEER/sentin.$f" >> "$tmp.all" 2>/dev/null
done
if cmp -s "$tmp.all" "$tmp.want"; then pass=$((pass+1)); else
  # order of expected.tsv is bregs, wh, rel
  fail=$((fail+1)); echo "conformance: sentin.* files differ from expected.tsv"; diff "$tmp.want" "$tmp.all" | head; fi
# the queue strategy keeps every path: it agrees on 18 lines, parses the
# garden path (line 1) and reports a longer furthest trace on line 17
"$RVG" --syntax-only --grammar "$PEER/bregs.syn" --lexicon "$PEER/bregs.lex" \
  --strategy queue < "$tmp.in" > "$tmp.q" 2>/dev/null
d=$(diff "$tmp.want" "$tmp.q" | grep -c "^[0-9]")
l1=$(sed -n 1p "$tmp.q"); l17=$(sed -n 17p "$tmp.q")
case "$l1" in "parse succeeds: NP:DET:the NOUN:horse storeRel:REDRELC:PASSIVE:V:raced"*) ok1=1;; *) ok1=0;; esac
case "$l17" in "Parse fails at: "*) ok17=1;; *) ok17=0;; esac
if [ "$d" = 2 ] && [ "$ok1" = 1 ] && [ "$ok17" = 1 ]; then pass=$((pass+1)); else
  fail=$((fail+1)); echo "conformance: queue strategy differs from the reference beyond lines 1 and 17"; diff "$tmp.want" "$tmp.q"; fi
rm -f "$tmp.in" "$tmp.want" "$tmp.got" "$tmp.err" "$tmp.all" "$tmp.q"
echo "peer conformance (bregs: 20 lines backtrack, sentin files, queue): $pass passed, $fail failed"
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
