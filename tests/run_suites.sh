#!/bin/sh
# tests/run_suites.sh: run test suites at once; report them in order.
#
#   sh tests/run_suites.sh SUITE...
#
# A SUITE is a shell script (NAME.sh, run with sh, bounded by timeout 300),
# a test program (run as it is, bounded by timeout 120), or a command line
# with arguments ("sh ../tests/rvg/corpus.sh ./rvg-asan queue": any SUITE
# with a space, run by sh -c, bounded by timeout 300).  CALC's and the RVG
# engine's suites use it.  The suites are
# independent: each script has its own temporary directory and its own
# tmsims on their own ptys, and waits only for events (a bounded poll for a
# file or a log line) or for the short timeouts it sets itself, never for
# another suite; the unit tests touch no file at all.  So they run
# concurrently, and the whole takes about as long as the longest suite
# instead of the sum.  The outputs are printed whole, in the order given,
# each under "== SUITE (N s)", a failed one followed by "FAILED: SUITE";
# the status is 1 if any failed.  RUN_JOBS=1 runs them one at a time.
out=$(mktemp -d "${TMPDIR:-/tmp}/run-suites.XXXXXX") || exit 2
pids=""
trap 'for p in $pids; do kill "$p" 2>/dev/null; done; rm -rf "$out"' EXIT
trap 'exit 2' INT TERM
i=0
# one SUITE, its output in $out/I.txt, its status in $out/I.rc, how many
# seconds it took in $out/I.s
suite() {
    t0=$(date +%s)
    case $1 in
    *" "*) timeout 300 sh -c "$1" >"$out/$2.txt" 2>&1 ;;
    *.sh) timeout 300 sh "$1" >"$out/$2.txt" 2>&1 ;;
    *)    timeout 120 "$1" >"$out/$2.txt" 2>&1 ;;
    esac
    echo $? >"$out/$2.rc"
    echo $(($(date +%s) - t0)) >"$out/$2.s"
}
for s in "$@"; do
    i=$((i + 1))
    if [ "${RUN_JOBS:-0}" = 1 ]; then
        suite "$s" "$i"
    else
        suite "$s" "$i" &
        pids="$pids $!"
    fi
done
for p in $pids; do wait "$p"; done
pids=""
st=0 i=0
for s in "$@"; do
    i=$((i + 1))
    echo "== $s ($(cat "$out/$i.s" 2>/dev/null) s)"
    cat "$out/$i.txt"
    rc=$(cat "$out/$i.rc" 2>/dev/null)
    [ "$rc" = 0 ] || { echo "FAILED: $s (status ${rc:-none})"; st=1; }
done
exit $st
