# tests/calc/lib.sh: shared helpers for the CALC/tmsim end-to-end scripts.
#
# Each script sources this, starts its own tmsim instances (each on its own
# pty, link, log and pid file under a private temporary directory), counts
# checks, and ends with "N passed, N failed" and a non-zero status on any
# failure.  Cleanup kills only the tmsim processes this script started, by
# the pid each one was given.

ROOT=$(cd "$(dirname "$0")/../.." && pwd)
CALC=${CALC_BIN:-"$ROOT/calc/calc"}
TMSIM=${TMSIM_BIN:-"$ROOT/calc/tmsim"}
SWIPL=${SWIPL:-swipl}
TMP=$(mktemp -d "${TMPDIR:-/tmp}/calc-e2e.XXXXXX")
PASS=0
FAIL=0

cleanup() {
    for f in "$TMP"/*.pid; do
        [ -f "$f" ] || continue
        p=$(cat "$f")
        kill -CONT "$p" 2>/dev/null
        kill "$p" 2>/dev/null
    done
    rm -rf "$TMP"
}
trap cleanup EXIT
trap 'exit 2' INT TERM

ok()  { PASS=$((PASS + 1)); echo "ok - $1"; }
bad() { FAIL=$((FAIL + 1)); echo "not ok - $1"; }

# check DESCRIPTION COMMAND...: passes when COMMAND succeeds.
check() {
    d=$1; shift
    if "$@"; then ok "$d"; else bad "$d"; fi
}

# same A B DESCRIPTION: passes when the two strings are equal.
same() {
    if [ "$1" = "$2" ]; then ok "$3"; else bad "$3 (got '$1', want '$2')"; fi
}

# launch_tmsim NAME [tmsim options]: link $TMP/NAME, log $TMP/NAME.log,
# without waiting for it; await_tmsim NAME waits (a bounded poll) for the
# link.  start_tmsim does both.  Several tmsims may be launched, then
# awaited, so that they start together.
launch_tmsim() {
    n=$1; shift
    "$TMSIM" --link "$TMP/$n" --log "$TMP/$n.log" --quiet "$@" >"$TMP/$n.out" 2>&1 &
    echo $! >"$TMP/$n.pid"
}
await_tmsim() {
    i=0
    while [ ! -e "$TMP/$1" ] && [ $i -lt 500 ]; do sleep 0.01; i=$((i + 1)); done
    [ -e "$TMP/$1" ]
}
start_tmsim() {
    launch_tmsim "$@"
    await_tmsim "$1"
}

# await_log NAME TEXT: a bounded poll (10 s) until tmsim NAME's log holds
# the fixed string TEXT.  For events, not for time: the poll ends as soon
# as the line is there.
await_log() {
    i=0
    while ! grep -qF -- "$2" "$TMP/$1.log" 2>/dev/null && [ $i -lt 1000 ]; do
        sleep 0.01; i=$((i + 1))
    done
    grep -qF -- "$2" "$TMP/$1.log"
}

pid_of() { read -r _pid <"$TMP/$1.pid" && echo "$_pid"; }

stop_tmsim() {
    p=$(pid_of "$1")
    kill "$p" 2>/dev/null
    i=0
    while kill -0 "$p" 2>/dev/null && [ $i -lt 500 ]; do sleep 0.01; i=$((i + 1)); done
    rm -f "$TMP/$1.pid"
}

# stop_all NAME...: stop those tmsims together, one bounded poll for all.
stop_all() {
    ps="" files=""
    for n in "$@"; do read -r _pid <"$TMP/$n.pid" && ps="$ps $_pid"; files="$files $TMP/$n.pid"; done
    # shellcheck disable=SC2086
    rm -f $files
    # shellcheck disable=SC2086
    kill $ps 2>/dev/null
    i=0
    # shellcheck disable=SC2086
    while kill -0 $ps 2>/dev/null && [ $i -lt 500 ]; do sleep 0.01; i=$((i + 1)); done
}

# calc_job NAME CALC-ARGS...: calc with its stdout, stderr and status in
# $TMP/NAME.out, .err, .rc (for jobs run in the background, then awaited).
calc_job() {
    j=$1; shift
    "$CALC" "$@" >"$TMP/$j.out" 2>"$TMP/$j.err"
    echo $? >"$TMP/$j.rc"
}
# out_of NAME, err_of NAME, rc_of NAME: what calc_job NAME left.
out_of() { cat "$TMP/$1.out" 2>/dev/null; }
err_of() { cat "$TMP/$1.err" 2>/dev/null; }
rc_of()  { _rc=""; read -r _rc <"$TMP/$1.rc" 2>/dev/null; echo "$_rc"; }

# regs NAME: the six registers tmsim NAME holds, as "J1 J2 J3 J4 J5 J6".
regs() {
    # shellcheck disable=SC2046
    set -- $("$CALC" --port "$TMP/$1" read)
    echo "$2 $3 $4 $5 $6 $7"
}

steps_in_log() { grep -c ' @STEP' "$TMP/$1.log"; }

finish() {
    echo "$PASS passed, $FAIL failed"
    [ "$FAIL" -eq 0 ]
}

# tally FILE: count the "ok - " / "not ok - " lines a helper program printed.
tally() {
    grep -E '^(not )?ok - ' "$1"
    grep -q '^not ok - ' "$1" && { echo "--- output of the failing phase:"; cat "$1"; }
    PASS=$((PASS + $(grep -c '^ok - ' "$1")))
    FAIL=$((FAIL + $(grep -c '^not ok - ' "$1")))
}
