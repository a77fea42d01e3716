#!/bin/sh
# The web view's suite (docs/web.md): rvg --web on a free port, on tmsim
# (CALC's simulator) on a private pty, from the built-in world; the HTTP
# API, the token and Origin refusals and the event stream (checks.pl);
# headless Chromium loading the page, screenshots before and after two
# requests, checked (browser.pl over the DevTools protocol, png_check.py);
# and, in one planner process with no rvg, a client that never reads and
# the planner toplevel's /say (slow.pl).  usage: live.sh [RVG]
# Everything it starts is stopped by its pid; its files are in one
# scratch folder, removed at the end (kept, and named, when a check fails).
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
RVG=${1:-$ROOT/rvg-c/rvg}
case "$RVG" in /*) ;; *) RVG="$(pwd)/$RVG" ;; esac
T=$(mktemp -d "${TMPDIR:-/tmp}/rvg-web.XXXXXX")
pids=""
st=0
cleanup() {
  exec 3>&- 2>/dev/null
  for p in $pids; do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
  if [ "$st" = 0 ] && [ -z "$RVG_WEB_KEEP" ]; then rm -rf "$T"; else echo "web: files kept in $T"; fi
}
trap cleanup EXIT
trap 'st=2; exit 2' INT TERM
fail() { echo "web FAILED: $*"; st=1; }
cd "$T" || exit 2

# 1. tmsim on a pty, rvg --web 0 on it, its standard input a fifo we hold
#    open (rvg reads sentences from it, like a pipe).
setsid "$ROOT/calc/tmsim" --link "$T/tty" --log "$T/tmsim.log" --quiet > "$T/tmsim.out" 2>&1 &
pids="$pids $!"
i=0; while [ ! -e "$T/tty" ] && [ $i -lt 100 ]; do sleep 0.05; i=$((i + 1)); done
[ -e "$T/tty" ] || { fail "tmsim did not start"; cat "$T/tmsim.out"; exit 1; }
mkfifo "$T/in"
# (the ASan build: SWI-Prolog's threads free their own signal stacks,
# which ASan's would then fail to unmap: use_sigaltstack=0)
ASAN_OPTIONS=detect_leaks=0:use_sigaltstack=0 "$RVG" --web 0 --port "$T/tty" < "$T/in" > "$T/rvg.out" 2>&1 &
rpid=$!
pids="$pids $rpid"
exec 3> "$T/in"
i=0; while ! grep -q '^Web view: http' "$T/rvg.out" && [ $i -lt 200 ]; do sleep 0.05; i=$((i + 1)); done
URL=$(sed -n 's/^Web view: \(http:[^ ]*\)$/\1/p' "$T/rvg.out")
[ -n "$URL" ] || { fail "rvg --web printed no URL"; cat "$T/rvg.out"; exit 1; }
case "$URL" in http://127.0.0.1:[0-9]*/\?token=[0-9a-f]*) ;; *) fail "URL '$URL' is not http://127.0.0.1:PORT/?token=HEX";; esac

# 2. The API and the events.
timeout 60 swipl "$ROOT/tests/web/checks.pl" "$URL" 3>&- || fail "checks.pl"

# 3. The page in headless Chromium.  No name resolves (only 127.0.0.1 is
#    reachable), nothing is fetched in the background.
if command -v chromium > /dev/null 2>&1; then
  chromium --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader \
    --user-data-dir="$T/chromium" --remote-debugging-port=0 --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --disable-default-apps --disable-extensions --metrics-recording-only \
    --host-resolver-rules="MAP * ~NOTFOUND , EXCLUDE 127.0.0.1" about:blank > "$T/chromium.log" 2>&1 3>&- &
  cpid=$!
  pids="$pids $!"
  i=0; while [ ! -s "$T/chromium/DevToolsActivePort" ] && [ $i -lt 200 ]; do sleep 0.05; i=$((i + 1)); done
  if [ -s "$T/chromium/DevToolsActivePort" ]; then
    # checks.pl left part1 on part3: the page starts from the built-in world and pose again
    printf '%s\n' "reset the world" "move the arm to 5 0 0" "where is part1?" >&3
    i=0; while ! grep -q '^part1 is at \[5,5,0\], on the table\.$' "$T/rvg.out" && [ $i -lt 100 ]; do sleep 0.05; i=$((i + 1)); done
    mkdir "$T/shots"
    if timeout 90 swipl "$ROOT/tests/web/browser.pl" "$T/chromium/DevToolsActivePort" "$URL" "$T/shots" 3>&-; then
      python3 "$ROOT/tests/web/png_check.py" "$T/shots/shots.json" || fail "png_check.py"
      if [ -n "$RVG_WEB_SHOTS" ]; then   # the README's pictures: make web-shots
        cp "$T/shots/before.png" "$RVG_WEB_SHOTS/web-start.png.tmp" && mv "$RVG_WEB_SHOTS/web-start.png.tmp" "$RVG_WEB_SHOTS/web-start.png"
        cp "$T/shots/dialogue.png" "$RVG_WEB_SHOTS/web-dialogue.png.tmp" && mv "$RVG_WEB_SHOTS/web-dialogue.png.tmp" "$RVG_WEB_SHOTS/web-dialogue.png"
      fi
    else
      fail "browser.pl"
    fi
  else
    fail "chromium did not start"; tail -5 "$T/chromium.log"
  fi
  kill "$cpid" 2>/dev/null
else
  fail "chromium is not installed (make deps)"
fi

# 4. rvg saw the web's requests on its terminal; it ends cleanly.
grep -q '^web> put part1 on part3$' "$T/rvg.out" || fail "the terminal does not show the web request"
exec 3>&-
wait "$rpid"; rc=$?
[ "$rc" = 0 ] || { fail "rvg --web ended with status $rc"; tail -5 "$T/rvg.out"; }
if grep -q 'ERROR\|Warning\|died' "$T/rvg.out"; then fail "rvg printed errors"; grep 'ERROR\|Warning\|died' "$T/rvg.out"; fi

# 5. A client that never reads; the planner toplevel's /say.
timeout 60 swipl "$ROOT/tests/web/slow.pl" || fail "slow.pl"

[ "$st" = 0 ] && echo "web: all checks passed"
exit $st
