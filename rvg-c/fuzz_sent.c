/*
** fuzz_sent.c -- libFuzzer target for sentences: tokenizer, parser, lexicon.
**
** The robot grammar and lexicon are loaded once; each input is one
** sentence, split, parsed with both strategies; an accepted path's steps
** are walked as plan.c walks them to build the CPSR term, and an unknown
** word gets its suggestions.  Pragma itself is Prolog (prolog/pragma.pl)
** and is driven with garbled sentences by tests/rvg/e2e.sh.  Nothing a
** user can type may crash this path.
*/
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "parse.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static rvg_grammar *G;
static rvg_lexicon *X;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  char err[512];
  if (!G) {
    G = rvg_syn_load("../lexicon/robot.syn", err, sizeof err);
    X = G ? rvg_lex_load(G, "../lexicon/robot.lex", err, sizeof err) : NULL;
    if (!X) { fprintf(stderr, "%s\n", err); abort(); }
  }
  char *line = malloc(size + 1);
  if (!line) return 0;
  memcpy(line, data, size);
  line[size] = '\0';
  for (int st = 0; st < 2; st++) {
    rvg_parser p;
    rvg_sentence s;
    if (rvg_parse_init(&p, G, X, st) < 0) break;
    p.budget = 200000;
    if (rvg_sentence_split(&s, X, line) == 0) {
      int rc = rvg_parse_run(&p, &s);
      if (rc == RVG_OK) {
        const rvg_event **steps;
        int n = rvg_parse_steps(p.path, &steps);
        size_t words = 0;
        for (int i = 0; i < n; i++)
          if (steps[i]->kind == RVG_EV_FIRE && steps[i]->word >= 0)
            words += strlen(s.word[steps[i]->word]) + strlen(s.lk[steps[i]->word].stem);
        (void)words;
        if (n >= 0) free(steps);
      } else if (rc == RVG_UNKNOWN) {
        char sugg[3][64];
        rvg_lex_suggest(X, s.word[p.unknown], sugg, 3);
      }
    }
    rvg_sentence_free(&s);
    rvg_parse_free(&p);
  }
  free(line);
  return 0;
}
