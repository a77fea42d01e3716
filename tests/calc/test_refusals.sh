#!/bin/sh
# tests/calc/test_refusals.sh: every bad value is refused at the door.
#
# The calc and tmsim option parsers take whole, finite numbers in their
# documented ranges and nothing else (exit 2, the value named); the
# environment's timeouts likewise; tmsim --link never deletes what it did
# not create and removes only its own link; the fuzz targets are built to
# stop on undefined behaviour.
. "$(dirname "$0")/lib.sh"

# refused WANT CMD...: exit 2 at once, nothing on stdout, WANT on stderr.
refused() {
    want=$1; shift
    out=$(timeout 5 "$@" 2>"$TMP/err"); rc=$?
    if [ "$rc" = 2 ] && [ -z "$out" ] && grep -qF -- "$want" "$TMP/err"; then
        ok "refused: $*"
    else
        bad "refused: $* (status $rc, stdout '$out', stderr '$(cat "$TMP/err")')"
    fi
}

# -- calc ----------------------------------------------------------------------
refused 'calc: J1 "1e20" is not an integer in -32768..32767' "$CALC" fk 1e20 0 0 0 0 0
refused 'J6 "1.5" is not an integer' "$CALC" fk 0 0 0 0 0 1.5
refused 'J2 "32768"' "$CALC" fk 0 32768 0 0 0 0
refused 'J3 "0x10"' "$CALC" fk 0 0 0x10 0 0 0
refused 'J1 ""' "$CALC" fk "" 0 0 0 0 0
same "$("$CALC" fk -32768 0 0 0 0 0 | wc -w)" 6 "calc fk -32768 (the 16-bit edge) is a pose"
same "$("$CALC" fk 0 0 0 0 0 0 | cut -d' ' -f1,4)" "5.0023 -90.0000" "calc fk of the zeroed registers: home (J2 = 0, not +1)"
refused 'calc: X "nan" is not a finite number' "$CALC" ik nan 0 0 -90 0 0
refused 'GRIP "inf" is not a finite number' "$CALC" ik 5 0 0 -90 0 inf
refused 'Z "1e999" is not a finite number' "$CALC" ik 5 0 1e999 -90 0 0
refused 'PITCH "-90deg"' "$CALC" ik 5 0 0 -90deg 0 0
out=$("$CALC" ik 1e300 0 0 -90 0 0); rc=$?
same "$rc $out" "1 rejected: beyond reach" "calc ik 1e300: a finite number, refused by the kinematics (status 1)"
refused 'calc: --speed "abc" is not an integer in 0..15' "$CALC" --port fake:x --speed abc read
refused '--speed "16"' "$CALC" --speed 16 move 5 0 5 -90 0 0
refused '--speed "-1"' "$CALC" --speed -1 move 5 0 5 -90 0 0
refused '--speed "3.5"' "$CALC" --speed 3.5 move 5 0 5 -90 0 0
refused '--speed "1e20"' "$CALC" --speed 1e20 move 5 0 5 -90 0 0
refused '--speed "7 "' "$CALC" --speed "7 " move 5 0 5 -90 0 0
refused 'ROLL "x"' "$CALC" --port fake:x move 5 0 5 -90 x 0

start_tmsim a
same "$("$CALC" --port "$TMP/a" --speed 15 move 5 0 5 -90 0 0 | cut -d' ' -f1)" ok "calc --speed 15: accepted"
out=$(TEACHMOVER_TIMEOUT_SCALE=abc "$CALC" --port "$TMP/a" read); rc=$?
same "$rc $out" '1 lost: TEACHMOVER_TIMEOUT_SCALE="abc" is not a number in 0.001..1000' \
     "TEACHMOVER_TIMEOUT_SCALE=abc: refused, named"
out=$(TEACHMOVER_TIMEOUT_SCALE=nan "$CALC" --port "$TMP/a" read)
same "$out" 'lost: TEACHMOVER_TIMEOUT_SCALE="nan" is not a number in 0.001..1000' "TEACHMOVER_TIMEOUT_SCALE=nan: refused"
out=$(TEACHMOVER_REPLY_MS=0 "$CALC" --port "$TMP/a" read)
same "$out" 'lost: TEACHMOVER_REPLY_MS="0" is not an integer in 1..60000' "TEACHMOVER_REPLY_MS=0: refused"
same "$(TEACHMOVER_REPLY_MS=500 TEACHMOVER_TIMEOUT_SCALE=2 "$CALC" --port "$TMP/a" read | cut -c1-2)" ok \
     "good values are accepted"
stop_tmsim a

# -- tmsim options -------------------------------------------------------------
for f in nan inf -inf -1 0 abc "" 1e9 "0.5x"; do
    refused "tmsim: --speed-factor \"$f\" is not a number with 0 < F <= 1000" \
        "$TMSIM" --link "$TMP/never" --speed-factor "$f" --quiet
done
check "a refused tmsim made no link" [ ! -e "$TMP/never" -a ! -L "$TMP/never" ]
refused 'tmsim: --object "5" is not a width in inches, 0..3' "$TMSIM" --object 5 --quiet
refused 'tmsim: --object "nan"' "$TMSIM" --object nan --quiet
refused "tmsim: option '--speed-factor' needs an argument" "$TMSIM" --speed-factor
refused "tmsim: unknown option '--bogus'" "$TMSIM" --bogus

# -- tmsim --link: never delete what it did not create -------------------------
echo "mine" >"$TMP/user-file"
ln -s "$TMP/user-file" "$TMP/user-link"
ln -s "$TMP/nowhere" "$TMP/dangling"
mkdir "$TMP/user-dir"
for p in user-link user-file dangling user-dir; do
    out=$(timeout 5 "$TMSIM" --link "$TMP/$p" --quiet 2>&1); rc=$?
    same "$rc" 1 "tmsim --link $p: refused (exit 1)"
    case "$out" in *"--link $TMP/$p: it already exists; not replaced"*) ok "tmsim --link $p: the message names it" ;;
                   *) bad "tmsim --link $p: the message names it (got '$out')" ;; esac
done
same "$(readlink "$TMP/user-link")" "$TMP/user-file" "the user's symlink is untouched"
same "$(cat "$TMP/user-file")" "mine" "the user's file is untouched"
same "$(readlink "$TMP/dangling")" "$TMP/nowhere" "the dangling symlink is untouched"
check "the directory is untouched" [ -d "$TMP/user-dir" ]

start_tmsim own
stop_tmsim own
check "tmsim removes its own link on exit" [ ! -e "$TMP/own" -a ! -L "$TMP/own" ]
start_tmsim swap
rm -f "$TMP/swap"; ln -s "$TMP/user-file" "$TMP/swap"      # the user takes the path back
stop_tmsim swap
same "$(readlink "$TMP/swap")" "$TMP/user-file" "tmsim leaves a link that is no longer its own"

# -- the fuzz targets stop on undefined behaviour --------------------------------
mk() { env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -s --no-print-directory -C "$ROOT/calc" "$@"; }
# one make run prints the three variables, one per line, and the fuzz
# targets' build commands (-n -B: nothing is built)
mk --eval 'print-%: ; @echo $($*)' print-KIN_FUZZFLAGS print-LINK_FUZZFLAGS print-KIN_FUZZCC \
   >"$TMP/flags"
mk -n -B fuzz_kin fuzz_link >"$TMP/fuzzcmds"
flags() { case $1 in KIN_FUZZFLAGS) sed -n 1p "$TMP/flags" ;; LINK_FUZZFLAGS) sed -n 2p "$TMP/flags" ;;
                     KIN_FUZZCC) sed -n 3p "$TMP/flags" ;; esac; }
for v in KIN_FUZZFLAGS LINK_FUZZFLAGS; do
    case " $(flags $v) " in *" -fno-sanitize-recover=all "*) ok "$v has -fno-sanitize-recover=all" ;;
                            *) bad "$v has -fno-sanitize-recover=all (got '$(flags $v)')" ;; esac
done
same "$(grep -c -e '-fno-sanitize-recover=all' "$TMP/fuzzcmds")" 2 \
     "fuzz_kin and fuzz_link are built with it"
FUZZCC=$(flags KIN_FUZZCC)
if command -v "$FUZZCC" >/dev/null 2>&1; then
    # a target with a signed overflow: built with the targets' own flags, it must stop
    printf '%s\n' '#include <stdint.h>' '#include <stddef.h>' \
      'int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n);' \
      'int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n)' \
      '{ volatile int x = 2147483647; if (n > 0) x += d[0] + 1; return 0; }' >"$TMP/ub.c"
    printf 'A' >"$TMP/ub.in"
    # shellcheck disable=SC2046
    if "$FUZZCC" $(flags KIN_FUZZFLAGS) -o "$TMP/ub" "$TMP/ub.c" 2>"$TMP/ub.cc"; then
        "$TMP/ub" "$TMP/ub.in" >"$TMP/ub.out" 2>&1; rc=$?
        check "undefined behaviour stops a fuzz run (status $rc)" [ "$rc" -ne 0 ]
        grep -q "runtime error: signed integer overflow" "$TMP/ub.out"
        check "and the report says what it was" [ $? -eq 0 ]
    else
        bad "the fuzz flags compile a target ($(head -3 "$TMP/ub.cc"))"
    fi
else
    echo "skip - fuzz flags at run time: no $FUZZCC (make fuzz installs clang)"
fi

finish
