# rvg-c: the Register Vector Grammar engine and the rvg English shell.
#   make            build rvg
#   make test       unit tests (ASan/UBSan), conformance, robot corpus
#   make conformance  our conformance set, and the peer's when PEER has it
#   make bench      words/s and ns/word, robot and peer grammars, vs a DCG
#   make fuzz       libFuzzer on the grammar/lexicon loaders (FUZZ_TIME s)
#
# Flags and the release number come from ../config.mk; installing is the
# top-level Makefile's job.  Objects: NAME.o plain, NAME.san.o under the
# sanitizers (rvg-asan, test_unit); -MMD writes their header dependencies.

include ../config.mk

# SWI-Prolog's headers are system headers here: their old-style
# prototypes are not ours to warn about.  libswipl.so.9 is in the default
# library path on Debian (swi-prolog-core), so no rpath.
SWIPL_CFLAGS := $(patsubst -I%,-isystem %,$(shell pkg-config --cflags swipl))
SWIPL_LIBS   := $(shell pkg-config --libs swipl)
EDIT_LIBS    := -ledit
FUZZ_TIME ?= 60
PEER    ?= ../../shared/peer-rvg

CORE    := vec.c file.c scan.c syn.c lex.c parse.c
APP     := $(CORE) plan.c shell.c edit.c main.c rvg_cli.c
HDRS    := $(wildcard *.h)
RCFLAGS := $(CPPFLAGS) $(CFLAGS) $(WARN) $(CSTD) -I../calc $(SWIPL_CFLAGS) $(DEPFLAGS)
# rvg_cli.c, the command-line conventions all programs share, is calc's.
vpath rvg_cli.c ../calc
APP_OBJ := $(APP:.c=.o)
APP_SAN := $(APP:.c=.san.o)
CORE_SAN := $(CORE:.c=.san.o)

.PHONY: all test bench fuzz clean unit conformance corpus e2e

all: rvg ../prolog/rvg.qlf

# The planner and Pragma compiled to one quick-load file: rvg starts from
# it when it is newer than every prolog/*.pl (else from the sources).  It
# is named after no module, so that use_module(pragma) in a test never
# picks it instead of pragma.pl.
PLSRC := $(wildcard ../prolog/*.pl)
../prolog/rvg.qlf: $(PLSRC)
	swipl -q -g "create_prolog_flag(rvg_embedded, true, []), qcompile('../prolog/pragma', [include(user)])" -t halt
	mv ../prolog/pragma.qlf $@

# main.c prints the release (--version).
main.o main.san.o: RCFLAGS += $(VERSION_DEF)

%.o: %.c
	$(CC) $(RCFLAGS) -c -o $@ $<

%.san.o: %.c
	$(CC) $(RCFLAGS) -O1 $(SAN) -c -o $@ $<

rvg: $(APP_OBJ)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $(APP_OBJ) $(SWIPL_LIBS) $(EDIT_LIBS) -lm

rvg-asan: $(APP_SAN)
	$(CC) -O1 -g $(SAN) $(LDFLAGS) -o $@ $(APP_SAN) $(SWIPL_LIBS) $(EDIT_LIBS) -lm

test_unit: test_unit.san.o $(CORE_SAN)
	$(CC) -O1 -g $(SAN) $(LDFLAGS) -o $@ test_unit.san.o $(CORE_SAN) -lcmocka -lm

# The C tests run under ASan/UBSan, all at once (tests/run_suites.sh: each
# has its own scratch folder; outputs printed whole, in order).  The
# embedded SWI-Prolog keeps its heap until exit, so runs of rvg-asan set
# ASAN_OPTIONS=detect_leaks=0.
test: test_unit rvg-asan rvg
	@ASAN_OPTIONS=detect_leaks=0 sh ../tests/run_suites.sh \
	  "sh ../tests/rvg/requests.sh ./rvg-asan" "sh ../tests/rvg/e2e.sh ./rvg-asan" \
	  "sh ../tests/rvg/cli.sh ./rvg-asan" "$(MAKE) -s --no-print-directory conformance" \
	  "sh ../tests/rvg/corpus.sh ./rvg-asan queue" "sh ../tests/rvg/corpus.sh ./rvg-asan backtrack" \
	  ./test_unit; st=$$?; \
	if [ $$st = 0 ]; then echo "rvg-c: all tests passed"; else echo "rvg-c: TESTS FAILED"; fi; \
	exit $$st

# Conformance (tests/rvg/conformance.sh): our own grammar, sentences and
# results (tests/rvg/conformance/) always, the peer's when $(PEER) has them.
# With no peer data there (a fresh clone, or `make conformance
# PEER=/nonexistent`) it also checks the skip: one SKIPPED line, counted.
conformance: rvg-asan
	@out=$$(sh ../tests/rvg/conformance.sh ./rvg-asan $(PEER)); st=$$?; echo "$$out"; \
	if [ ! -f "$(PEER)/expected.tsv" ]; then \
	  if [ "$$(echo "$$out" | grep -c SKIPPED)" != 1 ] || \
	     ! echo "$$out" | tail -n 1 | grep -q ', 1 skipped$$'; then \
	    echo "conformance: missing peer data not said once and counted"; st=1; fi; fi; \
	exit $$st

bench_rvg: bench.o $(CORE:.c=.o)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ bench.o $(CORE:.c=.o) -lm

# Both strategies on the robot corpus and the peer sentences, in process
# and as the whole rvg --syntax-only process on 100,000 sentences and on
# sentences of 2,000 tokens (bench.c says how), then the
# same robot corpus (the same tokens) through an equivalent SWI-Prolog
# DCG, and the ratio of their ns/word on the sentences the DCG accepts
# (the "same" lines: rvg timed again on exactly those).
# The second grammar is the peer's when its data is there, else our own
# conformance grammar (a fresh clone has no peer data).
BENCH_2ND := $(if $(wildcard $(PEER)/expected.tsv),$(PEER)/bregs.syn $(PEER)/bregs.lex $(PEER)/expected.tsv,\
               ../tests/rvg/conformance/arm.syn ../tests/rvg/conformance/arm.lex ../tests/rvg/conformance/expected.tsv)
bench: bench_rvg rvg
	@./bench_rvg ../lexicon/robot.syn ../lexicon/robot.lex ../tests/rvg/corpus.tsv \
	  $(BENCH_2ND) -t bench-tokens.txt -r ./rvg > bench.out
	@swipl -q -g main -t halt ../tests/rvg/dcg_bench.pl bench-tokens.txt bench-dcgset.txt >> bench.out
	@grep -v '^#' ../tests/rvg/corpus.tsv | grep -v '^$$' | \
	  awk 'NR == FNR { keep[$$1] = 1; next } keep[FNR]' bench-dcgset.txt - > bench-dcgset.tsv
	@./bench_rvg ../lexicon/robot.syn ../lexicon/robot.lex bench-dcgset.tsv | \
	  sed -n 's/^robot  /same   /p' >> bench.out
	@cat bench.out
	@awk '/^same/ { for (i = 1; i <= NF; i++) if ($$i == "ns/word") ns[$$2] = $$(i-1) } \
	  /^dcg/ { for (i = 1; i <= NF; i++) if ($$i == "ns/word") d = $$(i-1) } \
	  END { printf "ratio  DCG ns/word / RVG ns/word on the sentences both accept: backtrack %.1fx, queue %.1fx\n", d/ns["backtrack"], d/ns["queue"]; \
	        for (st in ns) printf "goal | rvg against a fair DCG (indexed lexicon, tokenizing on both sides), %s | %.0f ns/word | the DCG %.0f ns/word | %.1fx faster | >= 5x | %s\n", \
	          st, ns[st], d, d/ns[st], (d/ns[st] >= 5 ? "met" : "NOT met") }' bench.out
	@rm -f bench.out bench-tokens.txt bench-dcgset.txt bench-dcgset.tsv
	@$(MAKE) -s --no-print-directory -C ../calc tmsim && $(MAKE) -s --no-print-directory all bench_seam && ./bench_seam ..
	@sh ../tests/rvg/bench_memory.sh ./rvg

# Sentence to first @STEP byte on the serial line, and start-up, of rvg
# against the planner's own toplevel (tmsim behind a pty of its own).
bench_seam: bench_seam.o
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ bench_seam.o -lm

fuzz_load: fuzz_load.c $(CORE) $(HDRS)
	$(FUZZCC) $(FUZZSAN) $(CSTD) -o $@ fuzz_load.c $(CORE) -lm

# Seeds: the robot grammar+lexicon, the peer pair if present, and small
# hand-made files; FUZZ_TIME bounds the run (seconds).
fuzz_sent: fuzz_sent.c $(CORE) $(HDRS)
	$(FUZZCC) $(FUZZSAN) $(CSTD) -o $@ fuzz_sent.c $(CORE) -lm

# The C-to-Prolog boundary: any line through plan.c into Pragma.
fuzz_seam: fuzz_seam.c plan.c $(CORE) $(HDRS)
	$(FUZZCC) $(FUZZSAN) $(CSTD) $(SWIPL_CFLAGS) -o $@ fuzz_seam.c plan.c $(CORE) $(SWIPL_LIBS) -lm

fuzz: fuzz_load fuzz_sent fuzz_seam
	mkdir -p fuzz-corpus fuzz-sent-corpus
	grep -v '^#' ../tests/rvg/corpus.tsv | cut -f1 | split -l 1 - fuzz-sent-corpus/s
	{ cat ../lexicon/robot.syn; echo '%%LEX'; cat ../lexicon/robot.lex; } > fuzz-corpus/robot
	if [ -f $(PEER)/bregs.syn ]; then { cat $(PEER)/bregs.syn; echo '%%LEX'; cat $(PEER)/bregs.lex; } > fuzz-corpus/bregs; fi
	printf 'ordering_features A B\nproductions\np X cond +A change -A..B action lex\ninitfinal X\n%%%%LEX\nentries\ne a cat X\n' > fuzz-corpus/mini
	./fuzz_load -max_total_time=$(FUZZ_TIME) -max_len=16384 -timeout=10 fuzz-corpus
	./fuzz_sent -max_total_time=$(FUZZ_TIME) -max_len=2048 -timeout=10 fuzz-sent-corpus
	mkdir -p fuzz-seam-corpus && cp fuzz-sent-corpus/* fuzz-seam-corpus/
	@# fuzz_seam works in a temporary directory of its own: the corpus by its full path
	ASAN_OPTIONS=detect_leaks=0 ./fuzz_seam -max_total_time=$(FUZZ_TIME) -max_len=512 -timeout=10 $(CURDIR)/fuzz-seam-corpus

clean:
	rm -f rvg rvg-asan test_unit bench_rvg bench_seam fuzz_load fuzz_sent fuzz_seam *.o *.d ../prolog/rvg.qlf ../prolog/pragma.qlf
	rm -rf fuzz-corpus fuzz-sent-corpus fuzz-seam-corpus crash-* leak-* timeout-* oom-*

# Header dependencies, written by -MMD beside each object.
-include $(wildcard *.d)
