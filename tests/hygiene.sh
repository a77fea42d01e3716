#!/bin/sh
# tests/hygiene.sh: the build behaves as a maintainer expects.
#
#   - `make` alone never installs packages: `make -n all` runs no dpkg and
#     no apt-get (that is `make deps`, which only run and test call);
#   - a changed header rebuilds what includes it, through the -MMD
#     dependency files (asked with `make -n -W HEADER`, which pretends the
#     header is new and touches nothing, so the suites running beside this
#     one keep their programs);
#   - every part compiles with the one set of flags of config.mk;
#   - .gitignore names the build products: each built program is ignored,
#     a new file without an extension (a README) in a part's folder is not;
#   - CI builds with -Werror and runs the suites with make -j2.
# Prints "ok - ..." / "not ok - ..." and a summary; exit 1 on a failure.
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
pass=0 fail=0
ok() { pass=$((pass + 1)); echo "ok - $1"; }
no() { fail=$((fail + 1)); echo "not ok - $1"; }
check() { name=$1; shift; if "$@"; then ok "$name"; else no "$name"; fi; }
has() { printf '%s\n' "$1" | grep -q -- "$2"; }

dry=$(make -n all 2>&1)
check "make -n all runs no dpkg" sh -c '! printf "%s" "$1" | grep -q "dpkg"' _ "$dry"
check "make -n all runs no apt-get" sh -c '! printf "%s" "$1" | grep -q "apt-get"' _ "$dry"
# (read from the Makefile: `make -n test` would run the suites for real,
# since every recipe line that holds $(MAKE) runs under -n)
check "make test and make run call make deps first" \
    sh -c 'for t in test run; do sed -n "/^$t:/{n;p;}" Makefile | grep -q "MAKE.* deps\$" || exit 1; done'

# header -> the objects that include it, part by part
rebuilds() {  # rebuilds PART TARGET HEADER OBJECT...
    part=$1 target=$2 hdr=$3; shift 3
    out=$(make -n -C "$part" -W "$hdr" "$target" 2>&1)
    for o in "$@"; do has "$out" "-o $o " || return 1; done
}
check "rvg-c: a changed lex.h rebuilds lex.o, parse.o and rvg" rebuilds rvg-c rvg lex.h lex.o parse.o rvg
check "rvg-c: a changed plan.h rebuilds plan.o, not vec.o" \
    sh -c 'out=$(make -n -C rvg-c -W plan.h rvg 2>&1); printf "%s" "$out" | grep -q -- "-o plan.o " && ! printf "%s" "$out" | grep -q -- "-o vec.o "'
check "calc: a changed tm_kin.h rebuilds tm_kin.o and calc.so" rebuilds calc all tm_kin.h tm_kin.o calc.so
check "micc: a changed micc_lex.h rebuilds micc_lex.o and micc" rebuilds micc all micc_lex.h micc_lex.o micc
check "every object has its dependency file" \
    sh -c 'for o in calc/*.o micc/*.o rvg-c/*.o; do [ -f "${o%.o}.d" ] || { echo "# no ${o%.o}.d"; exit 1; }; done'

flags() { make -n -C "$1" -W "$2" "$3" 2>&1 | grep -- "-c .*$2" | head -1; }
for spec in "calc tm_proto.c tm_proto.o" "micc micc_lex.c micc_lex.o" "rvg-c vec.c vec.o"; do
    set -- $spec
    line=$(flags "$1" "$2" "$3")
    check "$1 compiles with -std=c11 -D_GNU_SOURCE and the shared warnings" \
        sh -c 'case "$1" in *-std=c11*-D_GNU_SOURCE*-Wall*-Wextra*-Wshadow*|*-Wall*-Wextra*-Wshadow*-std=c11*-D_GNU_SOURCE*) ;; *) exit 1;; esac' _ "$line"
done

if [ -d .git ] && command -v git >/dev/null 2>&1; then
    for p in calc/calc calc/tmsim micc/micc rvg-c/rvg rvg-c/rvg-asan calc/test_calc rvg-c/test_unit; do
        check "git ignores the built $p" git check-ignore -q "$p"
    done
    for p in calc/README micc/LICENSE rvg-c/NOTES; do
        check "git does not ignore a new source file $p" sh -c "! git check-ignore -q '$p'"
    done
else
    echo "SKIPPED: tests/hygiene.sh: no git checkout here, .gitignore not checked"
fi
# A clone has nothing beside it: no doc or source needs ../shared/ to be
# understood.  The peer RVG data is named only where a test uses it when
# it is there (and where the README and docs say so); the thesis scan only
# as the provenance of the goldens.
if [ -d .git ]; then
    cites=$(git grep -n '\.\./shared/' -- . ':!tests/fuzz' ':!tests/hygiene.sh' |
        grep -v '^README.md:[0-9]*:.*peer-rvg' |
        grep -v '^rvg-c/Makefile:[0-9]*:PEER *?= \.\./\.\./shared/peer-rvg$' |
        grep -v '^tests/rvg/conformance' |
        grep -v '^tests/golden/[A-Za-z-]*\.md:[0-9]*:.*shared/seed/')
    if [ -z "$cites" ]; then ok "nothing cites ../shared/ but the optional peer data and the goldens' provenance"
    else no "nothing cites ../shared/ but the optional peer data and the goldens' provenance"; echo "$cites" | sed 's/^/#   /'; fi
fi
check "the tree has its own TeachMover reference" test -s docs/teachmover.md
check "LICENSE is there and the README says what is ours" \
    sh -c 'grep -q "Permission is hereby granted" LICENSE && grep -q "^## What is ours" README.md'
check "CI builds with -Werror" grep -q 'WERROR=-Werror' .ci/run
check "CI runs the suites with make -j2" grep -q 'make -j2 .*test' .ci/run

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
