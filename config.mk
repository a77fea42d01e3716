# config.mk: the build settings every part shares.
#
# calc/, micc/ and rvg-c/ each include this file, so that one set of
# compiler flags, one release number and one install layout hold for the
# whole tree, whether a part is built from the top (`make`) or alone
# (`make -C micc`).  Override on the command line as usual:
# `make CFLAGS=-O0 WERROR=-Werror PREFIX=/usr DESTDIR=/tmp/stage`.

# The release, printed by every program's --version.
VERSION  := 1.0.0

CC       ?= cc
CFLAGS   ?= -O2 -g
LDFLAGS  ?=
CPPFLAGS ?=
# C11 with the POSIX and GNU extensions (ptys, getline, getopt_long).
CSTD     := -std=c11 -D_GNU_SOURCE
# WERROR=-Werror (CI sets it) turns every warning into an error.
WERROR   ?=
WARN     := -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes $(WERROR)
# Every object writes its header dependencies (-MMD) beside it; the parts
# include the .d files, so a changed header rebuilds what uses it.
DEPFLAGS := -MMD -MP
# Undefined behaviour stops the program (an abort, a failed test) instead
# of printing a message and going on.
SAN      := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
FUZZCC   ?= $(shell command -v clang 2>/dev/null || command -v clang-14 2>/dev/null || echo clang)
FUZZSAN  := -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
VERSION_DEF := -DRVG_VERSION='"$(VERSION)"'

# Install layout (FHS): programs in bin/, the planner and lexicon in
# share/rvg/, CALC's foreign library in lib/rvg/, pages in share/man/.
PREFIX   ?= /usr/local
DESTDIR  ?=
BINDIR   := $(PREFIX)/bin
DATADIR  := $(PREFIX)/share/rvg
LIBDIR   := $(PREFIX)/lib/rvg
MANDIR   := $(PREFIX)/share/man
INCDIR   := $(PREFIX)/include/rvg
