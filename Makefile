# RVG System: top-level build.  Every part has its own Makefile; this one
# installs Debian packages, then delegates.  `make run` and `make test` are
# the two set-up commands the README promises.

# The release, printed by every program's --version (each part's Makefile
# reads it from here and passes it as RVG_VERSION).
VERSION := 1.0.0

PREFIX  ?= /usr/local
DESTDIR ?=
SWIPL   ?= swipl

# Debian packages the build and the tests need (see README "Dependencies").
DEB_PKGS := gcc make pkg-config swi-prolog-core swi-prolog-core-packages \
            libserialport-dev check libcmocka-dev libedit-dev
DEB_FUZZ := clang libclang-rt-14-dev

# Parts that already have a Makefile take part in all/test/bench/clean.
PARTS := $(patsubst %/Makefile,%,$(wildcard calc/Makefile micc/Makefile rvg-c/Makefile))

.PHONY: all deps deps-fuzz test test-prolog run bench install clean fuzz fuzz-long

all: deps
	@for p in $(PARTS); do $(MAKE) -C $$p all || exit 1; done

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

# Every suite runs even when an earlier one fails; the status is the worst.
# After each suite, /dev/null must still be a character device: a suite
# that replaced it (a writer renamed a file over it) is named and the run
# stops there, since every later suite would read a file for end-of-file.
test: all
	@st=0; \
	sh tests/no_device_outputs.sh || st=1; \
	$(MAKE) --no-print-directory test-prolog || st=1; \
	sh tests/devnull.sh "planner (tests/prolog)" || exit 1; \
	for p in $(PARTS); do $(MAKE) -C $$p test || st=1; \
	  sh tests/devnull.sh "$$p" || exit 1; done; \
	if [ $$st = 0 ]; then echo "make test: all suites passed"; \
	else echo "make test: FAILED (see above)"; fi; \
	exit $$st

test-prolog:
	$(SWIPL) --on-error=status -q -g main -t halt tests/prolog/run.pl

# `make run`: tmsim on a pseudo-terminal, and the English shell on it
# (tests/rvg/run-shell.sh).  Without the shell, the planner's toplevel.
TMSIM_SPEED ?= 0.1
run: all
	@if [ -x rvg-c/rvg ] && [ -x calc/tmsim ]; then \
	  TMSIM_SPEED=$(TMSIM_SPEED) sh tests/rvg/run-shell.sh; \
	else $(SWIPL) prolog/planner.pl; fi

bench: all
	$(SWIPL) -q -g main -t halt tests/prolog/bench.pl
	@for p in $(PARTS); do $(MAKE) -C $$p bench || exit 1; done

fuzz: deps-fuzz all
	@for p in $(PARTS); do $(MAKE) -C $$p fuzz || exit 1; done

# The long campaign: FUZZ_RUNS (10M) executions per target on the corpus
# kept in tests/fuzz/, minimised back there; figures in tests/fuzz/RESULTS.
fuzz-long: deps-fuzz all
	sh tests/fuzz_long.sh

install: all
	install -d $(DESTDIR)$(PREFIX)/share/rvg/prolog $(DESTDIR)$(PREFIX)/bin
	install -m 644 prolog/*.pl $(DESTDIR)$(PREFIX)/share/rvg/prolog/
	printf '#!/bin/sh\nexec swipl "%s/share/rvg/prolog/planner.pl" "$$@"\n' "$(PREFIX)" \
	  > $(DESTDIR)$(PREFIX)/bin/mic-planner
	chmod 755 $(DESTDIR)$(PREFIX)/bin/mic-planner
	@for p in $(PARTS); do $(MAKE) -C $$p install PREFIX=$(PREFIX) DESTDIR=$(DESTDIR) || exit 1; done

clean:
	@for p in $(PARTS); do $(MAKE) -C $$p clean; done
	rm -f MOVES.MIC
