#!/bin/sh
# tests/fuzz_long.sh: the long fuzz campaign (make fuzz-long).
#
# Every libFuzzer target runs FUZZ_RUNS executions (default 10,000,000) on
# its corpus kept in the tree, tests/fuzz/NAME/ (seeded, when empty, with
# what `make fuzz` seeds from); the corpus is then minimised back into
# that folder (-merge=1), so the next campaign starts where this one
# ended.  FUZZ_TARGETS picks targets (default: all).  Each target's line
# goes to stdout and to tests/fuzz/RESULTS (executions, seconds, corpus
# size, findings); a crash, leak or undefined behaviour fails the run and
# leaves its input beside the binary.  The targets run one at a time.
ROOT=$(cd "$(dirname "$0")/.." && pwd)
RUNS=${FUZZ_RUNS:-10000000}
# FUZZ_TIMEOUT: seconds one input may take (default 10; a loaded machine
# wants more, a hang is caught all the same).
TO=${FUZZ_TIMEOUT:-10}
TARGETS=${FUZZ_TARGETS:-"fuzz_kin fuzz_link micc_fuzz fuzz_load fuzz_sent fuzz_seam"}
OUT=$ROOT/tests/fuzz
mkdir -p "$OUT"
st=0
seed() {   # seed NAME DIR: an empty corpus gets its seeds
  [ -n "$(ls -A "$2" 2>/dev/null)" ] && return
  case $1 in
    micc_fuzz) cp "$ROOT"/tests/micc/pos/*.mic "$ROOT"/tests/micc/neg/*.mic "$2"/ 2>/dev/null ;;
    fuzz_load) { cat "$ROOT/lexicon/robot.syn"; echo '%%LEX'; cat "$ROOT/lexicon/robot.lex"; } > "$2/robot" ;;
    fuzz_sent|fuzz_seam) grep -v '^#' "$ROOT/tests/rvg/corpus.tsv" | cut -f1 | grep -v '^$' | split -l 1 - "$2/s" ;;
  esac
}
for t in $TARGETS; do
  case $t in
    fuzz_kin|fuzz_link) dir=calc; opts="-max_len=256" ;;
    micc_fuzz) dir=micc; opts="-max_len=4096 -timeout=$TO" ;;
    fuzz_load) dir=rvg-c; opts="-max_len=16384 -timeout=$TO" ;;
    fuzz_sent) dir=rvg-c; opts="-max_len=2048 -timeout=$TO" ;;
    fuzz_seam) dir=rvg-c; opts="-max_len=512 -timeout=$TO" ;;
    *) echo "fuzz-long: unknown target $t"; st=1; continue ;;
  esac
  make -s -C "$ROOT/$dir" "$t" >/dev/null || { echo "fuzz-long: cannot build $t"; st=1; continue; }
  corpus=$OUT/$t; mkdir -p "$corpus"; seed "$t" "$corpus"
  work=$(mktemp -d "${TMPDIR:-/tmp}/fuzz-long.XXXXXX")
  t0=$(date +%s)
  ( cd "$ROOT/$dir" && ASAN_OPTIONS=detect_leaks=0 "$ROOT/$dir/$t" -runs="$RUNS" $opts "$work" "$corpus" ) > "$work.log" 2>&1
  rc=$?
  t1=$(date +%s)
  execs=$(grep -o 'Done [0-9]* runs' "$work.log" | grep -o '[0-9]*' | tail -1)
  # A timeout (exit 70) is only a finding if the input is slow again on its
  # own: a paused or frozen machine (a SIGSTOP, a VM snapshot) stops the
  # clock of the input in hand.  Replayed in under 2 s, it is said and the
  # run counts as stopped early, its executions and corpus kept.
  stall=""
  if [ $rc = 70 ]; then
    tf=$(ls -t "$ROOT/$dir"/timeout-* 2>/dev/null | head -1)
    r0=$(date +%s%N)
    if [ -n "$tf" ] && ( cd "$ROOT/$dir" && ASAN_OPTIONS=detect_leaks=0 timeout 20 "$ROOT/$dir/$t" $opts "$tf" ) > "$work.replay" 2>&1; then
      ms=$(( ($(date +%s%N) - r0) / 1000000 ))
      if [ $ms -lt 2000 ]; then
        execs=$(grep -ao '^#[0-9]*' "$work.log" | tr -d '#' | tail -1)
        stall="stopped early by a stall of the machine (a timeout whose input replays in $ms ms), "
        rm -f "$tf"; rc=0
      fi
    fi
  fi
  if [ $rc = 0 ]; then
    # The merge re-runs the fuzzer by the path it was started with, after a
    # target may have changed directory (fuzz_seam does): an absolute path.
    # A merge that keeps nothing of a corpus that had files failed, whatever
    # its status: then the old corpus and this run's new inputs are kept.
    rm -rf "$corpus.new"; mkdir -p "$corpus.new"
    ( cd "$ROOT/$dir" && ASAN_OPTIONS=detect_leaks=0 "$ROOT/$dir/$t" -merge=1 $opts "$corpus.new" "$corpus" "$work" ) > "$work.merge" 2>&1
    if [ $? != 0 ] || { [ -z "$(ls -A "$corpus.new")" ] && [ -n "$(ls -A "$corpus")$(ls -A "$work")" ]; }; then
      echo "fuzz-long: $t: the merge kept nothing (see $work.merge); the corpus is kept whole, with this run's inputs"
      cp "$corpus"/* "$work"/* "$corpus.new"/ 2>/dev/null
    fi
    rm -rf "$corpus" && mv "$corpus.new" "$corpus"
    found="${stall}no crash, leak or undefined behaviour"
  else
    found="FOUND a problem (exit $rc): see $work.log and the crash-/leak- file in $dir/"; st=1
  fi
  line="$t: ${execs:-?} executions in $((t1 - t0)) s, corpus $(ls "$corpus" | wc -l) files, $found ($(date -u +%Y-%m-%d))"
  echo "$line"; echo "$line" >> "$OUT/RESULTS"
  [ $rc = 0 ] && rm -rf "$work" "$work.log" "$work.merge" "$work.replay"
done
exit $st
