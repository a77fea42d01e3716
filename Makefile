# RVG System: the top-level build.  Every part (calc/, micc/, rvg-c/) has
# its own Makefile; this one builds them in order, runs the suites, and
# installs.  Installing Debian packages is its own target, `make deps`,
# which `make run` and `make test` (the two set-up commands the README
# promises) call first; `make` alone only builds, so it works on any
# machine that has the libraries.  Shared flags and paths: config.mk.

include config.mk

SWIPL   ?= swipl

# Debian packages the build and the tests need (see README "Dependencies").
DEB_PKGS := gcc make pkg-config swi-prolog-core swi-prolog-core-packages \
            libserialport-dev check libcmocka-dev libedit-dev man-db groff-base \
            libjs-three chromium python3
DEB_FUZZ := clang libclang-rt-14-dev
DEB_PKG_TOOLS := dpkg-dev debhelper fakeroot lintian

PARTS := calc micc rvg-c

.PHONY: all deps deps-fuzz deps-deb test suites run bench web-shots install install-dev \
        uninstall clean fuzz fuzz-long deb deb-test $(PARTS) \
        $(addprefix suite-,static hygiene prolog $(PARTS) web live man install dialogue)

all: $(PARTS)

# micc links calc's kinematics and link libraries; rvg-c's tests drive tmsim.
$(PARTS):
	@$(MAKE) --no-print-directory -C $@ all
micc rvg-c: calc

# Install what is missing (as root), or print the exact command and stop.
deps:
	@missing=""; for p in $(DEB_PKGS); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' \
	    || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "deps: installing$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing >/dev/null || exit 1; \
	  else \
	    echo "deps: missing packages; run as root:"; \
	    echo "  apt-get install -y$$missing"; exit 1; \
	  fi; \
	fi

deps-fuzz: deps
	@$(MAKE) --no-print-directory deps DEB_PKGS="$(DEB_FUZZ)"

deps-deb: deps
	@$(MAKE) --no-print-directory deps DEB_PKGS="$(DEB_PKG_TOOLS)"

# `make test`: packages, the build, then every suite.  The suites run in
# parallel (as many as the machine has cores, unless -j was given), each
# one's output kept together (--output-sync=recurse); every suite runs even when another
# fails (-k).  After each suite /dev/null must still be a character
# device: a suite that replaced it (a writer renamed a file over it) is
# named.  The status is the worst of them.
NPROC := $(shell nproc 2>/dev/null || echo 1)
JOBS   = $(if $(filter -j%,$(MAKEFLAGS)),,-j$(NPROC))
test:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory all
	@if $(MAKE) --no-print-directory -k $(JOBS) --output-sync=recurse suites; then \
	  echo "make test: all suites passed"; \
	else echo "make test: FAILED (see the suites marked FAILED above)"; exit 1; fi

# Longest first, so that two at a time finish together.
suites: $(addprefix suite-,rvg-c prolog live web micc calc man install dialogue hygiene static)

# One suite: run it, then check /dev/null, naming the suite.
define suite
	@echo "== suite $(1)"; t0=$$(date +%s); \
	if $(2); then r=passed; else r=FAILED; st=1; fi; \
	echo "== suite $(1): $$r in $$(( $$(date +%s) - t0 )) s"; \
	sh tests/devnull.sh "$(1)" || st=1; exit $${st:-0}
endef

suite-static:
	$(call suite,static,sh tests/no_device_outputs.sh)
suite-hygiene:
	$(call suite,build hygiene,sh tests/hygiene.sh)
suite-prolog:
	$(call suite,planner (tests/prolog),$(SWIPL) --on-error=status -q -g main -t halt tests/prolog/run.pl)
$(addprefix suite-,$(PARTS)):
	$(call suite,$(@:suite-%=%),$(MAKE) --no-print-directory -C $(@:suite-%=%) test)
# tests/web/run.sh: micc --html's replay page and the renderer alone;
# tests/web/live.sh: rvg --web, the live view, its API and its page
suite-web:
	$(call suite,web replay (tests/web/run.sh),sh tests/web/run.sh)
suite-man:
	$(call suite,man pages,sh tests/man.sh)
# The dialogues (tests/dialogue/): SHRDLU's 44 turns on tests/worlds/shrdlu.pl
# ("N/44 turns pass"), the event memory's own questions, and other wordings
# of what the SHRDLU turns needed (shrdlu_words.txt).
suite-dialogue:
	$(call suite,dialogues (tests/dialogue),sh tests/dialogue/run.sh tests/dialogue/shrdlu.txt && sh tests/dialogue/run.sh tests/dialogue/memory.txt && sh tests/dialogue/run.sh tests/dialogue/shrdlu_words.txt)
suite-install:
	$(call suite,staged install,sh tests/install.sh)
suite-live:
	$(call suite,web view (tests/web/live.sh),sh tests/web/live.sh rvg-c/rvg-asan)

test-prolog:
	$(SWIPL) --on-error=status -q -g main -t halt tests/prolog/run.pl

# `make run`: tmsim on a pseudo-terminal, and the English shell on it
# (tests/rvg/run-shell.sh), with the web view on WEB_PORT (a free port
# when that one is taken); rvg prints its address.
TMSIM_SPEED ?= 0.1
WEB_PORT ?= 8086
run:
	@$(MAKE) --no-print-directory deps
	@$(MAKE) --no-print-directory all
	@TMSIM_SPEED=$(TMSIM_SPEED) sh tests/rvg/run-shell.sh --web $(WEB_PORT)

# The README's pictures of the web view (docs/img/web-*.png): the web
# suite's screenshots of its dialogue, kept.
web-shots: all
	RVG_WEB_SHOTS=$(CURDIR)/docs/img sh tests/web/live.sh

# Every benchmark, then their goals as one table (tests/bench.sh).
bench: all
	@SWIPL=$(SWIPL) MAKE=$(MAKE) sh tests/bench.sh

fuzz: deps-fuzz all
	@for p in $(PARTS); do $(MAKE) -C $$p fuzz || exit 1; done

# The long campaign: FUZZ_RUNS (10M) executions per target on the corpus
# kept in tests/fuzz/, minimised back there; figures in tests/fuzz/RESULTS.
fuzz-long: deps-fuzz all
	sh tests/fuzz_long.sh

# What `make install` puts where (config.mk has the directories).  The
# thesis's CALC is installed as rvg-calc: Debian's own `calc` package owns
# /usr/bin/calc.  The planner launcher is a two-line script that runs
# prolog/rvg_planner.pl from DATADIR (its --version reads DATADIR/VERSION).  No headers and no static library:
# `make install-dev` adds them.  `make uninstall` removes exactly these.
BIN_FILES  := rvg micc tmsim rvg-calc rvg-planner
PL_FILES   := $(notdir $(wildcard prolog/*.pl)) rvg.qlf
WEB_FILES  := $(notdir $(wildcard prolog/web/*.html prolog/web/*.js prolog/web/*.css))
LEX_FILES  := robot.syn robot.lex
MAN1_FILES := $(notdir $(wildcard docs/man/*.1))
MAN5_FILES := $(notdir $(wildcard docs/man/*.5))

install: all
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(DATADIR)/prolog $(DESTDIR)$(DATADIR)/lexicon \
	  $(DESTDIR)$(LIBDIR) $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man5
	install -m 755 rvg-c/rvg micc/micc calc/tmsim $(DESTDIR)$(BINDIR)/
	install -m 755 calc/calc $(DESTDIR)$(BINDIR)/rvg-calc
	printf '#!/bin/sh\nexec swipl "%s/prolog/rvg_planner.pl" -- "$$@"\n' "$(DATADIR)" \
	  > $(DESTDIR)$(BINDIR)/rvg-planner
	chmod 755 $(DESTDIR)$(BINDIR)/rvg-planner
	@# -p keeps the times: rvg starts from rvg.qlf only while it is newer
	@# than every source beside it.
	install -p -m 644 prolog/*.pl prolog/rvg.qlf $(DESTDIR)$(DATADIR)/prolog/
	install -d $(DESTDIR)$(DATADIR)/prolog/web
	install -m 644 $(addprefix prolog/web/,$(WEB_FILES)) $(DESTDIR)$(DATADIR)/prolog/web/
	echo "$(VERSION)" > $(DESTDIR)$(DATADIR)/VERSION
	install -m 644 $(addprefix lexicon/,$(LEX_FILES)) $(DESTDIR)$(DATADIR)/lexicon/
	install -m 644 calc/calc.so $(DESTDIR)$(LIBDIR)/
	$(if $(MAN1_FILES),install -m 644 $(addprefix docs/man/,$(MAN1_FILES)) $(DESTDIR)$(MANDIR)/man1/)
	$(if $(MAN5_FILES),install -m 644 $(addprefix docs/man/,$(MAN5_FILES)) $(DESTDIR)$(MANDIR)/man5/)

install-dev: all
	install -d $(DESTDIR)$(INCDIR) $(DESTDIR)$(LIBDIR)
	install -m 644 calc/tm_kin.h $(DESTDIR)$(INCDIR)/
	install -m 644 calc/libtmkin.a $(DESTDIR)$(LIBDIR)/

uninstall:
	rm -f $(addprefix $(DESTDIR)$(BINDIR)/,$(BIN_FILES))
	rm -f $(addprefix $(DESTDIR)$(DATADIR)/prolog/,$(PL_FILES))
	rm -f $(addprefix $(DESTDIR)$(DATADIR)/prolog/web/,$(WEB_FILES))
	rm -f $(addprefix $(DESTDIR)$(DATADIR)/lexicon/,$(LEX_FILES)) $(DESTDIR)$(DATADIR)/VERSION
	rm -f $(DESTDIR)$(LIBDIR)/calc.so $(DESTDIR)$(LIBDIR)/libtmkin.a $(DESTDIR)$(INCDIR)/tm_kin.h
	rm -f $(addprefix $(DESTDIR)$(MANDIR)/man1/,$(MAN1_FILES)) $(addprefix $(DESTDIR)$(MANDIR)/man5/,$(MAN5_FILES))
	-rmdir $(DESTDIR)$(DATADIR)/prolog/web $(DESTDIR)$(DATADIR)/prolog $(DESTDIR)$(DATADIR)/lexicon $(DESTDIR)$(DATADIR) \
	  $(DESTDIR)$(LIBDIR) $(DESTDIR)$(INCDIR) 2>/dev/null

# The Debian package, built from a copy of the tracked files in a scratch
# folder (dpkg-buildpackage writes beside the source tree), then linted,
# installed, run and removed: tests/deb.sh (as root; .ci/run calls it).
deb: deps-deb
	sh tests/deb.sh --build-only
deb-test: deps-deb
	sh tests/deb.sh

clean:
	@for p in $(PARTS); do $(MAKE) -C $$p clean; done
	rm -f MOVES.MIC
