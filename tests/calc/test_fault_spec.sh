#!/bin/sh
# tests/calc/test_fault_spec.sh: every kind of tmsim --fault KIND[=ARG]@N
# behaves as documented (calc/tmsim.c, docs/man/tmsim.1), the fault file
# takes the new kinds too, and bad SPECs are refused.
#
# Each scenario has a tmsim of its own with its fault script fixed at
# start, so the command numbers are those of one client: a calc move is
# command 1 (@READ, connecting), 2 (@STEP) and 3 (@READ, the check); a calc
# read is 1 and 2 (@READ twice).  The scenarios are independent, so they
# run at once as background jobs, and the checks come after every job
# ended: nothing waits on a clock.  tmsim runs --instant, so a real reply
# comes at once and the host's waits can be short: 400 ms for a reply,
# motion at the smallest timeout scale (0.001 x 1.5 x arm time + 400 ms).
. "$(dirname "$0")/lib.sh"
export TEACHMOVER_REPLY_MS=400 TEACHMOVER_TIMEOUT_SCALE=0.001
IK505=$("$CALC" ik 5 0 5 -90 0 0)                 # 0 -1095 -524 0 0 -524
IK504=$("$CALC" ik 5 0 4 -90 0 0)
HOME="0 0 0 0 0 0"

# -- bad SPECs: status 2, named, before any pty is opened ----------------------
refused() {
    want=$1; shift
    out=$(timeout 5 "$TMSIM" --quiet "$@" 2>"$TMP/err"); rc=$?
    if [ "$rc" = 2 ] && [ -z "$out" ] && grep -qF -- "$want" "$TMP/err"; then
        ok "refused: tmsim $1 $2${3:+ ...}"
    else
        bad "refused: tmsim $* (status $rc, stdout '$out', stderr '$(cat "$TMP/err")')"
    fi
}
refused 'tmsim: --fault "stop": no command number (SPEC is KIND[=ARG]@N' --fault stop
refused 'command number "0" is not an integer in 1..1000000' --fault stop@0
refused 'command number "2x" is not' --fault mute@2x
refused 'unknown fault "explode"' --fault explode@2
refused 'mute takes no argument' --fault mute=1@2
refused "stop's argument \"-1\" is not a number of half-steps in 0..1000000" --fault stop=-1@2
refused "silent's argument \"0\" is not a number of commands" --fault silent=0@2
refused "noise's argument \"aside\" is not after, before or next" --fault noise=aside@2
refused "garble's argument \"\" is not" --fault garble=@2
refused 'that command already has a fault (mute)' --fault mute@2 --fault stop@2
many=""; for i in $(seq 1 65); do many="$many --fault mute@$i"; done
# shellcheck disable=SC2086
refused 'more than 64 faults' $many

# -- the scenarios: one tmsim each, launched together ----------------------------
NAMES=""
scenario() { n=$1; shift; NAMES="$NAMES $n"; launch_tmsim "$n" --instant --state "$TMP/$n.state" "$@"; }
scenario sil       --fault silent@2
scenario sil1      --fault silent=1@2
scenario mute      --fault mute@2
scenario garb      --fault garbage@2
scenario gbl       --fault garble@3
scenario gblcr     --fault garble=2@2
scenario gblcon    --fault garble=3@1
scenario gbllong   --fault garble=99@2
scenario part      --fault partial@2
scenario split     --fault split=5@2
scenario dup       --fault duplicate@2
scenario early     --fault early@2
scenario noise     --fault noise@2
scenario noisebef  --fault noise=before@2
scenario noisenext --fault noise=next@2
scenario stop      --fault stop=300@2
scenario key       --fault stop@1
scenario lim       --fault limit=100@2
scenario lim0      --fault limit=0@2
scenario rst       --fault restart@5
scenario hup       --fault hangup@2
scenario two       --fault mute@2 --fault stop=100@5
scenario ff        --fault-file "$TMP/ff.fault"
for n in $NAMES; do await_tmsim "$n" || bad "tmsim $n starts ($(cat "$TMP/$n.out"))"; done
first_hup=$(head -1 "$TMP/hup.out")

# move JOB TMSIM Z: calc move to (5, 0, Z) at speed 15 on tmsim TMSIM.
move() { calc_job "$1" --port "$TMP/$2" --speed 15 move 5 0 "$3" -90 0 0; }
PIDS=""
bg() { "$@" & PIDS="$PIDS $!"; }
sil_job()  { move sil.1 sil 5; calc_job sil.2 --port "$TMP/sil" read; }
sil1_job() { move sil1.1 sil1 5; move sil1.2 sil1 5; }
rst_job()  { move rst.1 rst 5; move rst.2 rst 4; }
hup_job()  { move hup.1 hup 5; calc_job hup.2 --port "$TMP/hup" read; }
two_job()  { move two.1 two 5; move two.2 two 4; }
ff_job()   { echo "1 garble 1" >"$TMP/ff.fault"; move ff.1 ff 5
             echo "2 noise before" >"$TMP/ff.fault"; move ff.2 ff 4; }
# the STOP key at a command that starts no move: a @READ straight on the
# line (19 bytes of reply: "1", CR, "0,0,0,0,0,0,1792", CR)
key_job()  { exec 3<>"$TMP/key"; printf '@READ\r' >&3
             timeout 10 dd bs=1 count=19 <&3 >"$TMP/key.raw" 2>"$TMP/key.dd"; exec 3>&-; }
bg sil_job; bg sil1_job; bg rst_job; bg hup_job; bg two_job; bg ff_job; bg key_job
for n in mute garb gbl gblcr gbllong part split dup early noise noisebef noisenext stop lim lim0; do
    bg move "$n" "$n" 5
done
bg calc_job gblcon --port "$TMP/gblcon" read
for p in $PIDS; do wait "$p"; done

# expect JOB RC FIRST-FIELDS STDERR DESCRIPTION: calc's status, the start of
# its answer, and its stderr (a fixed string it must hold; "" for none).
expect() {
    j=$1 want_rc=$2 head=$3 err=$4 d=$5 got_rc="" o=""
    read -r got_rc <"$TMP/$j.rc"
    IFS= read -r o <"$TMP/$j.out"
    if [ "$got_rc" = "$want_rc" ] && case "$o" in "$head"*) true ;; *) false ;; esac &&
       { [ -z "$err" ] && [ ! -s "$TMP/$j.err" ] || grep -qF -- "$err" "$TMP/$j.err"; }; then
        ok "$d"
    else
        bad "$d (status $got_rc, stdout '$o', stderr '$(err_of "$j")')"
    fi
}
state() { cat "$TMP/$1.state"; }
steps() { grep -c ' @STEP' "$TMP/$1.log"; }

# silent: from command 2 on, no reply and nothing done
expect sil.1 1 "lost: timeout (no reply to @STEP within 403 ms); position unknown: timeout (no reply to @READ within 400 ms)" \
    "calc: timeout" "silent@2: the move and its @READ get no reply: lost"
expect sil.2 1 "lost: $TMP/sil: no TeachMover answers: timeout (no reply to @READ within 400 ms)" \
    "no TeachMover answers" "silent@2: and every command after it"
same "$(state sil)" "$HOME" "silent@2: the move was not carried out"
same "$(grep -c '# fault: silent$' "$TMP/sil.log")" 2 "silent@2: tmsim ignored the two commands after it (the lenient @READ, the next connect)"
# silent=1: that command only
expect sil1.1 1 "stopped $HOME " "calc: timeout (no reply to @STEP within 403 ms)" \
    "silent=1@2: the move gets no reply, and the arm did not move"
expect sil1.2 0 "ok $IK505 " "" "silent=1@2: the next move is answered"
# mute: carried out, reply dropped
expect mute 1 "stopped $IK505 " "calc: timeout (no reply to @STEP within 403 ms)" \
    "mute@2: no reply; the arm is read back at the target"
same "$(state mute)" "$IK505" "mute@2: the move was carried out"
# garbage, garble
expect garb 1 "stopped $IK505 " 'calc: garbled reply ("\x7f?E" in reply to @STEP)' "garbage@2: named, as read back"
expect gbl 1 "stopped $IK505 " 'calc: garbled reply ("?" in reply to @READ)' \
    "garble@3: the first byte of the check's @READ reply is '?'"
expect gblcr 1 "stopped $IK505 " 'calc: garbled reply (partial reply "1?" to @STEP, no CR within 403 ms)' \
    "garble=2@2: the reply's CR is '?': a partial reply"
expect gblcon 1 "lost: $TMP/gblcon: no TeachMover answers: garbled reply (\"?,0,0,0,0,0,0\" in reply to @READ)" \
    "garbled reply" "garble=3@1: byte 3 of the connecting @READ's reply"
expect gbllong 0 "ok $IK505 " "" "garble=99@2: a reply of 2 bytes is sent as it is"
grep -q "# fault: garble: the reply is shorter; sent as it is" "$TMP/gbllong.log"
check "garble=99@2: and tmsim says so" [ $? -eq 0 ]
# partial, split
expect part 1 "stopped $IK505 " 'calc: garbled reply (partial reply "1" to @STEP, no CR within 403 ms)' \
    "partial@2: the first byte, no CR"
expect split 0 "ok $IK505 " "" "split=5@2: a reply a byte at a time is no fault"
grep -q "# fault: split at command 2" "$TMP/split.log"
check "split=5@2: fired at command 2" [ $? -eq 0 ]
# duplicate, early: the same words whenever the second reply came
expect dup 1 "stopped $IK505 " "calc: duplicated reply (2 replies to one @STEP)" "duplicate@2: named"
expect early 1 "stopped $IK505 " "calc: duplicated reply (2 replies to one @STEP)" "early@2: a \"done\" too early, named"
# noise, wherever it is put
expect noise 1 "stopped $IK505 " 'calc: line noise (3 stray bytes "\x15\xfe\x80" after the reply to @STEP)' \
    "noise@2: after the reply"
expect noisebef 1 "stopped $IK505 " 'calc: line noise (3 stray bytes "\x15\xfe\x80" before the reply to @STEP)' \
    "noise=before@2: in front of the reply"
expect noisenext 1 "stopped $IK505 " 'calc: line noise (3 stray bytes "\x15\xfe\x80" after the reply to @STEP)' \
    "noise=next@2: in front of the check's reply: the same words as after"
# stop, limit
expect stop 1 "stopped 0 -300 -144 0 0 -144 " "calc: STOP key (the move was aborted on the pendant)" \
    "stop=300@2: 300 half-steps in"
same "$(state stop)" "0 -300 -144 0 0 -144" "stop=300@2: where tmsim's arm is"
same "$(tr '\r' ' ' <"$TMP/key.raw")" "1 0,0,0,0,0,0,1792 " "stop@1: at a @READ, the key alone: IN shows key 7"
grep -q "# STOP key (no move in flight)" "$TMP/key.log"
check "stop@1: logged as the key with no move in flight" [ $? -eq 0 ]
expect lim 1 "stopped 0 -100 -48 0 0 -48 " "calc: joint limit (the controller cut the move short)" \
    "limit=100@2: cut 100 half-steps in"
expect lim0 1 "stopped $HOME " "calc: joint limit (the controller refused the move)" "limit=0@2: refused"
# restart at the second move's @STEP (command 5): the registers read back zero
expect rst.1 0 "ok $IK505 " "" "restart@5: the first move is untouched"
expect rst.2 1 "lost: controller restart (the registers read back as zero, off the path of @STEP)" \
    "controller restart" "restart@5: the second move finds the registers reset: lost"
same "$(state rst)" "$HOME" "restart@5: tmsim's registers are zero"
# hangup as the command arrives: not carried out; a new line on the link
expect hup.1 1 "lost: line closed (" "line closed" "hangup@2: lost, the line closed"
same "$(state hup)" "$HOME" "hangup@2: the move was not carried out"
check "hangup@2: the link leads to a new pty" [ "$(readlink "$TMP/hup")" != "$first_hup" ]
expect hup.2 0 "ok $HOME " "" "hangup@2: and the arm answers there"
# two faults in one script
expect two.1 1 "stopped $IK505 " "calc: timeout (no reply to @STEP within 403 ms)" "two faults: mute@2 first"
expect two.2 1 "stopped 0 -995 " "calc: STOP key" "two faults: then stop=100@5, 100 half-steps into the second move"
# the fault file takes the new kinds
expect ff.1 1 "stopped $IK505 " 'calc: garbled reply ("?" in reply to @STEP)' "fault file: 'garble 1'"
expect ff.2 1 "stopped $IK504 " 'calc: line noise (3 stray bytes "\x15\xfe\x80" before the reply to @STEP)' \
    "fault file: 'noise before'"
# never a move resent
resent=""
for n in $NAMES; do
    want=1
    case $n in sil1|rst|two|ff) want=2 ;; key|gblcon) want=0 ;; esac
    [ "$(steps "$n")" = "$want" ] || resent="$resent $n($(steps "$n") @STEP, want $want)"
done
same "$resent" "" "every scenario: one @STEP per move sent, none resent"
# shellcheck disable=SC2086
stop_all $NAMES

finish
