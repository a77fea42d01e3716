/*
** fuzz_load.c -- libFuzzer target for the .syn and .lex loaders.
**
** The input is a grammar, optionally followed by a line "%%LEX" and a
** lexicon for it.  Whatever loads is then used to parse a few sentences
** with both strategies under a small step budget, so a file that loads
** can't crash the parser either.  Loaders must reject bad input with a
** message and never read out of bounds, leak or loop.
*/
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "parse.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  char err[512];
  rvg_syn_quiet = 1;
  char *buf = malloc(size + 1);
  if (!buf) return 0;
  memcpy(buf, data, size);
  buf[size] = '\0';
  char *sep = strstr(buf, "%%LEX");
  size_t slen = sep ? (size_t)(sep - buf) : size;
  rvg_grammar *g = rvg_syn_parse("fuzz.syn", buf, slen, err, sizeof err);
  if (g && sep) {
    const char *l = sep + 5;
    rvg_lexicon *x = rvg_lex_parse(g, "fuzz.lex", l, size - (size_t)(l - buf), err, sizeof err);
    if (x) {
      static const char *sent[] = { "the robot lifts the block .", "who does george love ?",
                                    "put part1 on [8,0,0] and pick it up", "a", "" };
      for (int st = 0; st < 2; st++) {
        rvg_parser p;
        if (rvg_parse_init(&p, g, x, st) < 0) break;
        p.budget = 20000;
        for (size_t i = 0; i < sizeof sent / sizeof sent[0]; i++) {
          rvg_sentence s;
          if (rvg_sentence_split(&s, x, sent[i]) == 0) {
            char out[2048];
            rvg_parse_run(&p, &s);
            rvg_parse_result(&p, &s, out, sizeof out);
          }
          rvg_sentence_free(&s);
        }
        rvg_parse_free(&p);
      }
      rvg_lex_free(x);
    }
  }
  rvg_syn_free(g);
  free(buf);
  return 0;
}
