#!/bin/sh
# The English corpus: every line of corpus.tsv is a command or question
# and the planner goal(s) or answer it must produce, each from the initial
# world (rvg --reset).  Output lines of one sentence are joined by " | ";
# "goal: " and "answer: " prefixes are dropped.
# usage: corpus.sh RVG [STRATEGY]       (run from rvg-c/)
RVG=${1:-./rvg}
case "$RVG" in /*) ;; *) RVG="$(pwd)/$RVG" ;; esac
STRAT=${2:-queue}
DIR=$(cd "$(dirname "$0")" && pwd)
tmp=${TMPDIR:-/tmp}/rvg-corpus.$$
grep -v '^#' "$DIR/corpus.tsv" | grep -v '^$' > "$tmp.tsv"
set --
while IFS='	' read -r s want; do set -- "$@" -c "$s"; done < "$tmp.tsv"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/rvg-corpus-work.XXXXXX")
RVG_WORDS=$WORK/words.pl; export RVG_WORDS   # never the user's own words
( cd "$WORK" && "$RVG" --strategy "$STRAT" --reset --quiet --goals --echo "$@" ) 2>&1 \
  | sed "s#$WORK/#WORK/#g" > "$tmp.out"  # MOVES.MIC and pictures land in WORK, said as WORK/
awk -v tsv="$tmp.tsv" '
  function flush() { if (n) { got[n] = cur } }
  BEGIN { FS = "\t"; while ((getline line < tsv) > 0) { split(line, f, "\t"); m++; sent[m] = f[1]; want[m] = f[2] } }
  /^> / { flush(); n++; cur = ""; next }
  { l = $0; sub(/^goal: /, "", l); sub(/^answer: /, "", l); cur = (cur == "" ? l : cur " | " l) }
  END { flush();
    for (i = 1; i <= m; i++) {
      if (got[i] == want[i]) pass++;
      else { fail++; printf "corpus FAILED: %s\n  want: %s\n  got:  %s\n", sent[i], want[i], got[i] }
    }
    printf "rvg corpus (%s): %d sentences, %d passed, %d failed\n", strat, m, pass, fail
    printf "%d passed, %d failed\n", pass, fail
    exit fail > 0
  }' strat="$STRAT" "$tmp.out"
st=$?
rm -f "$tmp.tsv" "$tmp.out"; rm -rf "$WORK"
exit $st
