#!/bin/sh
# Peer conformance: rvg --syntax-only --strategy backtrack must print, for
# every sentence of the reference's expected.tsv, exactly its result line.
# usage: conformance.sh RVG PEERDIR        (PEERDIR = ../shared/peer-rvg)
RVG=${1:-./rvg}
PEER=${2:-../../shared/peer-rvg}
pass=0; fail=0
if [ ! -f "$PEER/expected.tsv" ]; then
  echo "conformance: $PEER/expected.tsv not found"; echo "0 passed, 1 failed"; exit 1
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
rm -f "$tmp.in" "$tmp.want" "$tmp.got" "$tmp.err" "$tmp.all"
echo "peer conformance (bregs, backtrack): $pass passed, $fail failed"
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
