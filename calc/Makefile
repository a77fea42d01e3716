# calc/: the TeachMover kinematics library (kin.mk, prefix tm_) and CALC,
# the serial link, tmsim and the planner's foreign library (link.mk).
# Each fragment prefixes its variables (KIN_, LINK_) and defines the
# targets kin-all/kin-test/kin-bench/kin-fuzz/kin-clean and link-*.

CC      ?= cc
CFLAGS  ?= -O2 -g
WARN    := -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes
SAN     := -fsanitize=address,undefined -fno-omit-frame-pointer
PREFIX  ?= /usr/local
DESTDIR ?=

.PHONY: all test bench fuzz clean install
all: kin-all link-all
test: kin-test link-test
bench: kin-bench link-bench
fuzz: kin-fuzz link-fuzz
clean: kin-clean link-clean
install: kin-install link-install

include kin.mk
include link.mk
