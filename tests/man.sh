#!/bin/sh
# tests/man.sh: the manual pages in docs/man/.
#
# 1. Every page renders: groff -man -ww finds nothing to warn about, and
#    `MANWIDTH=80 man -l PAGE` succeeds with nothing on standard error.
# 2. Every page has the sections a user looks for (section 1: NAME,
#    SYNOPSIS, DESCRIPTION, OPTIONS, EXIT STATUS, ENVIRONMENT, FILES,
#    EXAMPLES, SEE ALSO, in that order; section 5: NAME, DESCRIPTION,
#    SEE ALSO), its title and NAME line are its file's name, and every
#    page of the RVG System it refers to in SEE ALSO is in docs/man/.
# 3. Each program prints its usage for --help on standard output, exit 0,
#    and every long option that usage names appears in the program's
#    rendered page: rvg-c/rvg (rvg.1), micc/micc (micc.1), calc/calc
#    (installed as rvg-calc: rvg-calc.1), calc/tmsim (tmsim.1) and the
#    planner's launcher, prolog/rvg_planner.pl (rvg-planner.1).
# Build first (make all).  Needs man (man-db) and groff (groff-base).
# Prints "ok - ..." or "not ok - ..." per check, then "N passed, N failed";
# exits 1 on any failure.

ROOT=$(cd "$(dirname "$0")/.." && pwd)
MAN=$ROOT/docs/man
T=$(mktemp -d "${TMPDIR:-/tmp}/man-test.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
pass=0
fail=0
ok()    { pass=$((pass + 1)); echo "ok - $*"; }
notok() { fail=$((fail + 1)); echo "not ok - $*"; }
check() {   # check DESCRIPTION COMMAND...
  d=$1; shift
  if "$@"; then ok "$d"; else notok "$d"; fi
}
finish() { echo "$pass passed, $fail failed"; [ "$fail" -eq 0 ]; exit; }

# The rendering the tests read: plain text, as man prints it on a pipe.
unset MANOPT MANROFFOPT MAN_KEEP_FORMATTING GROFF_TMAC_PATH
render() {  # render PAGE OUT ERR: the text in OUT, man's complaints in ERR
  LC_ALL=C MANWIDTH=80 man --warnings=w -l "$1" >"$2" 2>"$3"
}

for tool in man groff; do
  if ! command -v $tool >"$T/which" 2>&1; then
    notok "$tool is installed (apt-get install man-db groff-base)"
    finish
  fi
done

release=$(sed -n 's/^VERSION *:= *//p' "$ROOT/config.mk")
# --- 1, 2. every page -------------------------------------------------
pages=$(ls "$MAN"/*.[1-9] 2>"$T/ls.err")
check "docs/man/ holds manual pages" [ -n "$pages" ]
for page in $pages; do
  p=$(basename "$page")
  name=${p%.*}
  sec=${p##*.}
  groff -man -ww -z "$page" >"$T/groff.out" 2>&1
  if [ -s "$T/groff.out" ]; then
    notok "$p: groff -man -ww warns"; sed 's/^/#   /' "$T/groff.out"
  else ok "$p: groff -man -ww has no warning"; fi
  render "$page" "$T/$p.txt" "$T/man.err"
  rc=$?
  if [ $rc -ne 0 ] || [ -s "$T/man.err" ]; then
    notok "$p: man -l renders it without a message (exit $rc)"; sed 's/^/#   /' "$T/man.err"
  else ok "$p: man -l renders it without a message"; fi
  # the release in the page's header is the build's (config.mk)
  th=$(sed -n 's/^\.TH [^ ]* [0-9] [^ ]* "RVG System \([^"]*\)".*/\1/p' "$page")
  check "$p: its .TH names the release $release (found '$th')" [ "$th" = "$release" ]
  title=$(head -1 "$T/$p.txt" | awk '{ print $1 }')
  want=$(printf '%s(%s)' "$name" "$sec" | tr '[:lower:]' '[:upper:]')
  check "$p: the title is $want (not '$title')" [ "$title" = "$want" ]
  nameline=$(awk '/^NAME$/ { getline; sub(/^ +/, ""); gsub(/ +/, " "); print; exit }' "$T/$p.txt")
  case $nameline in
    "$name - "?*) ok "$p: the NAME line is '$name - ...'" ;;
    *) notok "$p: the NAME line is '$name - ...' (found '$nameline')" ;;
  esac
  case $sec in
    1) need="NAME|SYNOPSIS|DESCRIPTION|OPTIONS|EXIT STATUS|ENVIRONMENT|FILES|EXAMPLES|SEE ALSO" ;;
    *) need="NAME|DESCRIPTION|SEE ALSO" ;;
  esac
  # the required headings, in the order the page has them
  have=$(grep -E '^[A-Z][A-Z ]*[A-Z]$' "$T/$p.txt" | grep -Ex "$need" | tr '\n' '|' | sed 's/|$//')
  check "$p: sections $need (found $have)" [ "$have" = "$need" ]
  # the RVG System's pages it names in SEE ALSO are here
  sed -n '/^SEE ALSO$/,/^[A-Z]/p' "$T/$p.txt" \
    | grep -oE '(rvg|rvg-[a-z]+|micc|mic|tmsim)\([1-9]\)' | sort -u >"$T/refs"
  while read -r ref; do
    f=$(echo "$ref" | sed 's/(\(.\))$/.\1/')
    check "$p: SEE ALSO $ref is docs/man/$f" [ -f "$MAN/$f" ]
  done <"$T/refs"
done

# --- 3. the programs' options in their pages ----------------------------
# options PAGE NAME COMMAND...: COMMAND --help on stdout, exit 0, and each
# long option it names (on stdout or, when --help is refused, on stderr)
# in PAGE's rendered text.
options() {
  page=$1; prog=$2; shift 2
  "$@" --help >"$T/help.out" 2>"$T/help.err"
  rc=$?
  if [ $rc -eq 0 ] && [ -s "$T/help.out" ]; then
    ok "$prog --help prints the usage on stdout, exit 0"
  else
    notok "$prog --help prints the usage on stdout, exit 0 (exit $rc, $(wc -l <"$T/help.out") lines on stdout)"
  fi
  cat "$T/help.out" "$T/help.err" | grep -oE -- '--[a-z][a-z-]*[a-z]' | sort -u >"$T/opts"
  check "$prog --help names long options" [ -s "$T/opts" ]
  if [ ! -f "$MAN/$page" ]; then
    notok "docs/man/$page exists (for $prog)"
    return
  fi
  render "$MAN/$page" "$T/page.txt" "$T/page.err"
  while read -r opt; do
    if grep -qE -- "(^|[^a-z-])$opt([^a-z-]|$)" "$T/page.txt"; then
      ok "$page names $opt"
    else
      notok "$page names $opt (from $prog --help)"
    fi
  done <"$T/opts"
}

bin() {   # bin PATH: built?
  if [ -x "$ROOT/$1" ]; then return 0; fi
  notok "$1 is built (make all)"
  return 1
}
bin rvg-c/rvg && options rvg.1 rvg "$ROOT/rvg-c/rvg"
bin micc/micc && options micc.1 micc "$ROOT/micc/micc"
bin calc/calc && options rvg-calc.1 rvg-calc "$ROOT/calc/calc"
bin calc/tmsim && options tmsim.1 tmsim "$ROOT/calc/tmsim"
if command -v swipl >"$T/which" 2>&1; then
  options rvg-planner.1 rvg-planner swipl "$ROOT/prolog/rvg_planner.pl" --
else
  notok "swipl is installed (for rvg-planner)"
fi

finish
