# rvg-c: the Register Vector Grammar engine and the rvg English shell.
#   make            build rvg
#   make test       unit tests (ASan/UBSan), peer conformance, robot corpus
#   make bench      words/s and ns/word, robot and peer grammars, vs a DCG
#   make fuzz       libFuzzer on the grammar/lexicon loaders (FUZZ_TIME s)
#   make install    PREFIX/DESTDIR honoured

CC      ?= cc
CFLAGS  ?= -O2 -g
WARN    := -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes
SAN     := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
PREFIX  ?= /usr/local
DESTDIR ?=
SWIPL_CFLAGS := $(patsubst -I%,-isystem %,$(shell pkg-config --cflags swipl))
SWIPL_LIBS   := $(shell pkg-config --libs swipl) -Wl,-rpath,$(shell pkg-config --variable=libdir swipl)
EDIT_LIBS    := -ledit
FUZZ_TIME ?= 60
CLANG   ?= $(shell command -v clang || command -v clang-14 || echo clang)
PEER    ?= ../../shared/peer-rvg

CORE    := vec.c file.c scan.c syn.c lex.c parse.c
APP     := $(CORE) plan.c shell.c edit.c main.c
HDRS    := $(wildcard *.h)

.PHONY: all test bench fuzz clean install unit conformance corpus e2e

all: rvg ../prolog/rvg.qlf

# The planner and Pragma compiled to one quick-load file: rvg starts from
# it when it is newer than every prolog/*.pl (else from the sources).  It
# is named after no module, so that use_module(pragma) in a test never
# picks it instead of pragma.pl.
PLSRC := $(wildcard ../prolog/*.pl)
../prolog/rvg.qlf: $(PLSRC)
	swipl -q -g "create_prolog_flag(rvg_embedded, true, []), qcompile('../prolog/pragma', [include(user)])" -t halt
	mv ../prolog/pragma.qlf $@

rvg: $(APP) $(HDRS)
	$(CC) $(CFLAGS) $(WARN) $(SWIPL_CFLAGS) -o $@ $(APP) $(SWIPL_LIBS) $(EDIT_LIBS) -lm

rvg-asan: $(APP) $(HDRS)
	$(CC) -O1 -g $(WARN) $(SAN) $(SWIPL_CFLAGS) -o $@ $(APP) $(SWIPL_LIBS) $(EDIT_LIBS) -lm

test_unit: test_unit.c $(CORE) $(HDRS)
	$(CC) -O1 -g $(WARN) $(SAN) -o $@ test_unit.c $(CORE) -lcmocka -lm

# The C tests run under ASan/UBSan.  The embedded SWI-Prolog keeps its
# heap until exit, so runs of rvg-asan set ASAN_OPTIONS=detect_leaks=0.
test: test_unit rvg-asan rvg
	@st=0; \
	./test_unit 2>&1 || st=1; \
	sh ../tests/rvg/conformance.sh ./rvg-asan $(PEER) || st=1; \
	ASAN_OPTIONS=detect_leaks=0 sh ../tests/rvg/corpus.sh ./rvg-asan queue || st=1; \
	ASAN_OPTIONS=detect_leaks=0 sh ../tests/rvg/corpus.sh ./rvg-asan backtrack || st=1; \
	ASAN_OPTIONS=detect_leaks=0 sh ../tests/rvg/e2e.sh ./rvg-asan || st=1; \
	ASAN_OPTIONS=detect_leaks=0 sh ../tests/rvg/requests.sh ./rvg-asan || st=1; \
	if [ $$st = 0 ]; then echo "rvg-c: all tests passed"; else echo "rvg-c: TESTS FAILED"; fi; \
	exit $$st

bench_rvg: bench.c $(CORE) $(HDRS)
	$(CC) -O2 -g $(WARN) -o $@ bench.c $(CORE) -lm

# Both strategies on the robot corpus and the peer sentences, then the
# same robot corpus (the same tokens) through an equivalent SWI-Prolog
# DCG, and the ratio of their ns/word.
bench: bench_rvg
	@./bench_rvg ../lexicon/robot.syn ../lexicon/robot.lex ../tests/rvg/corpus.tsv \
	  $(PEER)/bregs.syn $(PEER)/bregs.lex $(PEER)/expected.tsv -t bench-tokens.txt > bench.out
	@swipl -q -g main -t halt ../tests/rvg/dcg_bench.pl bench-tokens.txt >> bench.out
	@cat bench.out
	@awk '/^robot/ { ns[$$2] = $$(NF-6) } /^dcg/ { d = $$(NF) } \
	  /^dcg/ { for (i = 1; i <= NF; i++) if ($$i == "ns/word") d = $$(i-1) } \
	  /^robot/ { for (i = 1; i <= NF; i++) if ($$i == "ns/word") ns[$$2] = $$(i-1) } \
	  END { printf "ratio  DCG ns/word / RVG ns/word: backtrack %.1fx, queue %.1fx\n", d/ns["backtrack"], d/ns["queue"] }' bench.out
	@rm -f bench.out bench-tokens.txt
	@$(MAKE) -s --no-print-directory -C ../calc tmsim && $(MAKE) -s --no-print-directory all bench_seam && ./bench_seam ..
	@sh ../tests/rvg/bench_memory.sh ./rvg

# Sentence to first @STEP byte on the serial line, and start-up, of rvg
# against the planner's own toplevel (tmsim behind a pty of its own).
bench_seam: bench_seam.c
	$(CC) -O2 -g $(WARN) -o $@ bench_seam.c -lm

fuzz_load: fuzz_load.c $(CORE) $(HDRS)
	$(CLANG) -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -o $@ fuzz_load.c $(CORE) -lm

# Seeds: the robot grammar+lexicon, the peer pair if present, and small
# hand-made files; FUZZ_TIME bounds the run (seconds).
fuzz_sent: fuzz_sent.c $(CORE) $(HDRS)
	$(CLANG) -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -o $@ fuzz_sent.c $(CORE) -lm

# The C-to-Prolog boundary: any line through plan.c into Pragma.
fuzz_seam: fuzz_seam.c plan.c $(CORE) $(HDRS)
	$(CLANG) -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all $(SWIPL_CFLAGS) -o $@ fuzz_seam.c plan.c $(CORE) $(SWIPL_LIBS) -lm

fuzz: fuzz_load fuzz_sent fuzz_seam
	mkdir -p fuzz-corpus fuzz-sent-corpus
	grep -v '^#' ../tests/rvg/corpus.tsv | cut -f1 | split -l 1 - fuzz-sent-corpus/s
	{ cat ../lexicon/robot.syn; echo '%%LEX'; cat ../lexicon/robot.lex; } > fuzz-corpus/robot
	if [ -f $(PEER)/bregs.syn ]; then { cat $(PEER)/bregs.syn; echo '%%LEX'; cat $(PEER)/bregs.lex; } > fuzz-corpus/bregs; fi
	printf 'ordering_features A B\nproductions\np X cond +A change -A..B action lex\ninitfinal X\n%%%%LEX\nentries\ne a cat X\n' > fuzz-corpus/mini
	./fuzz_load -max_total_time=$(FUZZ_TIME) -max_len=16384 -timeout=10 fuzz-corpus
	./fuzz_sent -max_total_time=$(FUZZ_TIME) -max_len=2048 -timeout=10 fuzz-sent-corpus
	mkdir -p fuzz-seam-corpus && cp fuzz-sent-corpus/* fuzz-seam-corpus/
	ASAN_OPTIONS=detect_leaks=0 ./fuzz_seam -max_total_time=$(FUZZ_TIME) -max_len=512 -timeout=10 fuzz-seam-corpus

install: rvg ../prolog/rvg.qlf
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/rvg/lexicon $(DESTDIR)$(PREFIX)/share/rvg/prolog
	install -m 755 rvg $(DESTDIR)$(PREFIX)/bin/rvg
	install -m 644 ../lexicon/robot.syn ../lexicon/robot.lex $(DESTDIR)$(PREFIX)/share/rvg/lexicon/
	install -m 644 ../prolog/*.pl $(DESTDIR)$(PREFIX)/share/rvg/prolog/
	if [ -f ../prolog/rvg.qlf ]; then install -m 644 ../prolog/rvg.qlf $(DESTDIR)$(PREFIX)/share/rvg/prolog/; fi

clean:
	rm -f rvg rvg-asan test_unit bench_rvg bench_seam fuzz_load fuzz_sent fuzz_seam *.o ../prolog/rvg.qlf ../prolog/pragma.qlf
	rm -rf fuzz-corpus fuzz-sent-corpus fuzz-seam-corpus crash-* leak-* timeout-* oom-*
