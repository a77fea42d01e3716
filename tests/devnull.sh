#!/bin/sh
# tests/devnull.sh SUITE: fail loudly if /dev/null is no longer a
# character device, naming SUITE, the suite that ran last.
#
# A writer that replaces its output by rename (as micc's listing did before it
# refused non-regular targets) turns /dev/null into a regular file when pointed at
# it as root; from then on every `</dev/null` reads that file.  make test
# and .ci/run call this after each suite.  As root it also puts the device
# back (mknod c 1 3), so the machine stays usable, but the run still fails.
# DEVNULL_PATH names another path to check (the checker's own test).
suite=${1:-"(unknown suite)"}
dev=${DEVNULL_PATH:-/dev/null}
[ -c "$dev" ] && exit 0
echo "FAILED: $dev is no longer a character device after suite: $suite" >&2
ls -l "$dev" >&2 2>&1 || true
if [ "$dev" = /dev/null ] && [ "$(id -u)" = 0 ]; then
    rm -f /dev/null && mknod -m 666 /dev/null c 1 3 \
        && echo "  (restored /dev/null as the character device 1,3)" >&2
fi
exit 1
