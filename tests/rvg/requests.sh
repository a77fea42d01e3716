#!/bin/sh
# Requests done whole or refused whole, and questions back a person (or a
# pipe) can answer: every example of the issue that moved Pragma into
# Prolog, as a test.  usage: requests.sh RVG   (run from rvg-c/)
RVG=${1:-./rvg}
case "$RVG" in /*) ;; *) RVG="$(pwd)/$RVG" ;; esac
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
W=$ROOT/tests/worlds
pass=0; fail=0
WORK=$(mktemp -d "${TMPDIR:-/tmp}/rvg-requests.XXXXXX")
RVG_WORDS=$WORK/words.pl; export RVG_WORDS   # never the user's own words
cd "$WORK" || exit 2          # MOVES.MIC and anything else lands here
trap 'cd /; rm -rf "$WORK"' EXIT
ok()  { pass=$((pass+1)); }
bad() { fail=$((fail+1)); echo "requests FAILED: $*"; }
# same NAME WANT GOT
same() { if [ "$2" = "$3" ]; then ok; else bad "$1"; printf '  want: %s\n  got:  %s\n' "$2" "$3" | sed 's/$/|/'; fi; }
# lines: the output joined with " | "
lines() { tr '\n' '|' | sed 's/|$//; s/|/ | /g'; }

# -- gapping: "put A on B and C on D" is two putOns, both done
out=$("$RVG" --world "$W/six_parts.pl" --quiet --goals -c "put part1 on part2 and part5 on part6" \
      -c "is part5 on part6?" 2>&1 | lines)
same "gapping" "goal: putOn(part1,part2) | goal: putOn(part5,part6) | answer: Yes." "$out"

# -- several sentences on one line, "it" across them, ", then"
out=$("$RVG" --quiet --goals -c "Pick up part2. Put it on part1. Then put part3 at 2 5 0." \
      -c "where is part2?" 2>&1 | lines)
same "several sentences" "goal: fetch(part2) | goal: putOn(part2,part1) | goal: fetchFromTo(part3,[2,5,0]) | answer: part2 is at [5,5,1], on part1." "$out"

# -- a modifier on the destination: "the block on part3" is part2
out=$("$RVG" --quiet --goals -c "put part2 on part3" -c "put part1 on the block on part3" \
      -c "what is on part3?" 2>&1 | lines)
same "destination with a modifier" "goal: putOn(part2,part3) | goal: putOn(part1,part2) | answer: part2 is on part3." "$out"
out=$("$RVG" --quiet --goals -c "put part2 on part3" -c "put the block on part3 on part1" 2>&1 | lines)
same "object with a modifier" "goal: putOn(part2,part3) | goal: putOn(part2,part1)" "$out"

# -- conjoined objects: refused whole, with the reason; nothing moves
out=$("$RVG" --quiet --goals -c "put part1 and part2 on part3" -c "where is part1?" 2>&1 | lines)
same "two parts on one" "Only one part fits on part3. To stack them, say \"put part1 on part3 and part2 on part1\". | answer: part1 is at [5,5,0], on the table." "$out"
out=$("$RVG" --quiet -c "pick up part1 and part2" 2>&1 | lines); rc=$?
same "pick up two" "The gripper holds one part at a time: say which one to pick up first." "$out"
"$RVG" --quiet -c "pick up part1 and part2" >/dev/null 2>&1; same "pick up two: status" 1 "$?"
out=$("$RVG" --quiet --goals -c "remove part1 and part2" -c "how many parts are there?" 2>&1 | lines)
same "remove two" "goal: remove(part1) | goal: remove(part2) | answer: One: part3." "$out"

# -- no silent cap: ten clauses run ten goals
s="rotate the gripper 5 degrees"
for i in 2 3 4 5 6 7 8 9 10; do s="$s and rotate the gripper $i degrees"; done
n=$("$RVG" --quiet --goals -c "$s" 2>&1 | grep -c '^goal: rotateGripper')
same "ten clauses, ten goals" 10 "$n"

# -- the whole request is checked before the first motion
out=$("$RVG" --quiet --goals -c "put part1 at 2 5 0 and put part2 at 30 0 0" -c "where is part1?" 2>&1 | lines)
same "refused before it starts" "Part 2 of your request (move part2 to [30,0,0]) cannot be done: [30,0,0] is out of range: beyond reach. Nothing was done. | answer: part1 is at [5,5,0], on the table." "$out"
"$RVG" --quiet -c "put part1 at 2 5 0 and put part2 at 30 0 0" >/dev/null 2>&1
same "refused: status" 1 "$?"

# -- presuppositions are checked against the scene
out=$("$RVG" --quiet --goals -c "pick up part1 on part3" -c "what is the gripper holding?" 2>&1 | lines)
same "name with a modifier" "part1 is not on part3. | answer: The gripper is holding nothing." "$out"

# -- one world model: "on" with rotation, as the planner sees it
out=$("$RVG" --world "$W/rotated.pl" --quiet -c "is part1 on part3?" -c "where is part1?" \
      -c "what is under part1?" 2>&1 | lines)
same "rotation" "Yes. | part1 is at [8,1.5,1], on part3. | part3 is under part1." "$out"
out=$(cd "$ROOT" && swipl -q -g "create_prolog_flag(rvg_embedded,true,[]),use_module(prolog/planner),initialize('tests/worlds/rotated.pl')" \
      -g "current_world(W),world:world_rests_on(W,part1,part3),write(planner_agrees)" -t halt 2>/dev/null | tail -1)
same "rotation: the planner agrees" "planner_agrees" "$out"

# -- no silent limits: 65 parts, full precision, any path
{ i=0
  for x in 4 5 6 7 8 9 10; do for y in -5 -4 -3 -2 -1 0 1 2 3 4; do
    i=$((i+1)); [ $i -le 65 ] || continue
    echo "loc(p$i, [$x,$y,0], [-90,0,0.5]). feat(p$i, [0.5,0.5,0.5])."
  done; done
  echo "arm([5,0,5], [-90,0,3]). holding(nothing)."; } > "$WORK/big.pl"
out=$("$RVG" --world "$WORK/big.pl" --quiet -c "how many parts are there?" 2>&1 | cut -d: -f1)
same "65 parts" "65 of them" "$out"
out=$("$RVG" --world "$WORK/big.pl" --quiet -c "where is p65?" 2>&1)
same "65 parts: the last one" "p65 is at [10,-1,0], on the table." "$out"
out=$("$RVG" --quiet --goals -c "move part1 to 3.1234567 4.000000001 0" -c "where is part1?" 2>&1 | lines)
same "precision" "goal: fetchFromTo(part1,[3.1234567,4.000000001,0]) | answer: part1 is at [3.1234567,4.000000001,0], on the table." "$out"
mkdir -p "$WORK/it's here"; cp "$W/six_parts.pl" "$WORK/it's here/w'1.pl"
out=$("$RVG" --world "$WORK/it's here/w'1.pl" --quiet -c "how many cubes are there?" 2>&1 | cut -d: -f1)
same "a world path with apostrophes" "Five of them" "$out"

# -- a quoted name is a name, never code
out=$("$RVG" --quiet -c "insert a cube called \"a);shell('touch pwned');x=(y\" at 3 3 0" \
      -c "how many parts are there?" 2>&1 | lines)
same "quoted name" "Four of them: part1, part2, part3 and a);shell('touch pwned');x=(y." "$out"
[ ! -e pwned ] && [ ! -e touchpwned ] && ok || bad "quoted name ran code"

# -- a quoted name keeps its spaces and case, in every sentence
out=$("$RVG" --quiet --goals -c "insert a red cube called 'My Part' at 3 3 0" -c "put 'My Part' on part3" \
      -c "what is on part3?" 2>&1 | grep -v set_attr | lines)
same "a name with a space" "goal: insert('My Part',[3,3,0],[1.5,1.5,1.5]) | goal: putOn('My Part',part3) | answer: My Part is on part3." "$out"

# -- questions back, answered by the next line of a pipe
q() { printf '%s\n' "$@" | "$RVG" --quiet --goals 2>&1 | lines; }
same "which: a number" "Which cube do you mean: part1 or part2? |   1. part1   2. part2   (a name, a number, a description, or \"never mind\") | which? 2 | goal: fetch(part2)" \
  "$(q "pick up the cube" 2)"
same "which: a description" "fetch(part2)" "$(q "pick up the cube" "the green one" | sed 's/.*goal: //')"
same "which: a name" "fetch(part1)" "$(q "pick up the cube" "part1" | sed 's/.*goal: //')"
same "which: never mind" "which? never mind | All right, I did nothing. | answer: The gripper is holding nothing." \
  "$(q "pick up the cube" "never mind" "what is the gripper holding?" | sed 's/.*\(which? \)/\1/')"
same "which: then it" "goal: fetch(part2) | goal: remove(part2)" \
  "$(q "pick up the cube" 2 "remove it" | sed 's/.*which? 2 | //')"
same "create: 3 3 0" "goal: insert(part9,[3,3,0],[1.5,1.5,1.5]) | goal: set_attr(part9,shape,cube) | goal: set_attr(part9,size,medium) | goal: fetch(part9) | answer: part9 is at [3,3,0], in the gripper." \
  "$(q "pick up part9" "3 3 0" "where is part9?" | sed 's/.*create? 3 3 0 | //')"
same "create: at 3 3 0" "goal: insert(part9,[3,3,0],[1.5,1.5,1.5])" \
  "$(q "pick up part9" "at 3 3 0" | sed 's/.*create? at 3 3 0 | //; s/ | goal: set_attr.*//')"
same "create: no" "create? no | All right, I did nothing." "$(q "pick up part9" "no" | sed 's/.*\(create? \)/\1/')"
# -- statements and new words: names and answers after a rename, a defined
#    noun checked and built, the words saved and read back by a new shell
#    (RVG_WORDS), and a words file that cannot be written refused
same "rename: later sentences and answers" "goal: rename(part3,superblock) | answer: superblock is at [8,0,0], on the table. | answer: superblock is at [8,0,0], on the table. | answer: part1 is to the left of superblock." \
  "$(q "call the biggest block superblock" "where is superblock?" "where is part3?" "what is to the left of superblock?")"
same "define and build" "answer: I understand: a tower is a stack of three parts. | answer: No. | answer: I will build a tower: part1 on part2 on part3. | goal: stack(part1,part2,part3,[8,0,0]) | answer: Yes: part1 on part2 on part3." \
  "$(q "a tower is a stack of three parts" "are there any towers?" "build one" "are there any towers?")"
same "define: a kind of part" "answer: I understand: a widget is a red cube. | goal: fetch(part1)" "$(q "a widget is a red cube" "pick up the widget")"
same "build: not enough parts" "answer: I understand: a tower is a stack of four parts. | I need four parts of the right kind for a tower, and I cannot find them." \
  "$(q "a tower is a stack of four parts" "build a tower")"
same "ownership" "goal: set_attr(part1,owner,user) | answer: I understand. | answer: Yes. | answer: No. | answer: part1." \
  "$(q "part1 is mine" "do i own part1?" "do i own part2?" "which parts do i own?")"
out=$(RVG_WORDS="$WORK/saved/words.pl" "$RVG" --quiet -c "a tower is a stack of three parts" -c "call part3 superblock" -c "save the words" 2>&1 | lines)
same "save the words: says where" "I understand: a tower is a stack of three parts. | I saved 1 word(s) and 1 name(s) in $WORK/saved/words.pl; the shell reads them when it starts." "$out"
out=$(RVG_WORDS="$WORK/saved/words.pl" "$RVG" --quiet -c "are there any towers?" -c "where is superblock?" 2>&1 | lines)
same "saved words: read by a new shell" "No. | part3 is at [8,0,0], on the table." "$out"
out=$("$RVG" --quiet -c "are there any towers?" 2>&1 | lines)
same "unsaved words: forgotten" "I don't know the word \"towers\"." "$out"
mkdir -p "$WORK/wdir"
out=$(RVG_WORDS="$WORK/wdir" "$RVG" --quiet -c "save the words" 2>&1 | lines); rc=$?
same "save the words: a directory is refused" "I could not save the words: $WORK/wdir: it is a directory." "$out"
printf 'word(ok, like(np([kind(part)],[]))).\nshell(rm).\n:- halt.\n' > "$WORK/bad-words.pl"
out=$(RVG_WORDS="$WORK/bad-words.pl" "$RVG" --quiet -c "pick up the ok" 2>&1 | lines)
same "words file: data, never run" "rvg: $WORK/bad-words.pl:2: not a word or a name, skipped | rvg: $WORK/bad-words.pl:3: not a word or a name, skipped | Which ok do you mean: part1, part2 or part3?" "$out"

# -- "on top of" in a question: directly on, or anywhere up the pile?  Asked
#    only when the two readings answer differently, then remembered
same "on top of: asked, 2" "which? 2 | answer: Two of them: part1 and part2. | answer: part1 and part2." \
  "$(q "put part1 on part3" "put part2 on part1" "how many parts are on top of part3?" 2 "what is on top of part3?" | sed 's/.*\(which? \)/\1/')"
same "on top of: asked, 1" "which? 1 | answer: One: part1." \
  "$(q "put part1 on part3" "put part2 on part1" "how many parts are on top of part3?" 1 | sed 's/.*\(which? \)/\1/')"
same "on top of: the question" "I'm not sure what you mean by \"on top of\" in the phrase \"on top of part3\". Do you mean:" \
  "$(q "put part1 on part3" "put part2 on part1" "how many parts are on top of part3?" 2 | sed 's/^goal: putOn(part1,part3) | goal: putOn(part2,part1) | //; s/ |   1\..*//')"
same "on top of: one reading" "answer: part1 is on part3." "$(q "put part1 on part3" "what is on top of part3?" | sed 's/^goal: putOn(part1,part3) | //')"

same "create: end of input" "create? (no answer) | No answer was given, so I did nothing." "$(q "pick up part9" | sed 's/.*\(create? \)/\1/')"
# the planner's own question, asked before anything moves
out=$(printf '%s\n' "pick up part3" "n" "where is part2?" | "$RVG" --world "$W/appendix_f.pl" --quiet 2>&1 | lines)
same "planner question: no" "Want to clear the top of part3 (y or n)? n | Then I cannot do it. Nothing was done. | part2 is at [3,3,2], on part3." "$out"
out=$(printf '%s\n' "pick up part3" "y" "what is the gripper holding?" | "$RVG" --world "$W/appendix_f.pl" --quiet 2>&1 | lines)
same "planner question: yes" "Want to clear the top of part3 (y or n)? y | The gripper is holding part3." "$out"

# -- words it does not know, sentences it cannot parse: plain English
same "did you mean" "I don't know the word \"pik\". Did you mean \"pick\"?" "$("$RVG" --quiet -c "pik up part1" 2>&1)"
same "unexpected word" "I don't understand \"put the red green block on part3\": I did not expect \"green\" after \"red\"." \
  "$("$RVG" --quiet -c "put the red green block on part3" 2>&1)"

# -- help in English, Table 3-1 behind "help prolog"; show the world; reset
same "help" "Say what the arm should do, or ask about the parts.  For example:" "$("$RVG" -c help 2>&1 | head -1)"
same "help prolog" "*= Robot Planning Commands from Highest To Lowest Abstraction Level =*" "$("$RVG" -c "help prolog" 2>&1 | head -1)"
same "show the world" "part3: a large blue block, 4 x 2 x 1 in, at [8,0,0], on the table." "$("$RVG" --quiet -c "show the world" 2>&1 | sed -n 3p)"
out=$("$RVG" --world "$W/appendix_f.pl" --quiet -c "remove part2" -c "reset the world" -c "where is part2?" 2>&1 | lines)
same "reset to the --world file" "The world is back as it was at the start. | part2 is at [3,3,2], on part3." "$out"

# -- pictures of the cell (issue 10): written where asked, said where,
#    parsed back; a file that cannot be written refuses the whole request
svg_box() {  # svg_box FILE PART: the part's data-box in the top view
  swipl -q -g "use_module(library(sgml)),use_module(library(xpath))" -g "load_xml('$1',D,[]),xpath_chk(D,//g(@id=top)//g(@'data-name'='$2'),G),xpath_chk(G,/self(@'data-box'),B),write(B),nl" -t halt 2>&1
}
out=$("$RVG" --quiet -c "put part1 on part3 and draw the world in after.svg" -c "show the world as a picture in before.svg" 2>&1 | lines)
same "picture: said where" "The picture of the cell is in $WORK/after.svg. | The picture of the cell is in $WORK/before.svg." "$out"
same "picture: part1 drawn on part3" "7.5 8.5 -0.5 0.5 1 2" "$(svg_box after.svg part1)"
same "picture: part3 drawn where it is" "6 10 -1 1 0 1" "$(svg_box after.svg part3)"
same "picture: the arm drawn" "7" "$(grep -c 'class="link" data-link="\(column\|upper_arm\|forearm\|hand\|palm\|finger1\|finger2\)"' after.svg | awk '{print $1/2}')"
mkdir sub; mkfifo pipe.svg
out=$("$RVG" --quiet -c "put part1 on part3 and draw the world in ./sub" -c "where is part1?" 2>&1 | lines)
same "picture: a directory refuses the whole request" "Part 2 of your request (draw the world in ./sub) cannot be done: it is a directory. Nothing was done. | part1 is at [5,5,0], on the table." "$out"
"$RVG" --quiet -c "draw the world in pipe.svg" >/dev/null 2>&1; same "picture refused: status" 1 "$?"
out=$("$RVG" --quiet -c "save a picture of the cell in pipe.svg" 2>&1)
same "picture: a FIFO is refused" "I cannot draw the world in pipe.svg: it is not a regular file (a device, FIFO or socket). Nothing was done." "$out"
[ -p pipe.svg ] && [ -d sub ] && ok || bad "picture: the FIFO or the directory was replaced"
out=$("$RVG" --quiet -c "draw the world in \"x');shell('touch pwned').svg\"" 2>&1)
same "picture: a quoted file name is a name" "The picture of the cell is in $WORK/x');shell('touch pwned').svg." "$out"
[ -s "x');shell('touch pwned').svg" ] && [ ! -e pwned ] && ok || bad "picture: the quoted file name ran code or was not written"
same "picture: no temporary file left" "" "$(ls | grep '\.tmp$')"
out=$("$RVG" --quiet -c "save the moves in my.mic" -c "move the arm to 6 0 3" 2>&1 | lines)
same "save the moves in a file" "move ( 6.00, 0.00, 3.00, -90.00, 0.00, 0.00 )" "$(grep '^move' my.mic | tail -1)"

# -- garbled English never breaks Pragma: 300 lines of corpus words in a
#    random order (seeded), on a pipe; every line gets an answer or a
#    refusal, never an internal error, and the shell reaches the end
grep -v '^#' "$ROOT/tests/rvg/corpus.tsv" | cut -f1 | grep -v '^$' > "$WORK/sent"
awk 'BEGIN { srand(42) } { for (i = 1; i <= NF; i++) w[++n] = $i }
     END { for (k = 0; k < 300; k++) { m = 2 + int(rand() * 8); l = "";
             for (j = 0; j < m; j++) l = l (j ? " " : "") w[1 + int(rand() * n)];
             print l } }' "$WORK/sent" > "$WORK/garbled"
echo "where is part1?" >> "$WORK/garbled"
"$RVG" --quiet --no < "$WORK/garbled" > "$WORK/garbled.out" 2>&1; rc=$?
[ "$rc" -le 1 ] && ok || bad "garbled: exit status $rc"
same "garbled: no internal error" 0 "$(grep -c 'Internal error' "$WORK/garbled.out")"
same "garbled: the shell goes on to the end" "yes" "$(tail -1 "$WORK/garbled.out" | grep -q '^part1 is at' && echo yes)"

# -- random English commands never make an unsafe world: 3 seeded runs of
#    40 commands each on the six-part cell, with the planner's world-file
#    rules (world_problem/2) checked after every one, whatever it did
CHECK='?- current_world(W), \+ world:world_problem(W, _)'
for seed in 1 2 3; do
  awk -v seed=$seed 'BEGIN { srand(seed)
      split("part1 part2 part3 part4 part5 part6", p, " ")
      for (k = 0; k < 40; k++) {
        a = p[1 + int(rand() * 6)]; b = p[1 + int(rand() * 6)]; c = p[1 + int(rand() * 6)]
        x = 2 + int(rand() * 8); y = -6 + int(rand() * 12); r = rand()
        if (r < 0.25) print "put " a " on " b
        else if (r < 0.45) print "put " a " at " x " " y " 0"
        else if (r < 0.60) print "pick up " a
        else if (r < 0.70) print "put it down"
        else if (r < 0.78) print "stack " a " on " b " on " c " at " x " " y " 0"
        else if (r < 0.84) print "assemble " a " and " b " at " x " " y " 0"
        else if (r < 0.90) print "pick up " a " and put it on " b
        else if (r < 0.95) print "rotate the gripper 90 degrees"
        else print "open the gripper" } }' > "$WORK/cmds.$seed"
  set --
  while IFS= read -r c; do set -- "$@" -c "$c" -c "$CHECK"; done < "$WORK/cmds.$seed"
  "$RVG" --world "$W/six_parts.pl" --quiet --yes --prolog "$@" > "$WORK/prop.$seed" 2>&1
  same "random English, seed $seed: the world stays safe" "40 0" \
    "$(grep -c '^yes$' "$WORK/prop.$seed") $(grep -c '^no' "$WORK/prop.$seed")"
  same "random English, seed $seed: no internal error" 0 "$(grep -c 'Internal error' "$WORK/prop.$seed")"
done
# and some of them did something (the test can fail)
n=$(cat "$WORK"/prop.* | grep -c 'Nothing was done\|is not\|cannot\|I ')
[ "$(cat "$WORK"/prop.* | wc -l)" -gt 120 ] && ok || bad "random English: too little output ($n refusals)"

echo "rvg requests: $pass passed, $fail failed"
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
