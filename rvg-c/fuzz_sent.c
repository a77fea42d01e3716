/*
** fuzz_sent.c -- libFuzzer target for sentences: tokenizer, parser, Pragma.
**
** The robot grammar and lexicon are loaded once; each input is one
** sentence, split, parsed with both strategies, and when it parses its
** clauses are interpreted against a fixed world snapshot.  Nothing a
** user can type may crash this path.
*/
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "pragma.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static rvg_grammar *G;
static rvg_lexicon *X;
static rvg_world W;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  char err[512];
  if (!G) {
    G = rvg_syn_load("../lexicon/robot.syn", err, sizeof err);
    X = G ? rvg_lex_load(G, "../lexicon/robot.lex", err, sizeof err) : NULL;
    if (!X) { fprintf(stderr, "%s\n", err); abort(); }
    rvg_world_read(&W,
      "obj part1 5 5 0 -90 0 1 1 1 1 colour=red shape=cube size=small\n"
      "obj part2 5 -5 1 -90 0 1.5 1.5 1.5 1.5 colour=green shape=cube size=medium\n"
      "obj part3 5 -5 0 -90 0 2 4 2 1 colour=blue shape=block size=large\n"
      "arm 5 0 0 -90 0 0\nholding part1\n");
  }
  char *line = malloc(size + 1);
  if (!line) return 0;
  memcpy(line, data, size);
  line[size] = '\0';
  static rvg_clause cl[8];
  for (int st = 0; st < 2; st++) {
    rvg_parser p;
    rvg_sentence s;
    if (rvg_parse_init(&p, G, X, st) < 0) break;
    p.budget = 200000;
    if (rvg_sentence_split(&s, X, line) == 0 && rvg_parse_run(&p, &s) == RVG_OK) {
      int n = rvg_pragma_clauses(&p, &s, cl, 8);
      rvg_pragma d;
      memset(&d, 0, sizeof d);
      strcpy(d.it, "part2");
      for (int i = 0; i < n; i++) {
        rvg_interp r;
        rvg_pragma_interpret(&d, &cl[i], &W, &r);
        rvg_pragma_done(&d, &r);
      }
    }
    rvg_sentence_free(&s);
    rvg_parse_free(&p);
  }
  free(line);
  return 0;
}
