#!/bin/sh
# tests/micc/run.sh: micc's test suite.  Usage: sh run.sh path/to/micc
#
# 1. golden: Appendix C (as MOVES.MIC, default output names) must give
#    Appendix E word for word and Appendix D line for line;
# 2. negative corpus neg/*.mic: each NAME.expect holds "rc N" and then
#    the exact stderr; the listing must carry every error and no opcode
#    file may appear;
# 3. positive programs pos/*.mic with their expected outputs;
# 4. usage errors, default names, stdout, atomic writes;
# 5. where micc writes: no device, FIFO, directory or socket replaced, never
#    the input, never one output over the other, symbolic links written
#    through, permissions kept, no temporary left (failures, SIGTERM, SIGHUP).
#    No output of micc is ever pointed at /dev: devices are stood in for
#    by FIFOs, directories and device nodes made in the test's own folder.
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
# --help and --version on stdout, nothing on stderr; the release is the
# VERSION of config.mk
"$MICC" --help >"$T/help.out" 2>"$T/help.err"
check "usage: --help on stdout" grep -q '^usage: micc ' "$T/help.out"
check "usage: --help writes nothing on stderr" [ ! -s "$T/help.err" ]
check "usage: --help names every long option" \
  [ "$(grep -o -- '--[a-z][a-z-]*' "$T/help.out" | sort -u | tr '\n' ' ')" = "--download --help --html --listing --opcodes --three --verbose --version " ]
release=$(sed -n 's/^VERSION *:= *//p' "$HERE/../../config.mk")
"$MICC" --version >"$T/version.out" 2>"$T/version.err"
check "usage: --version is 'micc (RVG System) $release'" \
  [ "$(cat "$T/version.out")" = "micc (RVG System) $release" ]
check "usage: --version writes nothing on stderr" [ ! -s "$T/version.err" ]
check "usage: -V is --version" [ "$("$MICC" -V 2>&1)" = "micc (RVG System) $release" ]
# bad usage: exit 2, the reason on stderr after "micc: ", nothing on stdout
usage_err() {   # usage_err WANT-FIRST-LINE ARGS...
  want=$1; shift
  "$MICC" "$@" >"$T/bad.out" 2>"$T/bad.err"
  rc=$?
  check "usage: micc $* -> 2 (not $rc)" [ $rc -eq 2 ]
  check "usage: micc $*: '$want' (got '$(head -1 "$T/bad.err")')" [ "$(head -1 "$T/bad.err")" = "$want" ]
  check "usage: micc $*: points to --help" grep -qx "Try 'micc --help' for more information." "$T/bad.err"
  check "usage: micc $*: nothing on stdout" [ ! -s "$T/bad.out" ]
}
usage_err "micc: unknown option '--bogus'" --bogus a.mic
usage_err "micc: unknown option '--bogus'" --bogus=1 a.mic
usage_err "micc: unknown option '-x'" -x a.mic
usage_err "micc: unknown option '-x'" -vx a.mic
usage_err "micc: unknown option '-x'" --verbose -xv a.mic
usage_err "micc: option '-l' needs an argument" a.mic -l
usage_err "micc: option '--opcodes' needs an argument" a.mic --opcodes
usage_err "micc: option '--download' needs an argument" a.mic --download
usage_err "micc: option '--verbose' takes no argument" --verbose=yes a.mic
usage_err "micc: option '--v' is ambiguous: --verbose --version" --v a.mic
usage_err "micc: no input file"
usage_err "micc: more than one input file" a.mic b.mic
# long options may be cut short, and take "=VALUE" or the next argument
"$MICC" --verb --list "$T/ab.lst" --opc="$T/ab.opc" "$GOLD/appendix_c.mic" 2>"$T/ab.err"
check "usage: --verb --list F --opc=F -> 0" [ $? -eq 0 ]
check "usage: --opc=F wrote the opcodes" cmp -s "$GOLD/appendix_e.opc" "$T/ab.opc"
check "usage: --verb said what was written" grep -q "^micc: .*appendix_c.mic: 42 steps; wrote $T/ab.lst and $T/ab.opc" "$T/ab.err"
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

# --- 5. where micc writes --------------------------------------------------
W=$T/w
mkdir "$W"
# a bounded run: a micc that opened a FIFO for writing would block forever
tmo() { if command -v timeout >/dev/null 2>&1; then timeout 20 "$@"; else "$@"; fi; }
# no temporary (TARGET.XXXXXX) in directory $1
no_temps() { ! ls -A "$1" | grep -Eq '\.(lst|opc|LST|OPC|mic|out|html)\.[A-Za-z0-9]{6}$'; }
# the permission bits of $1 as ls shows them, e.g. -rw-r-----
perms() { ls -ld "$1" | cut -c1-10; }
empty_dir() { [ -d "$1" ] && [ -z "$(ls -A "$1")" ]; }
absent() { for f; do { [ ! -e "$f" ] && [ ! -L "$f" ]; } || return 1; done; }
dangling() { [ -L "$1" ] && [ ! -e "$1" ]; }

# a FIFO is refused without being opened, and stays a FIFO
mkfifo "$W/fifo.lst"
tmo "$MICC" -l "$W/fifo.lst" -o "$W/f.opc" "$GOLD/appendix_c.mic" 2>"$W/err"
rc=$?
check "where: FIFO listing -> 2 (not $rc)" [ $rc -eq 2 ]
check "where: FIFO listing still a FIFO" [ -p "$W/fifo.lst" ]
check "where: FIFO listing named in the message" grep -q "listing to $W/fifo.lst: a FIFO, not a regular file" "$W/err"
check "where: FIFO listing refused before anything is written" [ ! -e "$W/f.opc" ]
tmo "$MICC" -l "$W/f.lst" -o "$W/fifo.lst" "$GOLD/appendix_c.mic" 2>/dev/null
check "where: FIFO opcodes -> 2" [ $? -eq 2 ]
check "where: FIFO opcodes still a FIFO" [ -p "$W/fifo.lst" ]
# a directory, as either output: refused before the other one is written
mkdir "$W/dir.opc"
"$MICC" -l "$W/d.lst" -o "$W/dir.opc" "$GOLD/appendix_c.mic" 2>"$W/err"
check "where: directory opcodes -> 2" [ $? -eq 2 ]
check "where: directory named in the message" grep -q "opcodes to $W/dir.opc: a directory, not a regular file" "$W/err"
check "where: directory still an empty directory" empty_dir "$W/dir.opc"
check "where: nothing written when an output is refused" [ ! -e "$W/d.lst" ]
"$MICC" -l "$W/dir.opc" -o "$W/d.opc" "$GOLD/appendix_c.mic" 2>/dev/null
check "where: directory listing -> 2" [ $? -eq 2 ]
"$MICC" -l "$W/" -o "$W/d.opc" "$GOLD/appendix_c.mic" 2>/dev/null
check "where: a name ending in / -> 2" [ $? -eq 2 ]
# a character device, as a node made here (never /dev itself), if root may
if mknod "$W/null" c 1 3 2>/dev/null; then
  "$MICC" -l "$W/null" -o "$W/n.opc" "$GOLD/appendix_c.mic" 2>"$W/err"
  check "where: character device -> 2" [ $? -eq 2 ]
  check "where: character device still one" [ -c "$W/null" ]
  check "where: character device named" grep -q "$W/null: a character device, not a regular file" "$W/err"
  rm -f "$W/null"
fi
# a socket, if python3 can make one
if command -v python3 >/dev/null 2>&1 &&
   python3 -c 'import socket, sys; socket.socket(socket.AF_UNIX).bind(sys.argv[1])' "$W/sock.opc" 2>/dev/null; then
  "$MICC" -l "$W/s.lst" -o "$W/sock.opc" "$GOLD/appendix_c.mic" 2>"$W/err"
  check "where: socket -> 2" [ $? -eq 2 ]
  check "where: socket still one" [ -S "$W/sock.opc" ]
  check "where: socket named" grep -q "sock.opc: a socket, not a regular file" "$W/err"
fi
# input with default names beside a FIFO or a directory: refused, unopened
mkfifo "$W/in.mic"
tmo "$MICC" "$W/in.mic" 2>"$W/err"
rc=$?
check "where: FIFO input with default names -> 2 (not $rc)" [ $rc -eq 2 ]
check "where: FIFO input: no in.lst, in.opc beside it" absent "$W/in.lst" "$W/in.opc"
check "where: FIFO input named" grep -q "$W/in.mic is a FIFO, not a regular file" "$W/err"
mkdir "$W/dir.mic"
"$MICC" "$W/dir.mic" 2>"$W/err"
check "where: directory input with default names -> 2" [ $? -eq 2 ]
check "where: directory input: no dir.lst beside it" [ ! -e "$W/dir.lst" ]
# the input is never an output: same name, symbolic link, hard link
cp "$GOLD/appendix_c.mic" "$W/p.mic"
"$MICC" -l "$W/p.mic" "$W/p.mic" 2>"$W/err"
rc=$?
check "where: -l p.mic p.mic -> 2 (not $rc)" [ $rc -eq 2 ]
check "where: -l p.mic p.mic leaves the program intact" cmp -s "$GOLD/appendix_c.mic" "$W/p.mic"
check "where: -l p.mic p.mic names the file" grep -q "listing to $W/p.mic: it is the input file" "$W/err"
cp "$GOLD/appendix_c.mic" "$W/p.mic"
(cd "$W" && "$MICC" -o p.mic -l x.lst p.mic 2>/dev/null)
check "where: -o p.mic p.mic -> 2" [ $? -eq 2 ]
check "where: -o p.mic p.mic leaves the program intact" cmp -s "$GOLD/appendix_c.mic" "$W/p.mic"
cp "$GOLD/appendix_c.mic" "$W/p.mic"
ln -s p.mic "$W/sym.lst"
"$MICC" -l "$W/sym.lst" "$W/p.mic" 2>/dev/null
check "where: listing = input through a symbolic link -> 2" [ $? -eq 2 ]
check "where: ... program intact" cmp -s "$GOLD/appendix_c.mic" "$W/p.mic"
check "where: ... link intact" [ -L "$W/sym.lst" ]
cp "$GOLD/appendix_c.mic" "$W/p.mic"
ln "$W/p.mic" "$W/hard.opc"
"$MICC" -l "$W/h.lst" -o "$W/hard.opc" "$W/p.mic" 2>/dev/null
check "where: opcodes = input through a hard link -> 2" [ $? -eq 2 ]
check "where: ... program intact" cmp -s "$GOLD/appendix_c.mic" "$W/p.mic"
# the listing and the opcodes are never one file
"$MICC" -l "$W/same.out" -o "$W/same.out" "$GOLD/appendix_c.mic" 2>"$W/err"
check "where: -l X -o X (new X) -> 2" [ $? -eq 2 ]
check "where: -l X -o X: nothing written" [ ! -e "$W/same.out" ]
check "where: -l X -o X named" grep -q "opcodes to $W/same.out: it is the same file as the listing" "$W/err"
echo old > "$W/one.lst"
ln -s one.lst "$W/two.lst"
"$MICC" -l "$W/one.lst" -o "$W/two.lst" "$GOLD/appendix_c.mic" 2>/dev/null
check "where: listing and opcodes one file through a link -> 2" [ $? -eq 2 ]
check "where: ... file untouched" [ "$(cat "$W/one.lst")" = old ]
"$MICC" -l - -o - "$GOLD/appendix_c.mic" >"$W/both.out" 2>/dev/null
check "where: -l - -o - (both on stdout) -> 0" [ $? -eq 0 ]
check "where: -l - writes the listing to stdout" [ "$(head -1 "$W/both.out")" = "Line Addr Source" ]
# a symbolic link is written through: the link stays, its file is replaced
mkdir "$W/real"
echo old > "$W/real/moves.lst"
chmod 640 "$W/real/moves.lst"
ln -s real/moves.lst "$W/link.lst"
"$MICC" -l "$W/link.lst" -o "$W/link.opc" "$GOLD/appendix_c.mic" 2>/dev/null
check "where: listing through a link -> 0" [ $? -eq 0 ]
check "where: the link is still a link" [ -L "$W/link.lst" ]
check "where: the linked file holds the listing" cmp -s "$GOLD/appendix_d.lst" "$W/real/moves.lst"
check "where: the linked file keeps its mode (0640)" [ "$(perms "$W/real/moves.lst")" = "-rw-r-----" ]
check "where: no temporary beside the link" no_temps "$W"
check "where: no temporary beside the linked file" no_temps "$W/real"
ln -s missing.lst "$W/dangling.lst"
"$MICC" -l "$W/dangling.lst" -o "$W/dang.opc" "$GOLD/appendix_c.mic" 2>/dev/null
check "where: a link to a missing file -> 2" [ $? -eq 2 ]
check "where: ... stays a dangling link" dangling "$W/dangling.lst"
check "where: ... nothing created through it" absent "$W/missing.lst"
# permissions: an existing file keeps its bits, a new one follows umask
echo old > "$W/keep.opc"
chmod 640 "$W/keep.opc"
"$MICC" -l "$W/keep.lst" -o "$W/keep.opc" "$GOLD/appendix_c.mic" 2>/dev/null
check "where: existing opcode file replaced" cmp -s "$GOLD/appendix_e.opc" "$W/keep.opc"
check "where: existing opcode file keeps 0640 (not $(perms "$W/keep.opc"))" [ "$(perms "$W/keep.opc")" = "-rw-r-----" ]
(umask 027 && "$MICC" -l "$W/new.lst" -o "$W/new.opc" "$GOLD/appendix_c.mic" 2>/dev/null)
check "where: a new file follows the umask (027 -> 0640)" [ "$(perms "$W/new.lst")" = "-rw-r-----" ]
# no temporary after a failed run
mkdir "$W/e"
cp "$HERE/neg/out_of_reach.mic" "$W/e/bad.mic"
"$MICC" "$W/e/bad.mic" 2>/dev/null
check "where: program errors -> 1" [ $? -eq 1 ]
check "where: program errors: listing, no opcodes, no temporary" \
  [ "$(ls -A "$W/e" | tr '\n' ' ')" = "bad.lst bad.mic " ]
mkdir "$W/e2"
mkfifo "$W/e2/x.opc"
tmo "$MICC" -l "$W/e2/x.lst" -o "$W/e2/x.opc" "$GOLD/appendix_c.mic" 2>/dev/null
check "where: refused opcodes: the listing's temporary removed too" \
  [ "$(ls -A "$W/e2" | tr '\n' ' ')" = "x.opc " ]
# an unwritable directory: refused, nothing left (as root, checked as nobody)
mkdir "$W/ro" "$W/rw"
cp "$GOLD/appendix_c.mic" "$W/ro/p.mic"
chmod 555 "$W/ro"
chmod 777 "$W/rw"
as_user=
if [ "$(id -u)" != 0 ]; then as_user=" "
elif command -v setpriv >/dev/null 2>&1 &&
     setpriv --reuid=65534 --regid=65534 --clear-groups true 2>/dev/null; then
  chmod 711 "$T" "$W"
  as_user="setpriv --reuid=65534 --regid=65534 --clear-groups"
fi
if [ -n "$as_user" ] && $as_user test -x "$MICC" && $as_user test -r "$W/ro/p.mic"; then
  $as_user "$MICC" -l "$W/rw/ro.lst" -o "$W/ro/p.opc" "$W/ro/p.mic" 2>"$W/err"
  rc=$?
  check "where: unwritable directory -> 2 (not $rc)" [ $rc -eq 2 ]
  check "where: unwritable directory named" grep -q "opcodes to $W/ro/p.opc: cannot create a temporary file" "$W/err"
  check "where: unwritable directory: nothing left there" [ "$(ls -A "$W/ro")" = p.mic ]
  check "where: unwritable directory: no listing either, no temporary" [ -z "$(ls -A "$W/rw")" ]
else
  echo "where: unwritable directory not checked (cannot run micc as another user)"
fi
chmod 700 "$T" "$W"
chmod 755 "$W/ro"
# a killed compile leaves no temporary and the old files as they were.
# 500,000 point definitions take over a second to compile; the signal is
# sent once a temporary exists (the compile is then under way).  A run that
# finished first is not a pass for the signal, only for the output.
mkdir "$W/k"
awk 'BEGIN { print "move (5, 0, 0, -90, 0, 0)"
  for (i = 0; i < 500000; i++) print "point p" i " = (5, 0, 0, -90, 0, 0)" }' > "$W/k/big.mic"
for sig in TERM HUP; do
  echo old > "$W/k/big.lst"
  rm -f "$W/k/big.opc"
  "$MICC" -l "$W/k/big.lst" -o "$W/k/big.opc" "$W/k/big.mic" 2>/dev/null &
  pid=$!
  i=0
  while [ $i -lt 2000 ] && ! ls -A "$W/k" | grep -q '^big\.lst\.'; do
    kill -0 $pid 2>/dev/null || break
    sleep 0.01
    i=$((i + 1))
  done
  kill -$sig $pid 2>/dev/null
  { wait $pid; } 2>/dev/null   # without the shell's "Terminated"
  rc=$?
  case $sig in TERM) want=143 ;; HUP) want=129 ;; esac
  if [ $rc -eq $want ]; then
    echo "kill $sig: interrupted mid-compile (exit $rc)"
    check "kill $sig: no temporary left" no_temps "$W/k"
    check "kill $sig: the old listing kept" [ "$(cat "$W/k/big.lst")" = old ]
    check "kill $sig: no opcode file" [ ! -e "$W/k/big.opc" ]
  elif [ $rc -eq 0 ]; then
    echo "kill $sig: the compile finished before the signal; checking its output only"
    check "kill $sig: no temporary left" no_temps "$W/k"
    check "kill $sig: complete listing" [ "$(wc -l < "$W/k/big.lst")" -eq 500002 ]
    check "kill $sig: complete opcode file" [ "$(wc -l < "$W/k/big.opc")" -eq 126 ]
  else
    bad "kill $sig: exit status $rc, want $want (killed) or 0 (finished first)"
  fi
done
# SIGINT: a background job of sh ignores it, so timeout sends it to a
# foreground micc after half a second (the compile takes over a second)
if timeout --preserve-status -s INT 5 true 2>/dev/null; then
  echo old > "$W/k/big.lst"
  rm -f "$W/k/big.opc"
  timeout --preserve-status -s INT 0.5 "$MICC" -l "$W/k/big.lst" -o "$W/k/big.opc" "$W/k/big.mic" 2>/dev/null
  rc=$?
  if [ $rc -eq 130 ]; then
    echo "kill INT: interrupted mid-compile (exit $rc)"
    check "kill INT: no temporary left" no_temps "$W/k"
    check "kill INT: the old listing kept" [ "$(cat "$W/k/big.lst")" = old ]
  elif [ $rc -eq 0 ]; then
    echo "kill INT: the compile finished before the signal (or SIGINT is ignored here); checking its output only"
    check "kill INT: no temporary left" no_temps "$W/k"
    check "kill INT: complete listing" [ "$(wc -l < "$W/k/big.lst")" -eq 500002 ]
  else
    bad "kill INT: exit status $rc, want 130 (interrupted) or 0 (finished first)"
  fi
fi
rm -rf "$W/k"

# --- 6. --html: the replay page (its contents: tests/web/) --------------
H=$T/html
mkdir "$H"
cp "$GOLD/appendix_c.mic" "$H/MOVES.MIC"
(cd "$H" && "$MICC" --html replay.html MOVES.MIC) 2>"$H/err"
check "html: golden -> 0" [ $? -eq 0 ]
check "html: nothing on stderr" [ ! -s "$H/err" ]
check "html: the page written" grep -q '<script type="application/json" id="rvg-program">' "$H/replay.html"
check "html: only the page (no listing, no opcodes unless named)" absent "$H/MOVES.LST" "$H/MOVES.OPC"
check "html: three.js inlined" grep -q 'REVISION="111"' "$H/replay.html"
check "html: cell3d.js inlined" grep -q 'RVGCell = {' "$H/replay.html"
check "html: no script loaded from anywhere" [ "$(grep -c '<script[^>]*src=' "$H/replay.html")" -eq 0 ]
check "html: no temporary left" no_temps "$H"
(cd "$H" && "$MICC" --html=r2.html -l r2.lst -o r2.opc MOVES.MIC) 2>"$H/err"
check "html: with -l, -o -> 0" [ $? -eq 0 ]
check "html: -l listing as without --html" cmp -s "$GOLD/appendix_d.lst" "$H/r2.lst"
check "html: -o opcodes as without --html" cmp -s "$GOLD/appendix_e.opc" "$H/r2.opc"
check "html: the same page with -l and -o" cmp -s "$H/replay.html" "$H/r2.html"
# from the opcode file: the page alone
cp "$GOLD/appendix_e.opc" "$H/MOVES.OPC"
(cd "$H" && "$MICC" --html opc.html MOVES.OPC) 2>"$H/err"
check "html: from MOVES.OPC -> 0" [ $? -eq 0 ]
check "html: from MOVES.OPC: 42 steps" grep -q '"addr":41,' "$H/opc.html"
check "html: from MOVES.OPC: no step 42" [ "$(grep -c '"addr":42,' "$H/opc.html")" -eq 0 ]
(cd "$H" && "$MICC" --html opc2.html -l x.lst MOVES.OPC) 2>"$H/err"
check "html: opcode file with -l -> 2" [ $? -eq 2 ]
check "html: opcode file with -l: said why" grep -q "an opcode file is only replayed" "$H/err"
check "html: opcode file with -l: nothing written" absent "$H/opc2.html" "$H/x.lst"
printf '0,-8703,1,2,3,4,5,6\n1,-8703,1,2,x,4,5,6\n' > "$H/bad.opc"
"$MICC" --html "$H/bad.html" "$H/bad.opc" 2>"$H/err"
check "html: bad opcode file -> 1" [ $? -eq 1 ]
check "html: bad opcode file: line and column" grep -q "bad.opc:2:13: syntax error: not an opcode line" "$H/err"
check "html: bad opcode file: no page" absent "$H/bad.html"
printf '0,-8703,1,2,3,4,5,6\n1,0,0,0,0,0,0,0\n2,-8703,1,2,3,4,5,6\n' > "$H/gap.opc"
"$MICC" --html "$H/gap.html" "$H/gap.opc" 2>"$H/err"
check "html: a step after an unused one -> 1" [ $? -eq 1 ]
check "html: a step after an unused one: said" grep -q "gap.opc:3:1: program error: step 2 after the end of the program (step 1 is unused)" "$H/err"
# steps the arm's limits reject: exit 1, the page still written, the steps marked
printf 'MOVE (5, 0, 0, -90, 0, 0)\nMOVE (30, 0, 5, -90, 0, 0)\nGRIP (1)\nMOVE (5, 5, 0, -90, 0, 1)\n' > "$H/rej.mic"
"$MICC" --html "$H/rej.html" "$H/rej.mic" 2>"$H/err"
check "html: rejected steps -> 1" [ $? -eq 1 ]
check "html: rejected steps: the page written" grep -q '"rejected":2}' "$H/rej.html"
check "html: rejected steps: the reason" grep -q '"ok":false,"words":null,"reason":"beyond reach' "$H/rej.html"
check "html: rejected steps: said so" grep -q "page written (2 steps marked rejected), no opcode file" "$H/err"
# the page goes through the same checks as the other outputs
mkfifo "$H/fifo.html"
tmo "$MICC" --html "$H/fifo.html" "$H/MOVES.MIC" 2>"$H/err"
check "html: FIFO page -> 2" [ $? -eq 2 ]
check "html: FIFO page still a FIFO" [ -p "$H/fifo.html" ]
check "html: FIFO page named" grep -q "page to $H/fifo.html: a FIFO, not a regular file" "$H/err"
if mknod "$H/null" c 1 3 2>/dev/null; then
  "$MICC" --html "$H/null" "$H/MOVES.MIC" 2>"$H/err"
  check "html: character device page -> 2" [ $? -eq 2 ]
  check "html: character device still one" [ -c "$H/null" ]
  rm -f "$H/null"
fi
"$MICC" --html "$H/MOVES.MIC" "$H/MOVES.MIC" 2>"$H/err"
check "html: page over the input -> 2" [ $? -eq 2 ]
"$MICC" --html "$H/same" -l "$H/same" "$H/MOVES.MIC" 2>"$H/err"
check "html: page over the listing -> 2" [ $? -eq 2 ]
check "html: page over the listing: said" grep -q "it is the same file as the listing" "$H/err"
# three.js missing: the path named, nothing written
"$MICC" --html "$H/n3.html" --three "$H/nothree" "$H/MOVES.MIC" 2>"$H/err"
check "html: no three.js -> 2" [ $? -eq 2 ]
check "html: no three.js: the path named" grep -q "cannot read $H/nothree/three.min.js: No such file or directory" "$H/err"
check "html: no three.js: no page, no temporary" absent "$H/n3.html"
check "html: no three.js: no temporary" no_temps "$H"
"$MICC" --three /usr "$H/MOVES.MIC" 2>"$H/err"
check "html: --three without --html -> 2" [ $? -eq 2 ]
printf '(* nothing *)\n' > "$H/none.mic"
"$MICC" --html "$H/none.html" "$H/none.mic" 2>"$H/err"
check "html: no steps -> not 0" [ $? -ne 0 ]
check "html: no steps: no page" absent "$H/none.html"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
