# calc/kin.mk: the TeachMover kinematics library (tm_kin), its tests,
# bench and fuzz target.  Included by calc/Makefile, which defines CC,
# CFLAGS, WARN, SAN and DEPFLAGS (../config.mk); every variable here is KIN_.
#
#   libtmkin.a      -fPIC objects, for micc and for calc.so
#   libtmkin-san.a  the same built with $(SAN), for sanitizer test builds
#   test_kin        Check suite, run plain and under $(SAN) by kin-test

KIN_CFLAGS  := $(CPPFLAGS) $(CFLAGS) $(WARN) $(CSTD) -fPIC
KIN_LIBS    := -lm
KIN_CHECK   := $(shell pkg-config --cflags --libs check 2>/dev/null || echo -lcheck_pic -lsubunit -lrt -lm -pthread)
KIN_FUZZTIME ?= 30
# A sanitizer report stops the fuzzer (a crash it keeps), not a line it
# prints and runs on past.
KIN_FUZZFLAGS := $(FUZZSAN) $(CSTD)
KIN_HDR     := tm_kin.h
KIN_LIB     := libtmkin.a
KIN_LIBSAN  := libtmkin-san.a

.PHONY: kin-all kin-test kin-bench kin-fuzz kin-clean

kin-all: $(KIN_LIB) $(KIN_LIBSAN)

tm_kin.o: tm_kin.c $(KIN_HDR)
	$(CC) $(KIN_CFLAGS) $(DEPFLAGS) -c -o $@ tm_kin.c

tm_kin.san.o: tm_kin.c $(KIN_HDR)
	$(CC) $(KIN_CFLAGS) $(SAN) $(DEPFLAGS) -c -o $@ tm_kin.c

$(KIN_LIB): tm_kin.o
	rm -f $@ && ar rcs $@ $^

$(KIN_LIBSAN): tm_kin.san.o
	rm -f $@ && ar rcs $@ $^

test_kin: test_kin.c $(KIN_LIB) $(KIN_HDR)
	$(CC) $(KIN_CFLAGS) $(LDFLAGS) -o $@ test_kin.c $(KIN_LIB) $(KIN_CHECK) $(KIN_LIBS)

test_kin_san: test_kin.c $(KIN_LIBSAN) $(KIN_HDR)
	$(CC) $(KIN_CFLAGS) $(SAN) $(LDFLAGS) -o $@ test_kin.c $(KIN_LIBSAN) $(KIN_CHECK) $(KIN_LIBS)

bench_kin: bench_kin.c $(KIN_LIB) $(KIN_HDR)
	$(CC) $(KIN_CFLAGS) $(LDFLAGS) -o $@ bench_kin.c $(KIN_LIB) $(KIN_LIBS)

fuzz_kin: fuzz_kin.c tm_kin.c $(KIN_HDR) kin.mk
	$(FUZZCC) $(KIN_FUZZFLAGS) -o $@ fuzz_kin.c tm_kin.c $(KIN_LIBS)

# Both builds run, at once (tests/run_suites.sh); the status is the worse of
# the two.  Without Check's fork per test (CK_FORK=no): forking an ASan
# process costs more than the tests do; any failure still fails the run.
kin-test: test_kin test_kin_san
	@UBSAN_OPTIONS=halt_on_error=1 CK_FORK=no sh ../tests/run_suites.sh ./test_kin ./test_kin_san

kin-bench: bench_kin
	./bench_kin

kin-fuzz: fuzz_kin
	mkdir -p fuzz-kin-corpus
	./fuzz_kin -max_total_time=$(KIN_FUZZTIME) -max_len=48 fuzz-kin-corpus

kin-clean:
	rm -f tm_kin.o tm_kin.san.o tm_kin.d tm_kin.san.d $(KIN_LIB) $(KIN_LIBSAN) test_kin test_kin_san \
	  bench_kin fuzz_kin
	rm -rf fuzz-kin-corpus
