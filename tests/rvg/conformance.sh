#!/bin/sh
# Conformance of rvg --syntax-only: for every sentence, exactly the expected
# result line.
#   1. Our own set, always: tests/rvg/conformance/ (arm.syn, arm.lex,
#      sentin.arm; expected.tsv for --strategy backtrack, expected-queue.tsv
#      for --strategy queue and for the default strategy).
#   2. The peer set, when PEERDIR has it: the public reference's grammar,
#      sentences and results (bregs.syn, bregs.lex, sentin.*, expected.tsv).
# usage: conformance.sh RVG [PEERDIR]      (PEERDIR default ../../shared/peer-rvg)
RVG=${1:-./rvg}
PEER=${2:-../../shared/peer-rvg}
OWN=$(cd "$(dirname "$0")" && pwd)/conformance
pass=0; fail=0; skip=0
tmp=${TMPDIR:-/tmp}/rvg-conf.$$
trap 'rm -f "$tmp".*' EXIT

# compare WANT GOT LABEL: one check per line; a missing line is a failure
compare() {
  n=$(wc -l < "$1"); i=1
  while [ "$i" -le "$n" ]; do
    w=$(sed -n "${i}p" "$1"); g=$(sed -n "${i}p" "$2")
    if [ "$w" = "$g" ]; then pass=$((pass+1)); else
      fail=$((fail+1)); echo "conformance: $3 line $i: $(sed -n "${i}p" "$tmp.in")"
      echo "  want: $w"; echo "  got:  $g"; fi
    i=$((i+1))
  done
}

# ---- 1. our own grammar, both strategies
p0=$pass; f0=$fail
own() {       # own STRATEGY EXPECTED: every line, then sentin.arm whole
  cut -f1 "$OWN/$2" > "$tmp.in"
  cut -f2 "$OWN/$2" > "$tmp.want"
  "$RVG" --syntax-only --grammar "$OWN/arm.syn" --lexicon "$OWN/arm.lex" \
    ${1:+--strategy "$1"} < "$tmp.in" > "$tmp.got" 2> "$tmp.err" || { cat "$tmp.err"; fail=$((fail+1)); }
  compare "$tmp.want" "$tmp.got" "arm ${1:-default}"
  # the sentence file itself (comments, a blank line, trailing blanks, no
  # final newline) gives the same lines
  "$RVG" --syntax-only --grammar "$OWN/arm.syn" --lexicon "$OWN/arm.lex" \
    ${1:+--strategy "$1"} < "$OWN/sentin.arm" > "$tmp.all" 2>/dev/null
  if cmp -s "$tmp.all" "$tmp.want"; then pass=$((pass+1)); else
    fail=$((fail+1)); echo "conformance: arm ${1:-default}: sentin.arm differs from $2"; diff "$tmp.want" "$tmp.all" | head; fi
}
# the expected files list exactly the sentences of sentin.arm, in order
grep -v '%' "$OWN/sentin.arm" | sed 's/[ 	]*$//' | grep . > "$tmp.s"
for e in expected.tsv expected-queue.tsv; do
  if cut -f1 "$OWN/$e" | cmp -s - "$tmp.s"; then pass=$((pass+1)); else
    fail=$((fail+1)); echo "conformance: $e does not list the sentences of sentin.arm"; fi
done
own backtrack expected.tsv
own queue expected-queue.tsv
own "" expected-queue.tsv             # queue is the default strategy
echo "own conformance (arm: $(wc -l < "$OWN/expected.tsv") lines under backtrack, queue and the default, sentin.arm): $((pass-p0)) passed, $((fail-f0)) failed"

# ---- 2. the peer's data
# It lives beside the project (../shared), not in it: a user's fresh clone
# has none, and then this part is skipped, said once and counted; CI has it
# beside its clone, and it runs.
if [ ! -f "$PEER/expected.tsv" ]; then
  echo "conformance: SKIPPED: no peer data at $PEER (it is beside the project, not in it)"
  skip=1
else
  p0=$pass; f0=$fail
  cut -f1 "$PEER/expected.tsv" > "$tmp.in"
  cut -f2 "$PEER/expected.tsv" > "$tmp.want"
  "$RVG" --syntax-only --grammar "$PEER/bregs.syn" --lexicon "$PEER/bregs.lex" \
    --strategy backtrack < "$tmp.in" > "$tmp.got" 2> "$tmp.err" || { cat "$tmp.err"; fail=$((fail+1)); }
  compare "$tmp.want" "$tmp.got" "peer"
  # the sentin files themselves (comment lines skipped) give the same lines
  : > "$tmp.all"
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
  echo "peer conformance (bregs: 20 lines backtrack, sentin files, queue): $((pass-p0)) passed, $((fail-f0)) failed"
fi
echo "$pass passed, $fail failed, $skip skipped"
[ "$fail" = 0 ]
