#!/bin/sh
# tests/calc/test_cli.sh: the Unix conventions of calc (installed as
# rvg-calc) and tmsim, and their man pages.
#
# --help prints the usage on stdout and exits 0 (1 if stdout cannot be
# written); --version prints "NAME (RVG System) VERSION", VERSION the
# top-level Makefile's; an unknown option, a missing option argument, a
# bad command is status 2 with the program's name on stderr, the name it
# was invoked by (calc run as rvg-calc through a symlink); a failed job is
# status 1 with its reason on stderr; options before and after the command;
# numbers are never options.  The man pages (docs/man/*.1) render without
# warnings, have the sections of man-pages(7), and every long option that
# --help prints appears in them, spelled \-\-option in the source.
. "$(dirname "$0")/lib.sh"
MANDIR="$ROOT/docs/man"
VERSION=$(sed -n 's/^VERSION *:= *//p' "$ROOT/config.mk")
ln -s "$CALC" "$TMP/rvg-calc"
RVG_CALC="$TMP/rvg-calc"
export TEACHMOVER_REPLY_MS=400 TEACHMOVER_TIMEOUT_SCALE=0.05

# -- --help, --version, bad options: calc, calc as rvg-calc, tmsim -------------
for p in "$CALC" "$RVG_CALC" "$TMSIM"; do
    name=$(basename "$p")
    case $name in tmsim) needs=--link ;; *) needs=--port ;; esac
    "$p" --help >"$TMP/help.out" 2>"$TMP/help.err"; rc=$?
    same "$rc" 0 "$name --help: status 0"
    check "$name --help: the usage on stdout" grep -q "^usage: $name " "$TMP/help.out"
    check "$name --help: nothing on stderr" [ ! -s "$TMP/help.err" ]
    tr '\n' ' ' <"$TMP/help.out" | grep -q "Exit status: 0 [^;]*; 1 [^;]*; 2 bad usage\. *$"
    check "$name --help: the exit status documented (0, 1, 2)" [ $? -eq 0 ]
    "$p" -h >"$TMP/h.out" 2>&1
    check "$name -h is --help" cmp -s "$TMP/h.out" "$TMP/help.out"
    "$p" --help >/dev/full 2>"$TMP/full.err"; rc=$?
    same "$rc" 1 "$name --help on a full disk: status 1, not a silent 0"
    same "$("$p" --version 2>&1)" "$name (RVG System) $VERSION" "$name --version: '$name (RVG System) $VERSION'"
    same "$("$p" -V 2>&1)" "$name (RVG System) $VERSION" "$name -V: the same"
    out=$("$p" --no-such-option 2>"$TMP/err"); rc=$?
    same "$rc:$out" "2:" "$name --no-such-option: status 2, nothing on stdout"
    same "$(head -1 "$TMP/err")" "$name: unknown option '--no-such-option'" "$name --no-such-option: named on stderr after '$name:'"
    check "$name --no-such-option: the --help hint follows on stderr" grep -q "^Try '$name --help' for more information.$" "$TMP/err"
    out=$("$p" -x 2>"$TMP/err"); rc=$?
    same "$rc:$(head -1 "$TMP/err")" "2:$name: unknown option '-x'" "$name -x: status 2, named"
    out=$("$p" "$needs" 2>"$TMP/err"); rc=$?
    same "$rc:$(head -1 "$TMP/err")" "2:$name: option '$needs' needs an argument" "$name $needs (no argument): status 2, named"
done
out=$("$TMSIM" --quiet extra 2>"$TMP/err"); rc=$?
same "$rc:$(head -1 "$TMP/err")" "2:tmsim: unexpected argument 'extra'" "tmsim takes no arguments: status 2"

# -- calc: commands, arguments, exit codes ---------------------------------------
usage2() {  # usage2 WANT-ON-STDERR DESCRIPTION ARGS...: status 2, nothing on stdout
    want=$1 d=$2; shift 2
    out=$("$RVG_CALC" "$@" 2>"$TMP/err"); rc=$?
    if [ "$rc" = 2 ] && [ -z "$out" ] && [ "$(head -1 "$TMP/err")" = "rvg-calc: $want" ]; then ok "$d"
    else bad "$d (status $rc, stdout '$out', stderr '$(cat "$TMP/err")')"; fi
}
usage2 "no command (ik, fk, read, move, close, reset, qdump or run)" "no command: status 2"
usage2 "unknown command 'dance' (ik, fk, read, move, close, reset, qdump or run)" "unknown command: status 2" dance
usage2 "read takes no arguments; 1 given" "read with an argument: status 2" --port "$TMP/none" read 1
usage2 "move takes 6 arguments, X Y Z PITCH ROLL GRIP; 5 given" "move with 5 numbers: status 2" move 5 0 5 -90 0
usage2 "no port: give --port PORT or set TEACHMOVER_PORT" "no port: status 2" read
usage2 'X "5x" is not a finite number' "a bad number: status 2, named" ik 5x 0 0 -90 0 0
same "$("$RVG_CALC" fk -32768 0 0 0 0 0 | wc -w)" 6 "a negative first argument is a number, not an option"
same "$("$RVG_CALC" ik -- 5 0 5 -90 0 0)" "0 -1095 -524 0 0 -524" "'--' ends the options"
# failed jobs: status 1, the answer on stdout, the reason on stderr
out=$("$RVG_CALC" ik 30 0 0 -90 0 0 2>"$TMP/err"); rc=$?
same "$rc|$out|$(cat "$TMP/err")" "1|rejected: beyond reach|rvg-calc: beyond reach" "a rejected point: status 1, the reason on both"
out=$("$RVG_CALC" --port "$TMP/none" move 30 0 0 -90 0 0 2>"$TMP/err"); rc=$?
same "$rc|$out" "1|rejected: beyond reach" "a move out of reach: status 1 before the port is opened"
out=$("$RVG_CALC" --port "$TMP/none" read 2>"$TMP/err"); rc=$?
same "$rc|$(head -c 5 "$TMP/err")" "1|rvg-c" "no such port: status 1, named on stderr"
check "no such port: stdout says lost ($out)" [ "${out#lost: }" != "$out" ]
start_tmsim a --fault stop=300@2 --fault restart@5
out=$("$RVG_CALC" move 5 0 5 -90 0 0 --port "$TMP/a" --speed 15 2>"$TMP/err"); rc=$?
same "$rc|$(echo "$out" | cut -d' ' -f1-3)|$(cat "$TMP/err")" \
     "1|stopped 0 -300|rvg-calc: STOP key (the move was aborted on the pendant)" \
     "a stopped move (options after the arguments): status 1, the fault on stderr"
out=$("$RVG_CALC" -s15 --port="$TMP/a" move 5 0 4 -90 0 0 2>"$TMP/err"); rc=$?
same "$rc|$out" "1|lost: controller restart (the registers read back as zero, off the path of @STEP)" \
     "a lost position (short options, --opt=value): status 1"
same "$("$RVG_CALC" move --port "$TMP/a" --speed 15 5 0 1 -90 0 0 | cut -d' ' -f1)" ok \
     "options between the command and its arguments; exit 0 once it moves again"
stop_tmsim a
# tmsim: a failed job is status 1, named
out=$("$TMSIM" --quiet --log "$TMP/no/such/dir/tm.log" 2>"$TMP/err"); rc=$?
same "$rc:$(cat "$TMP/err")" "1:tmsim: --log $TMP/no/such/dir/tm.log: No such file or directory" \
     "tmsim: a log it cannot open: status 1, named"

# -- the man pages ------------------------------------------------------------------
if command -v man >/dev/null 2>&1 && command -v groff >/dev/null 2>&1; then
    for page in rvg-calc tmsim; do
        src="$MANDIR/$page.1"
        case $page in tmsim) p=$TMSIM ;; *) p=$RVG_CALC ;; esac
        check "$page.1 exists" [ -f "$src" ]
        LC_ALL=C.UTF-8 MANWIDTH=1000 man -l "$src" 2>"$TMP/man.err" | col -b >"$TMP/$page.txt"
        check "$page.1 renders with man -l" [ -s "$TMP/$page.txt" ]
        same "$(cat "$TMP/man.err")" "" "$page.1: man -l says nothing on stderr"
        same "$(groff -man -ww -z "$src" 2>&1)" "" "$page.1: groff -man -ww -z has nothing to say"
        missing=""
        for sec in NAME SYNOPSIS DESCRIPTION OPTIONS "EXIT STATUS" ENVIRONMENT FILES EXAMPLES "SEE ALSO"; do
            grep -qx "$sec" "$TMP/$page.txt" || missing="$missing [$sec]"
        done
        same "$missing" "" "$page.1 has every section of man-pages(7)"
        "$p" --help >"$TMP/help.out"
        # every --option of the help, in the rendered page, and as \-\-option
        # in the source (every "-" of it escaped); one awk reads all three
        missing=$(awk 'FILENAME == ARGV[1] { while (match($0, /--[a-z][a-z-]*/)) {
                                                 opt[substr($0, RSTART, RLENGTH)] = 1
                                                 $0 = substr($0, RSTART + RLENGTH) }
                                             next }
                       FILENAME == ARGV[2] { page = page $0 "\n"; next }
                       { src = src $0 "\n" }
                       END { for (o in opt) { n++; e = o; gsub(/-/, "\\-", e)
                                 if (!index(page, o) || !index(src, e)) printf " %s", o }
                             if (!n) printf " (none in --help)" }' \
                  "$TMP/help.out" "$TMP/$page.txt" "$src")
        same "$missing" "" "$page.1 holds every long option of --help, spelled \\-\\-option"
        sed -n '/^EXIT STATUS$/,/^ENVIRONMENT$/p' "$TMP/$page.txt" >"$TMP/exit.txt"
        for v in 0 1 2; do
            grep -q "^ *$v  *[A-Za-z]" "$TMP/exit.txt" || missing="$missing status-$v"
        done
        same "$missing" "" "$page.1: EXIT STATUS lists 0, 1 and 2"
    done
    grep -q "^ *rvg-calc - CALC, the thesis's" "$TMP/rvg-calc.txt"
    check "rvg-calc.1 says it is the thesis's CALC" [ $? -eq 0 ]
    missing=""
    for v in TEACHMOVER_PORT TEACHMOVER_TIMEOUT_SCALE TEACHMOVER_REPLY_MS; do
        grep -q "^ *$v$" "$TMP/rvg-calc.txt" || missing="$missing $v"
    done
    same "$missing" "" "rvg-calc.1: ENVIRONMENT names every variable calc reads"
    grep -q "silent\[=C\]" "$TMP/tmsim.txt" && grep -q "hangup\[=K\]" "$TMP/tmsim.txt" && grep -q "garble\[=B\]" "$TMP/tmsim.txt"
    check "tmsim.1 documents the --fault kinds" [ $? -eq 0 ]
else
    echo "skip - man pages: no man(1) or groff (apt-get install man-db groff-base)"
fi

finish
