#!/bin/sh
# tests/web/run.sh: the web suite (make test's "web").
#
# test_web.py checks micc --html's replay page (its data against the
# thesis's listing and opcodes, then the page in headless Chromium:
# stepped, screenshots compared where the arm is, no console error, no
# request leaving the machine) and the renderer prolog/web/cell3d.js on
# fixture parts (colours at project()'s places).  micc runs as the
# sanitizer build.  Needs python3, chromium and libjs-three (make deps).
# Build first (make all).  The last line is "N passed, N failed".
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
MICC=$ROOT/micc/micc-san
for need in python3 chromium; do
  if ! command -v $need >/dev/null 2>&1; then
    echo "not ok - $need is installed (make deps)"; echo "0 passed, 1 failed"; exit 1
  fi
done
if [ ! -x "$MICC" ]; then
  echo "not ok - $MICC is built (make all)"; echo "0 passed, 1 failed"; exit 1
fi
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  exec python3 "$ROOT/tests/web/test_web.py" "$MICC"
