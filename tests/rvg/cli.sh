#!/bin/sh
# rvg's command line: --help and --version on stdout, every option through
# getopt_long (long names cut short, "=VALUE", -c's argument taken whole),
# bad usage named on stderr with exit 2, and the exit status of each kind
# of run.  usage: cli.sh RVG   (run from rvg-c/)
RVG=${1:-./rvg}
case "$RVG" in /*) ;; *) RVG="$(pwd)/$RVG" ;; esac
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
T=$(mktemp -d "${TMPDIR:-/tmp}/rvg-cli.XXXXXX") || exit 2
RVG_WORDS=$T/words.pl; export RVG_WORDS   # never the user's own words
trap 'rm -rf "$T"' EXIT INT TERM
cd "$T" || exit 2   # a planner run may leave MOVES.MIC in the working directory
pass=0; fail=0
ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "rvg cli FAILED: $*"; }
check() {   # check DESCRIPTION COMMAND...
  d=$1; shift
  if "$@"; then ok; else bad "$d"; fi
}
same() {    # same DESCRIPTION WANT GOT
  if [ "$2" = "$3" ]; then ok; else bad "$1: want '$2', got '$3'"; fi
}

# --help and -h: the usage on stdout, nothing on stderr, exit 0
for h in --help -h --he; do
  "$RVG" $h >"$T/out" 2>"$T/err"
  same "$h: exit status" 0 $?
  same "$h: first line" "usage: rvg [options]                 interactive English shell" "$(head -1 "$T/out")"
  check "$h: nothing on stderr" [ ! -s "$T/err" ]
done
# every option the parser takes is in the help, and nothing else
same "--help names every long option" \
  "--echo --goals --grammar --help --lexicon --no --planner --port --prolog --quiet --reset --strategy --syntax-only --trace --version --web --web-address --world --yes" \
  "$(grep -o -- '--[a-z][a-z-]*' "$T/out" | sort -u | tr '\n' ' ' | sed 's/ $//')"
check "--help names -c" grep -q '^  -c SENTENCE ' "$T/out"
"$RVG" edit --help >"$T/out" 2>&1
same "edit --help: exit status" 0 $?
check "edit --help: the usage" grep -q '^usage: rvg ' "$T/out"

# --version: "rvg (RVG System) VERSION", VERSION from config.mk
release=$(sed -n 's/^VERSION *:= *//p' "$ROOT/config.mk")
check "config.mk has a VERSION" [ -n "$release" ]
"$RVG" --version >"$T/out" 2>"$T/err"
same "--version: exit status" 0 $?
same "--version" "rvg (RVG System) $release" "$(cat "$T/out")"
check "--version: nothing on stderr" [ ! -s "$T/err" ]
same "-V" "rvg (RVG System) $release" "$("$RVG" -V 2>&1)"

# bad usage: exit 2, "rvg: " and the reason on stderr, a pointer to
# --help, nothing on stdout, and nothing run
usage_err() {   # usage_err WANT-FIRST-LINE ARGS...
  want=$1; shift
  "$RVG" "$@" >"$T/out" 2>"$T/err" </dev/null
  rc=$?
  same "rvg $*: exit status" 2 "$rc"
  same "rvg $*: message" "$want" "$(head -1 "$T/err")"
  check "rvg $*: points to --help" grep -qx "Try 'rvg --help' for more information." "$T/err"
  check "rvg $*: nothing on stdout" [ ! -s "$T/out" ]
}
usage_err "rvg: unknown option '--bogus'" --bogus
usage_err "rvg: unknown option '--bogus'" --bogus=1 -c "where is part1?"
usage_err "rvg: unknown option '-x'" -x
usage_err "rvg: unknown option '-x'" --quiet -xc "where is part1?"
usage_err "rvg: option '--quiet' takes no argument" --quiet=yes -c "where is part1?"
usage_err "rvg: option '--p' is ambiguous: --port --planner --prolog" --p x
usage_err "rvg: option '-c' needs an argument" --quiet -c
usage_err "rvg: option '--world' needs an argument" --quiet --world
usage_err "rvg: option '--grammar' needs an argument" edit --grammar
usage_err "rvg: unknown option '--bogus'" edit --bogus
usage_err "rvg: unexpected argument 'where is part1?' (a sentence goes after -c)" --quiet "where is part1?"
usage_err "rvg: unexpected argument 'edit' (a sentence goes after -c)" --quiet edit
usage_err "rvg: unexpected argument '-c' (a sentence goes after -c)" -- -c "where is part1?"
usage_err "rvg: --web wants a port number 0..65535, not '99999'" --web 99999 -c "where is part1?"
usage_err "rvg: --web wants a port number 0..65535, not '80x'" --web 80x
usage_err "rvg: --web wants a port number 0..65535, not ''" --web ""
usage_err "rvg: --web-address goes with --web PORT" --web-address 0.0.0.0 -c "where is part1?"
usage_err "rvg: --web goes with the English shell, not with --syntax-only" --web 0 --syntax-only
usage_err "rvg: --web goes with the English shell, not with edit" edit --web 0
"$RVG" --strategy depth-first --syntax-only >"$T/out" 2>"$T/err" </dev/null
same "--strategy depth-first: exit status" 2 $?
same "--strategy depth-first: message" "rvg: unknown strategy 'depth-first' (backtrack or queue)" "$(cat "$T/err")"

# options as getopt_long takes them: cut short, "=VALUE" or the next
# argument, in any order around -c; -c's argument is a sentence even when
# it starts with "-"
out=$("$RVG" --qui --wor="$ROOT/tests/worlds/appendix_f.pl" -c "where is part1?" 2>&1); rc=$?
same "--qui --wor=FILE -c: exit status" 0 $rc
same "--qui --wor=FILE -c" "part1 is at [3,3,0], on the table." "$out"
out=$("$RVG" -c "where is part2?" --world "$ROOT/tests/worlds/appendix_f.pl" --quiet 2>&1)
same "options after -c" "part2 is at [3,3,2], on part3." "$out"
out=$("$RVG" --quiet "-cwhere is part3?" 2>&1)
same "-cSENTENCE in one argument" "part3 is at [8,0,0], on the table." "$out"
out=$("$RVG" --quiet --goals -c "move the arm to 5 5 5" -c "where is the arm?" -c "move the arm to 6 0 1" 2>&1)
same "-c sentences run in order" "goal: moveArm([5,5,5]) | answer: The arm is at [5,5,5]. | goal: moveArm([6,0,1])" \
  "$(printf '%s\n' "$out" | tr '\n' '|' | sed 's/|$//; s/|/ | /g')"
"$RVG" --quiet -c --goals >"$T/out" 2>&1; rc=$?
same "-c --goals: '--goals' is the sentence, it fails" 1 $rc
check "-c --goals: not taken as an option" sh -c "! grep -q '^goal:' '$T/out'"
"$RVG" --quiet -c "-5" >"$T/out" 2>&1
same "-c -5: a sentence not understood" 1 $?
check "-c -5: said so" grep -q 'I don.t understand "-5"' "$T/out"
out=$(printf '%s\n' 'the robot lifts the block .' | "$RVG" --syntax-only --strat=backtrack \
  --grammar="$ROOT/lexicon/robot.syn" --lexicon "$ROOT/lexicon/robot.lex" 2>&1); rc=$?
same "--syntax-only --strat=backtrack: exit status" 0 $rc
check "--syntax-only --strat=backtrack: a result line" [ -n "$out" ]

# exit status: 0 done, 1 a sentence failed, 2 the shell could not start
"$RVG" --quiet -c "where is part1?" >"$T/out" 2>&1
same "a sentence done: exit status" 0 $?
"$RVG" --quiet -c "where is part1?" -c "fly to the moon" -c "where is part2?" >"$T/out" 2>&1
same "one sentence of three not understood: exit status" 1 $?
check "... the sentence after it still ran" grep -q '^part2 is at' "$T/out"
"$RVG" --quiet -c "put part1 on part9" >"$T/out" 2>&1
same "a task that cannot be done: exit status" 1 $?
# --web: the server starts beside -c sentences and stops with them; an
# address it cannot listen on is said on stderr, status 2, nothing run.
# (SWI-Prolog's threads under ASan: use_sigaltstack=0, tests/web/run.sh)
ASAN_OPTIONS=detect_leaks=0:use_sigaltstack=0 "$RVG" --web 0 -c "where is part1?" >"$T/out" 2>"$T/err"
same "--web 0 -c: exit status" 0 $?
check "--web 0 -c: prints the URL with a token" grep -q '^Web view: http://127\.0\.0\.1:[0-9]*/?token=[0-9a-f]\{32\}$' "$T/out"
check "--web 0 -c: answers the sentence" grep -qx 'part1 is at \[5,5,0\], on the table.' "$T/out"
check "--web 0 -c: nothing on stderr" [ ! -s "$T/err" ]
ASAN_OPTIONS=detect_leaks=0:use_sigaltstack=0 "$RVG" --web 0 --web-address 203.0.113.1 -c "where is part1?" >"$T/out" 2>"$T/err"
same "--web on an address not ours: exit status" 2 $?
same "--web on an address not ours: message" "rvg: cannot start the web view: Socket error: Cannot assign requested address" "$(cat "$T/err")"
check "--web on an address not ours: nothing run" [ ! -s "$T/out" ]
"$RVG" --quiet --world "$T/none.pl" -c "where is part1?" >"$T/out" 2>"$T/err"
same "--world with no such file: exit status" 2 $?
check "--world with no such file: said on stderr" grep -q "^rvg: cannot load world $T/none.pl" "$T/err"
"$RVG" --quiet --planner "$T/none.pl" -c "where is part1?" >"$T/out" 2>"$T/err"
same "--planner with no such file: exit status" 2 $?
check "--planner with no such file: said on stderr" grep -q "^rvg: cannot start the planner" "$T/err"
# --port asks for the arm: when it cannot be connected nothing runs (an
# offline plan would say "OK." for moves the arm never made), exit 1
"$RVG" --port "$T/no-such-tty" -c "put part1 on part3" >"$T/out" 2>"$T/err"
same "--port that cannot connect: exit status" 1 $?
check "--port that cannot connect: said on stderr" grep -q "^rvg: cannot connect the robot on $T/no-such-tty: .*; nothing was run\$" "$T/err"
check "--port that cannot connect: the sentence did not run" sh -c "! grep -q 'Put part1 on part3\|OK\.' '$T/out'"
printf 'put part1 on part3\n' | "$RVG" --port "$T/no-such-tty" >"$T/out" 2>"$T/err"
same "--port that cannot connect, sentences on a pipe: exit status" 1 $?
check "--port that cannot connect, on a pipe: nothing ran" sh -c "! grep -q 'OK\.' '$T/out'"
printf 'quit\n' | "$RVG" edit --gram "$ROOT/lexicon/robot.syn" --lex "$ROOT/lexicon/robot.lex" >"$T/out" 2>&1
same "rvg edit --gram --lex, quit: exit status" 0 $?

# --syntax-only: a result line of any length is printed whole (no cut at a
# buffer's size), and an answer is flushed as soon as no input is waiting,
# so a program that writes one sentence and waits gets its answer
SYN="--syntax-only --grammar $ROOT/lexicon/robot.syn --lexicon $ROOT/lexicon/robot.lex"
awk 'BEGIN { s = "put the"; for (i = 0; i < 8000; i++) s = s " small"; print s " cube on part3" }' > "$T/long.txt"
"$RVG" $SYN < "$T/long.txt" > "$T/long.out" 2>&1
same "--syntax-only, an 80 KB result line: its length" 80097 "$(wc -c < "$T/long.out" | tr -d ' ')"
check "--syntax-only, an 80 KB result line: it ends whole" grep -q 'NP:NAME:part3 ATTACH_PO:CLOSE:.$' "$T/long.out"
mkfifo "$T/in"
"$RVG" $SYN < "$T/in" > "$T/co.out" 2>&1 &
copid=$!
exec 7> "$T/in"
printf 'pick up part1\n' >&7
i=0; while [ ! -s "$T/co.out" ] && [ $i -lt 200 ]; do sleep 0.05; i=$((i + 1)); done
check "--syntax-only: the answer comes while the input is still open" grep -q '^parse succeeds: ' "$T/co.out"
exec 7>&-
wait $copid
same "--syntax-only: exit status at the end of the input" 0 $?

echo "rvg cli: $pass passed, $fail failed"
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
