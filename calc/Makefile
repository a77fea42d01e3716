# calc/: the TeachMover kinematics library (kin.mk, prefix tm_) and CALC,
# the serial link, tmsim and the planner's foreign library (link.mk).
# Each fragment prefixes its variables (KIN_, LINK_) and defines the
# targets kin-all/kin-test/kin-bench/kin-fuzz/kin-clean and link-*.

# Flags, sanitizers and the release number come from ../config.mk;
# installing is the top-level Makefile's job.
include ../config.mk

.PHONY: all test bench fuzz clean
all: kin-all link-all
test: kin-test link-test
bench: kin-bench link-bench
fuzz: kin-fuzz link-fuzz
clean: kin-clean link-clean

include kin.mk
include link.mk

# Header dependencies, written by -MMD beside each object.
-include $(wildcard *.d)
