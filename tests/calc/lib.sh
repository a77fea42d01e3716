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

# start_tmsim NAME [tmsim options]: link $TMP/NAME, log $TMP/NAME.log.
start_tmsim() {
    n=$1; shift
    "$TMSIM" --link "$TMP/$n" --log "$TMP/$n.log" --quiet "$@" >"$TMP/$n.out" 2>&1 &
    echo $! >"$TMP/$n.pid"
    i=0
    while [ ! -e "$TMP/$n" ] && [ $i -lt 100 ]; do sleep 0.05; i=$((i + 1)); done
    [ -e "$TMP/$n" ]
}

pid_of() { cat "$TMP/$1.pid"; }

stop_tmsim() {
    p=$(pid_of "$1")
    kill "$p" 2>/dev/null
    i=0
    while kill -0 "$p" 2>/dev/null && [ $i -lt 100 ]; do sleep 0.05; i=$((i + 1)); done
    rm -f "$TMP/$1.pid"
}

# regs NAME: the six registers tmsim NAME holds, as "J1 J2 J3 J4 J5 J6".
regs() {
    "$CALC" --port "$TMP/$1" read | awk '{print $2, $3, $4, $5, $6, $7}'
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
