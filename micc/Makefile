# micc/Makefile: the MIC compiler.  Links the TeachMover kinematics from
# ../calc (libtmkin.a, built there by `make -C ../calc kin-all`).
#
#   all     micc, plus micc-san (the same under ASan/UBSan) for the tests
#   test    golden test (Appendix C -> D, E), negative corpus, usage and
#           where-micc-writes tests (refusals, links, modes, signals), both builds
#   bench   MIC lines/s on a large generated program; IK solves/s
#   fuzz    libFuzzer on the whole compiler for FUZZTIME seconds (60), the
#           opcode reader and the replay page included; any sanitizer
#           report, undefined behaviour included, stops it
#
# micc --html's page is built from micc/replay.html and the renderer
# ../prolog/web/cell3d.js, turned into the generated header micc_web.h
# by micc_embed (a build tool, not installed).
#
# Flags and the release number come from ../config.mk; installing is the
# top-level Makefile's job.

include ../config.mk

FUZZTIME ?= 60

CALC     := ../calc
MCFLAGS  := $(CPPFLAGS) $(CFLAGS) $(WARN) $(CSTD) -I$(CALC) $(DEPFLAGS)
SRCS     := micc_buf.c micc_diag.c micc_lex.c micc_parse.c micc_code.c micc_list.c micc.c
HDRS     := $(SRCS:.c=.h) $(CALC)/tm_kin.h download.h micc_out.h micc_html.h micc_opc.h $(CALC)/tm_proto.h
DL_LIBS  := $(CALC)/libtmlink.a $(shell pkg-config --libs libserialport 2>/dev/null || echo -lserialport) -lutil
OBJS     := $(SRCS:.c=.o)
SANOBJS  := $(SRCS:.c=.san.o)
# only in the micc command: the replay page and the opcode reader
CMD_SRCS := micc_main.c micc_out.c download.c micc_html.c micc_opc.c
CMD_OBJS := $(CMD_SRCS:.c=.o)
CMD_SANOBJS := $(CMD_SRCS:.c=.san.o)
WEB      := replay.html ../prolog/web/cell3d.js

.PHONY: all test bench fuzz clean kin

all: micc micc-san

kin:
	@$(MAKE) -s --no-print-directory -C $(CALC) kin-all libtmlink.a

$(CALC)/libtmkin.a $(CALC)/libtmkin-san.a $(CALC)/libtmlink.a: kin

# The driver prints the release (--version).
micc_main.o micc_main.san.o: MCFLAGS += $(VERSION_DEF)

# The page's template and the renderer as byte arrays.
micc_embed: micc_embed.c
	$(CC) $(CFLAGS) $(WARN) $(CSTD) $(LDFLAGS) -o $@ $<

micc_web.h: micc_embed $(WEB)
	./micc_embed micc_replay_html replay.html micc_cell3d_js ../prolog/web/cell3d.js > $@.tmp
	mv $@.tmp $@

micc_html.o micc_html.san.o: micc_web.h

%.o: %.c $(HDRS)
	$(CC) $(MCFLAGS) -c -o $@ $<

%.san.o: %.c $(HDRS)
	$(CC) $(MCFLAGS) $(SAN) -c -o $@ $<

micc: $(OBJS) $(CMD_OBJS) $(CALC)/libtmkin.a $(CALC)/libtmlink.a
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $(OBJS) $(CMD_OBJS) $(DL_LIBS) $(CALC)/libtmkin.a -lm

micc-san: $(SANOBJS) $(CMD_SANOBJS) $(CALC)/libtmkin-san.a $(CALC)/libtmlink.a
	$(CC) $(CFLAGS) $(SAN) $(LDFLAGS) -o $@ $(SANOBJS) $(CMD_SANOBJS) $(DL_LIBS) $(CALC)/libtmkin-san.a -lm

micc_bench: $(OBJS) micc_bench.o $(CALC)/libtmkin.a
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $(OBJS) micc_bench.o $(CALC)/libtmkin.a -lm

micc_fuzz: $(SRCS) micc_opc.c micc_html.c micc_fuzz.c $(HDRS) micc_web.h $(CALC)/tm_kin.c
	$(FUZZCC) $(FUZZSAN) $(CSTD) -I$(CALC) -o $@ $(SRCS) micc_opc.c micc_html.c micc_fuzz.c $(CALC)/tm_kin.c -lm

# Both builds run every test, at the same time (each run has its own
# scratch folder); their outputs are printed one after the other and the
# status is the worse of the two.
test: micc micc-san
	@st=0; o=$$(mktemp -d "$${TMPDIR:-/tmp}/micc-both.XXXXXX") || exit 2; \
	sh ../tests/micc/run.sh ./micc > $$o/plain 2>&1 & p=$$!; \
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  sh ../tests/micc/run.sh ./micc-san > $$o/san 2>&1 || st=1; \
	wait $$p || st=1; \
	echo "== micc"; cat $$o/plain; echo "== micc-san"; cat $$o/san; rm -rf $$o; \
	exit $$st

bench: micc_bench micc
	$(MAKE) -C $(CALC) kin-bench
	./micc_bench bench-large.mic
	@n=$$(wc -l < bench-large.mic); t0=$$(date +%s.%N); \
	./micc -l bench-large.lst -o bench-large.opc bench-large.mic || exit 1; \
	t1=$$(date +%s.%N); \
	echo "$$n $$t0 $$t1" | awk '{ printf "micc bench: binary, files included: %d lines in %.3f s = %.0f lines/s\n", $$1, $$3 - $$2, $$1 / ($$3 - $$2) }'
	@./micc_bench --rss ./micc bench-large.mic
	@rm -f bench-large.mic bench-large.lst bench-large.opc

fuzz: micc_fuzz
	mkdir -p fuzz-corpus
	cp -n ../tests/golden/appendix_c.mic ../tests/micc/neg/*.mic ../tests/micc/pos/*.mic \
	  fuzz-corpus/ 2>/dev/null || true
	@# a signed overflow on purpose: the fuzzer must die of it, not go on
	@if out=$$(MICC_FUZZ_UB_PROBE=1 ./micc_fuzz -runs=0 2>&1); then \
	  echo "$$out"; echo "micc_fuzz: undefined behaviour did not stop the fuzzer"; exit 1; \
	else echo "micc_fuzz: undefined behaviour stops the fuzzer ($$(echo "$$out" | grep -o 'runtime error: [^(]*' | head -1))"; fi
	UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1 \
	  ./micc_fuzz -max_total_time=$(FUZZTIME) -max_len=4096 -timeout=5 fuzz-corpus

clean:
	rm -f *.o *.d micc micc-san micc_bench micc_fuzz micc_embed micc_web.h micc_web.h.tmp
	rm -rf fuzz-corpus crash-* leak-* timeout-* oom-*

# Header dependencies, written by -MMD beside each object.
-include $(wildcard *.d)
