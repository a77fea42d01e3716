#!/bin/sh
# tests/deb.sh [--build-only]: build the Debian package and try it.
#
# dpkg-buildpackage writes its results beside the source tree, so the
# package is built from a copy of the project's files (tracked, or new and
# not ignored) in a scratch folder, never from the clone itself.  Then, as
# root: lintian must report no error and no warning that debian/README.lintian
# does not explain; the package installs with dpkg -i; the installed
# programs run from /usr/bin; dpkg -r removes every file again.  Without
# root or dpkg-buildpackage it prints one SKIPPED line.  `make deb` keeps
# the .deb (and stops after lintian), in the folder it prints.
ROOT=$(cd "$(dirname "$0")/.." && pwd)
build_only=no; [ "$1" = --build-only ] && build_only=yes
VERSION=$(sed -n 's/^VERSION *:= *//p' "$ROOT/config.mk")
pass=0 fail=0
ok() { pass=$((pass + 1)); echo "ok - $1"; }
no() { fail=$((fail + 1)); echo "not ok - $1"; }
check() { name=$1; shift; if "$@"; then ok "$name"; else no "$name"; fi; }

if ! command -v dpkg-buildpackage >/dev/null 2>&1; then
    echo "SKIPPED: tests/deb.sh: dpkg-buildpackage is not installed (make deps-deb)"; exit 0
fi
if [ "$build_only" = no ] && [ "$(id -u)" != 0 ]; then
    echo "SKIPPED: tests/deb.sh: installing the package needs root"; exit 0
fi
TMP=$(mktemp -d "${TMPDIR:-/tmp}/rvg-deb.XXXXXX")
[ "$build_only" = no ] && trap 'rm -rf "$TMP"' EXIT
SRC=$TMP/rvg-$VERSION
mkdir -p "$SRC"
if [ -d "$ROOT/.git" ]; then
    (cd "$ROOT" && git ls-files -co --exclude-standard -z | xargs -0 cp --parents -t "$SRC")
else
    (cd "$ROOT" && tar cf - --exclude=.git .) | (cd "$SRC" && tar xf -) && make -s -C "$SRC" clean >/dev/null
fi

(cd "$SRC" && dpkg-buildpackage -us -uc -b) > "$TMP/build.log" 2>&1
st=$?
deb=$(ls "$TMP"/rvg_"$VERSION"_*.deb 2>/dev/null | head -1)
if [ $st = 0 ] && [ -n "$deb" ]; then ok "dpkg-buildpackage -us -uc -b builds $(basename "$deb")"
else no "dpkg-buildpackage -us -uc -b"; tail -30 "$TMP/build.log" | sed 's/^/#   /'; echo "$pass passed, $fail failed"; exit 1; fi

# lintian: every tag it prints must be explained in debian/README.lintian
# (a line starting with the tag's name); errors are never accepted.
if command -v lintian >/dev/null 2>&1; then
    lintian --tag-display-limit 0 "$deb" "$TMP"/*.changes > "$TMP/lintian.out" 2>&1
    unexplained=$(sed -n 's/^[EWIP]: [^ ]*: \([^ ]*\).*/\1/p' "$TMP/lintian.out" | sort -u |
        while read -r tag; do grep -q "^$tag\b" "$ROOT/debian/README.lintian" 2>/dev/null || echo "$tag"; done)
    check "lintian: no error" sh -c "! grep -q '^E:' '$TMP/lintian.out'"
    if [ -z "$unexplained" ]; then ok "lintian: every tag is explained in debian/README.lintian"
    else no "lintian: unexplained tags: $(echo $unexplained)"; sed 's/^/#   /' "$TMP/lintian.out"; fi
else
    no "lintian is installed"
fi
if [ "$build_only" = yes ]; then
    echo "$pass passed, $fail failed; the package: $deb"; [ "$fail" = 0 ]; exit
fi

check "dpkg -i installs it" sh -c "dpkg -i '$deb' > '$TMP/install.log' 2>&1"
cd "$TMP" || exit 1
out=$(printf 'where is part1?\n' | /usr/bin/rvg 2>&1)
check "/usr/bin/rvg answers" sh -c 'case "$1" in *"part1 is at [5,5,0]"*) ;; *) exit 1;; esac' _ "$out"
out=$(/usr/bin/rvg -c "put part1 on part3" 2>&1)
check "/usr/bin/rvg -c moves a part" sh -c 'case "$1" in *"Put part1 on part3"*OK.*) ;; *) exit 1;; esac' _ "$out"
cp "$ROOT/tests/golden/appendix_c.mic" prog.mic
check "/usr/bin/micc compiles Appendix C to Appendix D" \
    sh -c "/usr/bin/micc -l prog.lst -o prog.opc prog.mic && cmp -s prog.lst '$ROOT/tests/golden/appendix_d.lst'"
check "/usr/bin/rvg-calc computes IK" sh -c "/usr/bin/rvg-calc ik 5 0 5 -90 0 0 > ik.out"
check "/usr/bin/rvg-planner --version" sh -c "/usr/bin/rvg-planner --version > pl.out 2>&1"
check "man rvg finds the installed page" sh -c "man -w rvg | grep -q '^/usr/share/man/man1/rvg.1'"
check "dpkg -r removes it" sh -c "dpkg -r rvg > '$TMP/remove.log' 2>&1"
check "no program is left in /usr/bin" \
    sh -c "for p in rvg micc rvg-calc tmsim rvg-planner; do test ! -e /usr/bin/\$p || exit 1; done"
check "/usr/share/rvg is gone" test ! -e /usr/share/rvg
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
