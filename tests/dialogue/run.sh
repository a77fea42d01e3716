#!/bin/sh
# tests/dialogue/run.sh -- run a dialogue file's turns in order in one rvg
# shell and check each answer and, for a command, the world afterwards.
#
# usage: run.sh [DIALOGUE [WORLD]]
#   DIALOGUE  default tests/dialogue/shrdlu.txt (its header has the format)
#   WORLD     default: the "world:" line at the top of DIALOGUE if any,
#             else tests/worlds/shrdlu.pl for shrdlu.txt; "builtin" for
#             the built-in cell
#   RVG       environment: the rvg binary (default rvg-c/rvg)
#
# The turns go to rvg on a pipe (--quiet --yes --echo), each followed by
# "show the world", which is no request and changes nothing.  A turn:
#   now               must give its answer (and world): else it FAILS;
#   later             must change nothing and refuse or say it does not
#                     understand (a refusal: see REFUSAL below); an answer
#                     or an action it was not meant to give FAILS it;
#   later after M,..  must change nothing; its answer is judged as a
#                     "later" turn's once every turn M passes.
# A turn passes when its answer (and world) are the expected ones.
# Prints one line per turn that is not a plain pass, then "N/T turns
# pass"; exits 1 when a turn failed.
set -u
HERE=$(cd "$(dirname "$0")" && pwd)
TOP=$(cd "$HERE/../.." && pwd)
FILE=${1:-$HERE/shrdlu.txt}
case "$FILE" in /*) ;; *) FILE=$(pwd)/$FILE ;; esac
RVG=${RVG:-$TOP/rvg-c/rvg}
[ -f "$FILE" ] || { echo "run.sh: no dialogue file $FILE" >&2; exit 2; }
[ -x "$RVG" ] || { echo "run.sh: no rvg at $RVG (build with make)" >&2; exit 2; }
if [ $# -ge 2 ]; then
  WORLD=$2
  case "$WORLD" in /*|builtin) ;; *) WORLD=$(pwd)/$WORLD ;; esac
else
  WORLD=$(sed -n 's/^world-file: *//p' "$FILE" | head -1)
  [ -n "$WORLD" ] || WORLD=$TOP/tests/worlds/shrdlu.pl
  case "$WORLD" in /*|builtin) ;; *) WORLD=$TOP/$WORLD ;; esac
fi
WORK=$(mktemp -d "${TMPDIR:-/tmp}/rvg-dialogue.XXXXXX") || exit 2
trap 'rm -rf "$WORK"' EXIT INT TERM

# The input: "show the world" first (the start), then each turn's line,
# its replies, and "show the world".
awk '
  BEGIN { print "show the world" }
  /^turn / { if (n++) print "show the world" }
  /^say: /   { sub(/^say: /, ""); print }
  /^reply: / { sub(/^reply: /, ""); print }
  END { if (n) print "show the world" }
' "$FILE" > "$WORK/in"

if [ "$WORLD" = builtin ]; then set -- ; else set -- --world "$WORLD"; fi
( cd "$WORK" && "$RVG" --quiet --yes --echo "$@" < "$WORK/in" > "$WORK/out" 2>&1 )

# Blocks of output start at "> TEXT" (--echo).  Block 1 is the start
# world; then each turn's block (its replies, when the turn asked back,
# are inside it; a reply nobody asked for is a block of its own and is
# added to the turn's answer), then its world.
awk -v file="$FILE" '
  function world_of(b,    k, n, ls, w, name, loc) {
    n = split(blk[b], ls, "\n"); w = ""
    for (k = 1; k <= n; k++) {
      if (ls[k] !~ /^[^ :]+: an? /) continue
      name = ls[k]; sub(/:.*/, "", name)
      if (ls[k] ~ /, in the gripper\.$/) loc = "gripper"
      else { loc = ls[k]; sub(/^.*, at \[/, "[", loc); sub(/\].*$/, "]", loc) }
      w = w (w == "" ? "" : " ") name "@" loc
    }
    return w
  }
  function refusal(a) {
    return a ~ /^I don.t know the word / || a ~ /^I don.t understand/ ||
           a ~ /^I can.t/ || a ~ /^I cannot/ || a ~ /Nothing was done\.$/ ||
           a ~ /^I.m not sure what you mean/ || a ~ /All right, I did nothing\.$/ ||
           a ~ /^I never / || a ~ /^There is no .* in the world\./ ||
           a ~ /^Which part do you mean\?/
  }
  BEGIN {
    while ((getline l < file) > 0) {
      if (l ~ /^turn /) { t++; split(l, f, " "); num[t] = f[2]; st[t] = f[3]
                          dep[t] = (f[4] == "after") ? f[5] : ""; want[t] = ""; wworld[t] = "" }
      else if (l ~ /^answer: /) { sub(/^answer: /, "", l); want[t] = l }
      else if (l ~ /^world: /)  { sub(/^world: /, "", l); wworld[t] = l }
      else if (l ~ /^say: /)    { sub(/^say: /, "", l); say[t] = l }
    }
    T = t
  }
  /^> / { b++; echo[b] = substr($0, 3); blk[b] = ""; next }
  { if (b) blk[b] = (blk[b] == "" ? $0 : blk[b] "\n" $0) }
  END {
    p = 1; prev = world_of(1)
    for (t = 1; t <= T; t++) {
      p++
      if (echo[p] != say[t]) { printf "turn %s: rvg output out of step (\"%s\" for \"%s\")\n", num[t], echo[p], say[t]; fail++; break }
      a = blk[p]
      while (p + 1 <= b && echo[p+1] != "show the world") { p++; a = a "\n(reply typed as a sentence) " echo[p] "\n" blk[p] }
      p++; w = world_of(p)
      gsub(/\n/, " | ", a); if (a == "") a = "OK."
      judged = 1
      if (dep[t] != "") { nd = split(dep[t], ds, ","); for (k = 1; k <= nd; k++) if (!okn[ds[k]]) judged = 0 }
      ok[t] = judged && (a == want[t]) && (wworld[t] == "" ? w == prev : w == wworld[t])
      okn[num[t]] = ok[t]
      if (ok[t]) { pass++; if (st[t] != "now") printf "turn %s passes (marked later: mark it now)\n", num[t]; prev = w; continue }
      bad = ""
      if (st[t] != "now" && w == prev) { if (!judged) waiting++; else if (refusal(a)) refused++ }
      if (st[t] == "now") bad = "a turn marked now failed"
      else if (w != prev) bad = "a turn not handled yet changed the world"
      else if (judged && !refusal(a)) bad = "a turn not handled yet gave an answer that is neither the expected one nor a refusal"
      if (bad != "") {
        fail++
        printf "turn %s FAILED: %s\n  say:  %s\n  want: %s\n  got:  %s\n", num[t], bad, say[t], want[t], a
        if (wworld[t] != "" || w != prev) printf "  want world: %s\n  got world:  %s\n", (wworld[t] != "" ? wworld[t] : prev), w
      }
      prev = w
    }
    if (refused + waiting) printf "not yet: %d refused, %d waiting on earlier turns\n", refused, waiting
    printf "%d/%d turns pass\n", pass, T
    exit fail > 0
  }' "$WORK/out"
