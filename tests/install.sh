#!/bin/sh
# tests/install.sh: a staged install, as a packager makes one.
#
# `make install DESTDIR=D PREFIX=/usr` must put exactly the files of the
# FHS layout (config.mk) under D and nothing else: no header, no static
# library, CALC as rvg-calc (Debian's `calc` package owns bin/calc).  The
# installed programs must run from there, relocated, with the build tree
# out of their way: rvg finds its lexicon and planner through bin/../share/rvg
# and the planner finds calc.so in lib/rvg.  `make install-dev` adds the
# header and the library; `make uninstall` removes every file again.
# Prints "ok - ..." / "not ok - ..." and a summary; exit 1 on a failure.
ROOT=$(cd "$(dirname "$0")/.." && pwd)
TMP=$(mktemp -d "${TMPDIR:-/tmp}/rvg-install.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
D=$TMP/root
pass=0 fail=0
ok() { pass=$((pass + 1)); echo "ok - $1"; }
no() { fail=$((fail + 1)); echo "not ok - $1"; }
check() { name=$1; shift; if "$@"; then ok "$name"; else no "$name"; fi; }

mk() { make --no-print-directory -s -C "$ROOT" "$@" PREFIX=/usr DESTDIR="$D" > "$TMP/make.out" 2>&1; }

check "make install DESTDIR=... PREFIX=/usr" mk install
cat > "$TMP/want" <<EOF
usr/bin/micc
usr/bin/rvg
usr/bin/rvg-calc
usr/bin/rvg-planner
usr/bin/tmsim
usr/lib/rvg/calc.so
usr/share/rvg/lexicon/robot.lex
usr/share/rvg/lexicon/robot.syn
usr/share/rvg/prolog/rvg.qlf
usr/share/rvg/VERSION
EOF
for f in "$ROOT"/prolog/*.pl; do echo "usr/share/rvg/prolog/${f##*/}"; done >> "$TMP/want"
for f in "$ROOT"/prolog/web/*.html "$ROOT"/prolog/web/*.js "$ROOT"/prolog/web/*.css; do
    [ -f "$f" ] && echo "usr/share/rvg/prolog/web/${f##*/}"
done >> "$TMP/want"
for f in "$ROOT"/docs/man/*.[15]; do
    [ -f "$f" ] && echo "usr/share/man/man${f##*.}/${f##*/}"
done >> "$TMP/want"
sort -o "$TMP/want" "$TMP/want"
(cd "$D" && find . -type f -o -type l | sed 's|^\./||' | sort) > "$TMP/got"
if cmp -s "$TMP/want" "$TMP/got"; then ok "exactly the FHS files are installed"
else no "exactly the FHS files are installed"; diff "$TMP/want" "$TMP/got" | sed 's/^/#   /'; fi
check "no header and no static library without install-dev" \
    sh -c "! find '$D' -name '*.h' -o -name '*.a' | grep -q ."
check "bin/calc is not installed" test ! -e "$D/usr/bin/calc"
check "every program is executable" \
    sh -c "for p in rvg micc tmsim rvg-calc rvg-planner; do test -x '$D/usr/bin/'\$p || exit 1; done"
check "the launcher runs the installed planner" grep -q '/usr/share/rvg/prolog/rvg_planner.pl' "$D/usr/bin/rvg-planner"

# Run the installed programs from a folder that is not the tree, with the
# tree's own files out of the search: rvg must load share/rvg, not prolog/.
cd "$TMP" || exit 1
out=$(printf 'where is part1?\n' | "$D/usr/bin/rvg" 2>&1)
check "installed rvg answers" sh -c 'case "$1" in *"part1 is at [5,5,0]"*) ;; *) exit 1;; esac' _ "$out"
printf '?- forall(source_file(F), (write(F), nl)).\n' | "$D/usr/bin/rvg" --prolog > "$TMP/src" 2>&1
check "installed rvg loads its planner from share/rvg" grep -q "^$D/usr/share/rvg/prolog/planner.pl\$" "$TMP/src"
check "installed rvg loads nothing from the build tree" sh -c "! grep -q '^$ROOT/' '$TMP/src'"
out=$("$D/usr/bin/rvg" -c "put part1 on part3" 2>&1)
check "installed rvg -c moves a part (calc.so from lib/rvg)" \
    sh -c 'case "$1" in *"Put part1 on part3"*OK.*) ;; *) exit 1;; esac' _ "$out"
cp "$ROOT/tests/golden/appendix_c.mic" "$TMP/prog.mic"
check "installed micc compiles Appendix C" "$D/usr/bin/micc" -l "$TMP/prog.lst" -o "$TMP/prog.opc" "$TMP/prog.mic"
check "and its listing is Appendix D" cmp -s "$TMP/prog.lst" "$ROOT/tests/golden/appendix_d.lst"
check "installed rvg-calc computes IK" sh -c "'$D/usr/bin/rvg-calc' ik 5 0 5 -90 0 0 > '$TMP/ik.out'"
check "installed tmsim --help" sh -c "'$D/usr/bin/tmsim' --help > '$TMP/tmsim.help'"
check "the planner launcher's script is installed" test -f "$D/usr/share/rvg/prolog/rvg_planner.pl"
check "installed planner launcher --version" sh -c "swipl '$D/usr/share/rvg/prolog/rvg_planner.pl' --version > '$TMP/pl.version' 2>&1"

cd "$ROOT" || exit 1
check "make install-dev" mk install-dev
check "install-dev adds the kinematics header" test -f "$D/usr/include/rvg/tm_kin.h"
check "install-dev adds the kinematics library" test -f "$D/usr/lib/rvg/libtmkin.a"
check "make uninstall" mk uninstall
left=$(cd "$D" && find . -type f -o -type l)
if [ -z "$left" ]; then ok "uninstall leaves no file"
else no "uninstall leaves no file"; echo "$left" | sed 's/^/#   /'; fi
check "uninstall removes share/rvg" test ! -e "$D/usr/share/rvg"

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
