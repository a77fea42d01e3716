# calc/link.mk: CALC (serial link, TeachMover protocol, calc.so, calc) and
# tmsim.  Included by calc/Makefile (CC, CFLAGS, WARN, SAN, DEPFLAGS from
# ../config.mk); every variable here is LINK_.
#
#   calc.so        foreign library for the planner (use_foreign_library)
#   calc           command line: ik, fk, read, move, close, reset, qdump, run
#   tmsim          TeachMover simulator on a pty
#   test_proto     cmocka: protocol against the fake link       (under $(SAN))
#   test_link_sp   cmocka: libserialport glue, -Wl,--wrap=sp_*  (under $(SAN))
#   test_link_tty  cmocka: termios link on an openpty pair      (under $(SAN))
#   test_tmsim     cmocka: the simulated controller             (under $(SAN))
#   test_calc      cmocka: CALC moves/recovery, fake link        (under $(SAN))
#   ../tests/calc/*.sh   end-to-end against tmsim (N passed, N failed)
#   fuzz_link      libFuzzer: host parser on random replies, tmsim on random commands
#
# Plain objects are built -fPIC without sanitizers (calc.so is loaded into
# swipl, where ASan cannot be the first library); the unit tests compile
# the sources again with $(SAN).

LINK_CFLAGS := $(CPPFLAGS) $(CFLAGS) $(WARN) $(CSTD) -fPIC
LINK_SWIPL_CFLAGS := $(shell pkg-config --cflags swipl)
LINK_SP_LIBS := $(shell pkg-config --libs libserialport 2>/dev/null || echo -lserialport)
LINK_CMOCKA := $(shell pkg-config --libs cmocka 2>/dev/null || echo -lcmocka)
LINK_LIBS := $(LINK_SP_LIBS) -lutil -lm

LINK_CORE_SRC := tm_link.c tm_link_tty.c tm_link_sp.c tm_link_fake.c tm_proto.c calc_core.c rvg_cli.c
LINK_CORE_HDR := tm_link.h tm_link_fake.h tm_proto.h calc_core.h tm_kin.h rvg_cli.h
LINK_CORE_OBJ := $(LINK_CORE_SRC:.c=.o)
LINK_SIM_SRC  := tmsim_arm.c
LINK_PROGS    := calc tmsim calc.so
LINK_TESTS    := test_proto test_link_sp test_link_tty test_tmsim test_calc
LINK_SCRIPTS  := $(sort $(wildcard ../tests/calc/test_*.sh))
LINK_WRAP     := $(foreach f,get_port_by_name open close free_port set_baudrate \
                   set_bits set_parity set_stopbits set_flowcontrol \
                   blocking_write blocking_read_next flush \
                   last_error_code last_error_message free_error_message,-Wl,--wrap=sp_$(f))

.PHONY: link-all link-test link-unit link-e2e link-bench link-fuzz link-clean

link-all: $(LINK_PROGS)

$(LINK_CORE_OBJ) tmsim_arm.o calc_main.o tmsim.o: %.o: %.c $(LINK_CORE_HDR) tmsim_arm.h
	$(CC) $(LINK_CFLAGS) $(DEPFLAGS) -c -o $@ $<

# The programs print the release (--version).
calc_main.o tmsim.o: LINK_CFLAGS += $(VERSION_DEF)

# SWI-Prolog.h declares pl_function_t without a prototype.
calc_pl.o: calc_pl.c $(LINK_CORE_HDR)
	$(CC) $(LINK_CFLAGS) -Wno-strict-prototypes $(LINK_SWIPL_CFLAGS) $(DEPFLAGS) -c -o $@ calc_pl.c

libtmlink.a: $(LINK_CORE_OBJ)
	rm -f $@ && ar rcs $@ $^

calc.so: calc_pl.o libtmlink.a $(KIN_LIB)
	$(CC) $(LDFLAGS) -shared -o $@ calc_pl.o libtmlink.a $(KIN_LIB) $(LINK_LIBS)

calc: calc_main.o libtmlink.a $(KIN_LIB)
	$(CC) $(LDFLAGS) -o $@ calc_main.o libtmlink.a $(KIN_LIB) $(LINK_LIBS)

tmsim: tmsim.o tmsim_arm.o libtmlink.a $(KIN_LIB)
	$(CC) $(LDFLAGS) -o $@ tmsim.o tmsim_arm.o libtmlink.a $(KIN_LIB) $(LINK_LIBS)

# Unit tests: sources compiled again with the sanitizers.
LINK_TCC = $(CC) $(LINK_CFLAGS) $(SAN) $(LDFLAGS) -o $@

test_proto: test_proto.c $(LINK_CORE_SRC) $(LINK_CORE_HDR) $(KIN_LIBSAN)
	$(LINK_TCC) test_proto.c $(LINK_CORE_SRC) $(KIN_LIBSAN) $(LINK_CMOCKA) $(LINK_LIBS)

test_link_sp: test_link_sp.c tm_link.c tm_link_sp.c $(LINK_CORE_HDR)
	$(LINK_TCC) test_link_sp.c tm_link.c tm_link_sp.c tm_link_tty.c tm_link_fake.c \
	  $(LINK_WRAP) $(LINK_CMOCKA) $(LINK_LIBS)

test_link_tty: test_link_tty.c $(LINK_CORE_SRC) $(LINK_CORE_HDR) $(KIN_LIBSAN)
	$(LINK_TCC) test_link_tty.c $(LINK_CORE_SRC) $(KIN_LIBSAN) $(LINK_CMOCKA) $(LINK_LIBS)

test_tmsim: test_tmsim.c tmsim_arm.c tmsim_arm.h $(LINK_CORE_SRC) $(LINK_CORE_HDR) $(KIN_LIBSAN)
	$(LINK_TCC) test_tmsim.c tmsim_arm.c $(LINK_CORE_SRC) $(KIN_LIBSAN) $(LINK_CMOCKA) $(LINK_LIBS)

test_calc: test_calc.c tmsim_arm.c tmsim_arm.h $(LINK_CORE_SRC) $(LINK_CORE_HDR) $(KIN_LIBSAN)
	$(LINK_TCC) test_calc.c tmsim_arm.c $(LINK_CORE_SRC) $(KIN_LIBSAN) $(LINK_CMOCKA) $(LINK_LIBS)

bench_link: bench_link.c libtmlink.a $(KIN_LIB)
	$(CC) $(LINK_CFLAGS) $(LDFLAGS) -o $@ bench_link.c libtmlink.a $(KIN_LIB) $(LINK_LIBS)

# Every suite runs, all at once (tests/run_suites.sh; RUN_JOBS=1: one at a
# time), each bounded by timeout; the status is the worst.
link-test: $(LINK_TESTS) $(LINK_PROGS)
	@sh ../tests/run_suites.sh $(addprefix ./,$(LINK_TESTS)) $(LINK_SCRIPTS)

link-bench: bench_link tmsim
	timeout 120 ./bench_link

LINK_FUZZTIME ?= 30
# -fno-sanitize-recover=all: undefined behaviour stops the run as a crash.
LINK_FUZZFLAGS := $(FUZZSAN) $(CSTD)

fuzz_link: fuzz_link.c tmsim_arm.c tmsim_arm.h $(LINK_CORE_SRC) $(LINK_CORE_HDR) tm_kin.c link.mk
	$(FUZZCC) $(LINK_FUZZFLAGS) \
	  -o $@ fuzz_link.c tmsim_arm.c $(LINK_CORE_SRC) tm_kin.c $(LINK_LIBS)

link-fuzz: fuzz_link
	mkdir -p fuzz-link-corpus
	./fuzz_link -max_total_time=$(LINK_FUZZTIME) -max_len=4096 -timeout=10 fuzz-link-corpus

link-clean:
	rm -rf fuzz_link fuzz-link-corpus
	rm -f $(LINK_PROGS) $(LINK_TESTS) bench_link libtmlink.a \
	  $(LINK_CORE_OBJ) tmsim_arm.o calc_pl.o calc_main.o tmsim.o *.d

