#!/bin/sh
# End-to-end: English in, the planner's final world out, through the
# embedded SWI-Prolog.  usage: e2e.sh RVG   (run from rvg-c/)
RVG=${1:-./rvg}
case "$RVG" in /*) ;; *) RVG="$(pwd)/$RVG" ;; esac
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
pass=0; fail=0
WORK=$(mktemp -d "${TMPDIR:-/tmp}/rvg-e2e-work.XXXXXX")
RVG_WORDS=$WORK/words.pl; export RVG_WORDS   # never the user's own words
cd "$WORK" || exit 2   # MOVES.MIC and other planner files land here
tmp=${TMPDIR:-/tmp}/rvg-e2e.$$
check() {   # name, expected file, actual file
  if diff -u "$2" "$3" > "$tmp.diff"; then pass=$((pass+1)); else
    fail=$((fail+1)); echo "e2e FAILED: $1"; head -40 "$tmp.diff"; fi
}
# 1. Appendix F told in English ends in Appendix F's final world.
cat > "$tmp.f" <<'W'
part1 is located at: [3,3,2.5], oriented: [-90,0,1],
  features: [1,1,1].
part2 is located at: [3,3,1], oriented: [-90,0,1.5],
  features: [1.5,1.5,1.5].
part3 is located at: [3,3,0], oriented: [-90,0,2],
  features: [4,2,1].
The arm is located at: [3, 3, 5], Pitch=-90, Roll=0, Grip=3.

The gripper is holding: nothing.
yes
W
for s in "stack part1 on part2 on part3 at 3 3 0" \
         "Stack the small red cube on the green cube on the big blue block at [3,3,0]." \
         "please stack part1 on part2 on part3 at (3, 3, 0)"; do
  "$RVG" --world "$ROOT/tests/worlds/appendix_f.pl" --quiet --prolog -c "$s" -c "?- world" > "$tmp.out" 2>&1
  check "Appendix F: $s" "$tmp.f" "$tmp.out"
done
# 2. The assembly of 3.2.4 in English = the planner's goal typed in Prolog.
( cd "$ROOT" && swipl -q -g "create_prolog_flag(rvg_embedded,true,[]),use_module(prolog/planner),autoAnswer(yes),with_output_to(string(_),assemble(part1,part2,[8,0,0])),world" -t halt ) > "$tmp.want" 2>&1
echo yes >> "$tmp.want"
"$RVG" --quiet --prolog -c "assemble part1 and part2 at 8 0 0" -c "?- world" > "$tmp.out" 2>&1
check "assemble in English = assemble/3 in Prolog" "$tmp.want" "$tmp.out"
# 3. Conjoined commands and "it", then questions about the result.
"$RVG" --quiet -c "pick up part3 and put it at 2 5 0" -c "where is part3?" -c "what is the gripper holding?" > "$tmp.out" 2>&1
printf '%s\n' "part3 is at [2,5,0], on the table." "The gripper is holding nothing." > "$tmp.want"
check "pick up and put it" "$tmp.want" "$tmp.out"
# 4. Attributes live in the planner's world: insert, ask, remove, count.
"$RVG" --quiet -c "insert a blue cube called part4 at 3 3 0" -c "what colour is part4?" \
  -c "which parts are blue?" -c "remove part2" -c "how many parts are there?" -c "is part4 on the table?" > "$tmp.out" 2>&1
printf '%s\n' "part4 is blue." "part3 and part4." "Three of them: part1, part3 and part4." "Yes." > "$tmp.want"
check "insert/attributes/remove" "$tmp.want" "$tmp.out"
# 5. Put the red block on the green one, then what is on it.
"$RVG" --quiet -c "put the red block on the green one" -c "what is on part2?" -c "is part1 on part2?" > "$tmp.out" 2>&1
printf '%s\n' "part1 is on part2." "Yes." > "$tmp.want"
check "putOn by description" "$tmp.want" "$tmp.out"
# 5b. A dialogue on Appendix F's stack: descriptions with "on", "it", and
#     the planner's own clearing of part3's top reflected in the answers.
"$RVG" --world "$ROOT/tests/worlds/appendix_f.pl" --quiet --goals -c "what is on part1?" \
  -c "which parts are on part3?" -c "pick up the block on part1" -c "what is the gripper holding?" \
  -c "is there a cube under part2?" -c "put it at 6 0 0" -c "where is the green cube?" > "$tmp.out" 2>&1
cat > "$tmp.want" <<'W'
answer: part3 is on part1.
answer: part2.
goal: fetch(part3)
answer: The gripper is holding part3.
answer: No.
goal: placeAt([6,0,0])
answer: part2 is at [2,5,0], on the table.
W
check "dialogue on Appendix F's stack" "$tmp.want" "$tmp.out"
# 6. Failures give messages and a non-zero status, never a crash.
for s in "put part1 on part9" "fly to the moon" "pick up the cube" "stack part1 on part1 on part2" "put the red green block on part3"; do
  "$RVG" --quiet -c "$s" > "$tmp.out" 2>&1; rc=$?
  if [ "$rc" = 1 ] && [ -s "$tmp.out" ]; then pass=$((pass+1)); else
    fail=$((fail+1)); echo "e2e FAILED: '$s' should fail with status 1 and a message (rc=$rc)"; cat "$tmp.out"; fi
done
# 6b. Prolog errors from the planner come back as messages, never a crash,
#     a debugger prompt or an exit; the shell goes on with the next sentence.
"$RVG" --quiet --prolog -c "?- throw(oops)" -c "?- foo(" -c "?- atom_length(X, Y)" -c "?- halt" \
  -c "?- X = halt, call(X)" -c "?- exitsys" -c "?- halt(3)" \
  -c "?- loc(part1, [5,5,0], _)" -c "where is part1?" > "$tmp.out" 2>&1; rc=$?
cat > "$tmp.want" <<'W'
Prolog error: Unknown message: oops
Prolog error: Syntax error: Unexpected end of clause
Prolog error: atom_length/2: Arguments are not sufficiently instantiated
Prolog error: halt and exitsys would end rvg; say quit
Prolog error: halt and exitsys would end rvg; say quit
Exiting to the operating system.
Prolog error: halt and exitsys would end rvg; say quit
Prolog error: halt and exitsys would end rvg; say quit
yes
part1 is at [5,5,0], on the table.
W
check "Prolog errors are messages" "$tmp.want" "$tmp.out"
[ "$rc" = 1 ] && pass=$((pass+1)) || { fail=$((fail+1)); echo "e2e FAILED: status after Prolog errors was $rc, not 1"; }
# 6c. Without --prolog, a "?-" line runs nothing: not even a goal that
#     would write a file.
"$RVG" --quiet -c "?- open(pwned, write, S), close(S)" > "$tmp.out" 2>&1; rc=$?
printf '%s\n' 'Lines starting "?-" are Prolog goals; they run only when rvg is started with --prolog.' > "$tmp.want"
check "?- needs --prolog" "$tmp.want" "$tmp.out"
[ "$rc" = 1 ] && [ ! -e pwned ] && pass=$((pass+1)) || { fail=$((fail+1)); echo "e2e FAILED: a ?- line ran without --prolog (rc=$rc)"; }
printf '%s\n' "?- open(pwned2, write, S), close(S)" "where is part1?" | "$RVG" --quiet > "$tmp.out" 2>&1
[ ! -e pwned2 ] && pass=$((pass+1)) || { fail=$((fail+1)); echo "e2e FAILED: a piped ?- line ran without --prolog"; }
# 7. Sentences on standard input, the shell without a terminal.
printf '%s\n' "move the arm to 5 5 5" "where is the arm?" | "$RVG" --quiet > "$tmp.out" 2>&1
printf '%s\n' "The arm is at [5,5,5]." > "$tmp.want"
check "sentences on stdin" "$tmp.want" "$tmp.out"
# 8. The Editor: edits, a refused edit, try, and a save that round-trips:
#    the saved grammar and lexicon parse the corpus exactly as the originals.
cp "$ROOT/lexicon/robot.syn" "$tmp.syn"; cp "$ROOT/lexicon/robot.lex" "$tmp.lex"
printf '%s\n' "add e shove cat VERB attr task put" "try shove part1 at 3 3 0" \
  "add p BAD cond +NOPE change" "delete feature ZZZ" "add feature FOO" "delete feature FOO" \
  "delete e shove" "try shove part1 at 3 3 0" "save $tmp.s2.syn $tmp.s2.lex" "quit" \
  | "$RVG" edit --grammar "$tmp.syn" --lexicon "$tmp.lex" > "$tmp.out" 2>&1
cat > "$tmp.want" <<'W'
ok
parse succeeds: VERB:shove NP:NAME:part1 ATTACH_OBJ:PREP:at COORD:[3,3,0] CLOSE:.
refused: grammar:L:13: Expected ordering feature but found 'NOPE'
no syntactic feature ZZZ
ok
ok
ok
shove is not in lexicon
W
echo "saved $tmp.s2.syn and $tmp.s2.lex" >> "$tmp.want"
sed -e 1d -e 's/^refused: grammar:[0-9]*:/refused: grammar:L:/' "$tmp.out" > "$tmp.out2"
check "editor session" "$tmp.want" "$tmp.out2"
grep -v '^#' "$ROOT/tests/rvg/corpus.tsv" | cut -f1 | grep -v '^$' > "$tmp.sent"
"$RVG" --syntax-only --grammar "$ROOT/lexicon/robot.syn" --lexicon "$ROOT/lexicon/robot.lex" < "$tmp.sent" > "$tmp.a"
"$RVG" --syntax-only --grammar "$tmp.s2.syn" --lexicon "$tmp.s2.lex" < "$tmp.sent" > "$tmp.b"
check "editor save round-trips the robot grammar" "$tmp.a" "$tmp.b"
grep '^%' "$ROOT/lexicon/robot.syn" > "$tmp.c1"; grep '^%' "$tmp.s2.syn" > "$tmp.c2"
check "editor save keeps the grammar's comments" "$tmp.c1" "$tmp.c2"
grep '^%' "$ROOT/lexicon/robot.lex" > "$tmp.c1"; grep '^%' "$tmp.s2.lex" > "$tmp.c2"
check "editor save keeps the lexicon's comments" "$tmp.c1" "$tmp.c2"
# 8b. Only regular files are read, bounded, never blocking; the Editor's
#     save replaces a file atomically, through a symlink, never a directory.
out=$(timeout 10 "$RVG" --syntax-only --grammar /dev/zero --lexicon "$ROOT/lexicon/robot.lex" < "$tmp.sent" 2>&1); rc=$?
[ "$rc" = 1 ] && [ "$out" = "rvg: /dev/zero: is not a regular file" ] && pass=$((pass+1)) || {
  fail=$((fail+1)); echo "e2e FAILED: /dev/zero as a grammar (rc=$rc): $out"; }
mkfifo "$tmp.fifo"
out=$(timeout 10 "$RVG" --syntax-only --grammar "$tmp.fifo" --lexicon "$ROOT/lexicon/robot.lex" < "$tmp.sent" 2>&1); rc=$?
[ "$rc" = 1 ] && [ "$out" = "rvg: $tmp.fifo: is not a regular file" ] && pass=$((pass+1)) || {
  fail=$((fail+1)); echo "e2e FAILED: a FIFO as a grammar (rc=$rc): $out"; }
cp "$tmp.syn" "$tmp.real.syn"; ln -s "$tmp.real.syn" "$tmp.link.syn"; chmod 640 "$tmp.real.syn"
printf '%s\n' "add e shove cat VERB attr task put" "save $tmp.link.syn $tmp.s3.lex" "quit" \
  | "$RVG" edit --grammar "$tmp.syn" --lexicon "$tmp.lex" > "$tmp.out" 2>&1
[ -L "$tmp.link.syn" ] && [ "$(stat -c %a "$tmp.real.syn")" = 640 ] && grep -q '^ordering_features' "$tmp.real.syn" \
  && grep -q '^e shove' "$tmp.s3.lex" && pass=$((pass+1)) || {
  fail=$((fail+1)); echo "e2e FAILED: save through a symlink keeps the link and the mode"; cat "$tmp.out"; }
mkdir "$tmp.dir.syn"
printf '%s\n' "save $tmp.dir.syn $tmp.s4.lex" "quit" | "$RVG" edit --grammar "$tmp.syn" --lexicon "$tmp.lex" > "$tmp.out" 2>&1
grep -q "cannot save: $tmp.dir.syn: is a directory; not replaced" "$tmp.out" && [ -d "$tmp.dir.syn" ] \
  && [ -z "$(ls "$(dirname "$tmp")" | grep "$(basename "$tmp").dir.syn.")" ] && pass=$((pass+1)) || {
  fail=$((fail+1)); echo "e2e FAILED: save over a directory is refused, nothing left behind"; cat "$tmp.out"; }
rmdir "$tmp.dir.syn"; rm -f "$tmp.fifo" "$tmp.link.syn"
# 9. The robot on tmsim (CALC's simulator) through --port, when it is built.
if [ -x "$ROOT/calc/tmsim" ] && [ -f "$ROOT/prolog/robot.pl" ]; then
  "$ROOT/calc/tmsim" --link "$tmp.tty" --log "$tmp.tmlog" --quiet > /dev/null 2>&1 &
  tpid=$!
  i=0; while [ ! -e "$tmp.tty" ] && [ $i -lt 100 ]; do sleep 0.05; i=$((i+1)); done
  timeout 120 "$RVG" --port "$tmp.tty" --quiet -c "move the arm to 5 5 5" -c "where is the arm?" > "$tmp.out" 2>&1
  kill "$tpid" 2>/dev/null; wait "$tpid" 2>/dev/null
  printf '%s\n' "The arm is at [5,5,5]." > "$tmp.want"
  grep -v '^Connected to' "$tmp.out" > "$tmp.out2"
  check "--port on tmsim" "$tmp.want" "$tmp.out2"
  if grep -q '@STEP' "$tmp.tmlog"; then pass=$((pass+1)); else fail=$((fail+1)); echo "e2e FAILED: tmsim got no @STEP"; fi
else
  echo "e2e: calc/tmsim not built, --port test skipped"
fi
# 9. Without --quiet: a command that prints nothing itself is answered "OK."
#    (as SHRDLU does), and a failed task's reason is said once, by the planner.
"$RVG" -c "rotate the gripper 90 degrees" > "$tmp.out" 2>&1
printf '%s\n' "OK." > "$tmp.want"
check "a silent command is answered OK." "$tmp.want" "$tmp.out"
"$RVG" -c "stack part1 on part2 on part1 at 3 3 0" > "$tmp.out" 2>&1
printf '%s\n' "I cannot stack part1 on part2 on part1 at [3,3,0]: part1 and part2 and part1 are not unique! Aborting. Nothing was done." > "$tmp.want"
check "a failure is explained once" "$tmp.want" "$tmp.out"
rm -f "$tmp".*
cd / && rm -rf "$WORK"
echo "rvg end-to-end: $pass passed, $fail failed"
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
