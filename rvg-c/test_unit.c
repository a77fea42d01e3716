/*
** test_unit.c -- cmocka unit tests: vectors, loaders, parser, lexicon.
**
** The pure modules are tested here without Prolog: the thesis's own
** vector example (with its misprint corrected), vectors wider than a
** machine word, loader errors with file:line:column, both strategies on
** a small grammar, the robot grammar and lexicon from ../lexicon, and
** the closest-word suggestions.  Pragma is Prolog (prolog/pragma.pl) and
** is tested through rvg (tests/rvg/) and plunit (tests/prolog/).
*/
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>
#include "vec.h"
#include "syn.h"
#include "lex.h"
#include "parse.h"

/* ---------------------------------------------------------- vectors */

static void thesis_match(void **st)
{
  (void)st;
  rvg_word a[2], b[2];
  assert_int_equal(rvg_vec_from_digits(a, 1, "1222122011"), 0);
  assert_int_equal(rvg_vec_from_digits(b, 1, "1122122022"), 0);
  assert_true(rvg_vec_match(a, b, 1));
  assert_true(rvg_vec_match(b, a, 1));   /* match is symmetric */
  rvg_vec_from_digits(b, 1, "0122122022");
  assert_false(rvg_vec_match(a, b, 1));  /* 1 against 0 at position 0 */
}

static void thesis_change(void **st)
{
  (void)st;
  rvg_word s[2], c[2];
  char out[16];
  rvg_vec_from_digits(s, 1, "1222122011");
  rvg_vec_from_digits(c, 1, "0011022022");
  rvg_vec_change(s, c, 1);
  rvg_vec_to_digits(s, 1, 10, out);
  /* the thesis prints 0011022021: position 9 has 2 (keep) in the change
  ** vector and 1 in the state, so the result must keep the 1 */
  assert_string_equal(out, "0011022011");
  assert_string_not_equal(out, "0011022021");
}

static void wide_vectors(void **st)
{
  (void)st;
  int nf = 200, nw = rvg_vec_words(nf);
  assert_int_equal(nw, 4);
  rvg_word *a = calloc(2 * (size_t)nw, sizeof *a), *b = calloc(2 * (size_t)nw, sizeof *b);
  rvg_vec_set(a, nw, 150, '+');
  rvg_vec_set(a, nw, 3, '-');
  assert_int_equal(rvg_vec_get(a, nw, 150), '+');
  assert_int_equal(rvg_vec_get(a, nw, 3), '-');
  assert_int_equal(rvg_vec_get(a, nw, 64), '?');
  rvg_vec_set(b, nw, 150, '-');
  assert_false(rvg_vec_match(a, b, nw));
  rvg_vec_set(b, nw, 150, '?');
  rvg_vec_set(b, nw, 199, '+');
  assert_true(rvg_vec_match(a, b, nw));
  rvg_vec_change(a, b, nw);
  assert_int_equal(rvg_vec_get(a, nw, 199), '+');
  assert_int_equal(rvg_vec_get(a, nw, 150), '+');
  rvg_vec_set(b, nw, 150, '-');
  rvg_vec_change(a, b, nw);
  assert_int_equal(rvg_vec_get(a, nw, 150), '-');
  char names_buf[200][16];
  char *names[200];
  for (int i = 0; i < 200; i++) { snprintf(names_buf[i], 16, "F%d", i); names[i] = names_buf[i]; }
  char txt[256];
  rvg_vec_format(a, nw, nf, names, 0, txt, sizeof txt);
  assert_string_equal(txt, "-F3 -F150 +F199");
  free(a);
  free(b);
}

/* ---------------------------------------------------------- loaders */

static const char *mini_syn =
  "ordering_features S V O NP DET HEAD\n"
  "defaultcond -DET..HEAD\n"
  "boundaries B\n"
  "productions\n"
  "p NP    cond +NP change +DET..HEAD -NP action save B\n"
  "p DET   cond +DET..HEAD change -DET action lex\n"
  "p NOUN  cond ?DET +HEAD change -DET..HEAD action lex\n"
  "p VERB  cond +S -NP -DET..HEAD change -S +V +O +NP action lex\n"
  "p OBJ   cond +O -NP -HEAD change -O\n"
  "p CLOSE cond -S -O -NP change +S -V..HEAD +NP action lex\n"
  "initfinal CLOSE\n";

static const char *mini_lex =
  "macros_cat\n  #N NP NOUN\n"
  "entries\n"
  "e the cat NP DET\n"
  "e robot cat #N\n"
  "e block cat #N\n"
  "e lifts cat VERB\n"
  "e . cat OBJ CLOSE\n";

static void load_ok(void **st)
{
  (void)st;
  char err[256];
  rvg_grammar *g = rvg_syn_parse("mini.syn", mini_syn, strlen(mini_syn), err, sizeof err);
  assert_non_null(g);
  assert_int_equal(g->nfeat, 6);
  assert_int_equal(g->nprod, 6);
  assert_int_equal(g->nbound, 1);
  /* NOUN's cond: ?DET overrides the default -DET, HEAD + */
  assert_int_equal(rvg_vec_get(g->prod[2].cond, g->nw, 4), '?');
  assert_int_equal(rvg_vec_get(g->prod[2].cond, g->nw, 5), '+');
  /* initial state = CLOSE's change on all-? */
  assert_int_equal(rvg_vec_get(g->init, g->nw, 0), '+');
  assert_int_equal(rvg_vec_get(g->init, g->nw, 3), '+');
  rvg_lexicon *x = rvg_lex_parse(g, "mini.lex", mini_lex, strlen(mini_lex), err, sizeof err);
  assert_non_null(x);
  assert_int_equal(x->n, 5);
  assert_int_equal(x->e[1].nprod, 2);
  assert_false(x->extended);
  rvg_lex_free(x);
  rvg_syn_free(g);
}

static void expect_syn_error(const char *src, const char *want)
{
  char err[256];
  rvg_grammar *g = rvg_syn_parse("t.syn", src, strlen(src), err, sizeof err);
  assert_null(g);
  assert_string_equal(err, want);
}

static void syn_errors(void **st)
{
  (void)st;
  expect_syn_error("ordering_features A B\nproductions\np X cond +C change\ninitfinal X\n",
                   "t.syn:3:11: Expected ordering feature but found 'C'");
  expect_syn_error("features A\n", "t.syn:1:1: Expected ordering_features but found 'features'");
  expect_syn_error("ordering_features A\nproductions\np X cond +A change -A\n",
                   "t.syn:4:1: Expected p or initfinal but found end of file");
  expect_syn_error("ordering_features A\nproductions\np X cond +A change -A\ninitfinal Y\n",
                   "t.syn:4:11: Expected production name but found 'Y'");
  expect_syn_error("ordering_features A B\nproductions\np X cond +B..A change\ninitfinal X\n",
                   "t.syn:3:14: range ends at A, before where it starts");
  expect_syn_error("", "t.syn:1:1: Expected ordering_features but found end of file");
  /* a kept comment before a broken production is freed (fuzz_load found it) */
  expect_syn_error("% head\nordering_features A\nproductions\n% lead\np +\n",
                   "t.syn:5:3: Expected production name but found '+'");
}

static void lex_errors(void **st)
{
  (void)st;
  char err[256];
  rvg_grammar *g = rvg_syn_parse("mini.syn", mini_syn, strlen(mini_syn), err, sizeof err);
  const char *bad = "entries\ne the cat NP DET\ne fly cat WINGS\n";
  assert_null(rvg_lex_parse(g, "t.lex", bad, strlen(bad), err, sizeof err));
  assert_string_equal(err, "t.lex:3:11: Expected production name but found 'WINGS'");
  const char *bad2 = "entries\ne the cat #X\n";
  assert_null(rvg_lex_parse(g, "t.lex", bad2, strlen(bad2), err, sizeof err));
  assert_string_equal(err, "t.lex:2:12: Expected macro name but found 'X'");
  const char *bad3 = "e the cat NP\n";
  assert_null(rvg_lex_parse(g, "t.lex", bad3, strlen(bad3), err, sizeof err));
  assert_string_equal(err, "t.lex:1:1: Expected entries but found 'e'");
  rvg_syn_free(g);
}

/* ---------------------------------------------------------- parser */

static void parse_both(void **st)
{
  (void)st;
  char err[256], out[1024];
  rvg_grammar *g = rvg_syn_parse("mini.syn", mini_syn, strlen(mini_syn), err, sizeof err);
  rvg_lexicon *x = rvg_lex_parse(g, "mini.lex", mini_lex, strlen(mini_lex), err, sizeof err);
  for (int strat = 0; strat < 2; strat++) {
    rvg_parser p;
    rvg_sentence s;
    assert_int_equal(rvg_parse_init(&p, g, x, strat), 0);
    rvg_sentence_split(&s, x, "The robot lifts the block.");
    assert_int_equal(s.n, 6);
    assert_int_equal(rvg_parse_run(&p, &s), RVG_OK);
    rvg_parse_result(&p, &s, out, sizeof out);
    assert_string_equal(out, "parse succeeds: NP:DET:the NOUN:robot VERB:lifts NP:DET:the NOUN:block OBJ:CLOSE:.");
    rvg_sentence_free(&s);
    rvg_sentence_split(&s, x, "The robot lifts the.");
    assert_int_equal(rvg_parse_run(&p, &s), RVG_FAIL);
    rvg_sentence_free(&s);
    rvg_sentence_split(&s, x, "The robot drops the block.");
    assert_int_equal(rvg_parse_run(&p, &s), RVG_UNKNOWN);
    rvg_parse_result(&p, &s, out, sizeof out);
    assert_string_equal(out, "drops is not in lexicon");
    rvg_sentence_free(&s);
    rvg_parse_free(&p);
  }
  rvg_lex_free(x);
  rvg_syn_free(g);
}

/* Edge cases fuzzing found: an entry with no productions, long words. */
static void fuzz_regressions(void **st)
{
  (void)st;
  char err[256], out[512];
  rvg_grammar *g = rvg_syn_parse("mini.syn", mini_syn, strlen(mini_syn), err, sizeof err);
  const char *lx = "entries\ne x cat\ne the cat NP DET\n";
  rvg_lexicon *x = rvg_lex_parse(g, "t.lex", lx, strlen(lx), err, sizeof err);
  assert_non_null(x);
  for (int strat = 0; strat < 2; strat++) {
    rvg_parser p;
    rvg_sentence s;
    rvg_parse_init(&p, g, x, strat);
    rvg_sentence_split(&s, x, "x the x");
    assert_int_equal(rvg_parse_run(&p, &s), RVG_FAIL);
    rvg_parse_result(&p, &s, out, sizeof out);
    assert_string_equal(out, "Parse fails at: ");
    rvg_sentence_free(&s);
    rvg_parse_free(&p);
  }
  rvg_lookup lk;
  char longw[100];
  memset(longw, 'a', 70);
  strcpy(longw + 70, "ing");
  assert_int_equal(rvg_lex_lookup(x, longw, &lk), 0);
  rvg_lex_free(x);
  rvg_syn_free(g);
}

/* ------------------------------------------------- the robot language */

static rvg_grammar *RG;
static rvg_lexicon *RX;

static int robot_setup(void **st)
{
  (void)st;
  char err[512];
  RG = rvg_syn_load("../lexicon/robot.syn", err, sizeof err);
  if (!RG) { fprintf(stderr, "%s\n", err); return -1; }
  RX = rvg_lex_load(RG, "../lexicon/robot.lex", err, sizeof err);
  if (!RX) { fprintf(stderr, "%s\n", err); return -1; }
  return 0;
}

static int robot_teardown(void **st)
{
  (void)st;
  rvg_lex_free(RX);
  rvg_syn_free(RG);
  return 0;
}

static void morphology(void **st)
{
  (void)st;
  rvg_lookup lk;
  assert_true(rvg_lex_lookup(RX, "parts", &lk) > 0);
  assert_string_equal(lk.stem, "part");
  assert_string_equal(lk.suffix, "s");
  assert_true(rvg_lex_lookup(RX, "holding", &lk) > 0);
  assert_string_equal(lk.stem, "hold");
  assert_true(rvg_lex_lookup(RX, "stacked", &lk) > 0);
  assert_string_equal(lk.stem, "stack");
  assert_true(rvg_lex_lookup(RX, "gripping", &lk) > 0);
  assert_string_equal(lk.stem, "grip");
  assert_true(rvg_lex_lookup(RX, "part7", &lk) > 0);
  assert_int_equal(RX->e[lk.idx[0]].cls, RVG_CLASS_NAME);
  assert_true(rvg_lex_lookup(RX, "-3.5", &lk) > 0);
  assert_int_equal(RX->e[lk.idx[0]].cls, RVG_CLASS_NUMBER);
  /* no entry spells them and no morphology reaches one: only the `new`
  ** class (a word to define, or a name) takes them */
  assert_true(rvg_lex_lookup(RX, "redder", &lk) > 0);
  assert_int_equal(RX->e[lk.idx[0]].cls, RVG_CLASS_NEW);
  assert_true(rvg_lex_lookup(RX, "reds", &lk) > 0);       /* adjectives take no -s */
  assert_int_equal(RX->e[lk.idx[0]].cls, RVG_CLASS_NEW);
  assert_int_equal(rvg_lex_lookup(RX, "9lives", &lk), 0); /* not a word at all */
}

/* File names are one token, as typed (case kept): a '/' or an extension
** that is not a word; the sentence's own dots are not part of them. */
static void file_names(void **st)
{
  (void)st;
  struct { const char *line; int n; int at; const char *word; } c[] = {
    { "Draw the world in Cell.SVG", 6, 4, "Cell.SVG" },
    { "draw the world in cell.svg.", 6, 4, "cell.svg" },
    { "draw the world in /tmp/out/my-cell_2.svg", 6, 4, "/tmp/out/my-cell_2.svg" },
    { "draw the world in ../x.svg...", 8, 4, "../x.svg" },
    { "draw the world in pics/", 6, 4, "pics/" },
    { "put part1 on part3.then put part2 on part1", 11, 3, "part3" },
    { "move the arm to 3.5 0 0", 6, 4, "[3.5,0,0]" },
  };
  for (size_t i = 0; i < sizeof c / sizeof c[0]; i++) {
    rvg_sentence s;
    rvg_lookup lk;
    assert_int_equal(rvg_sentence_split(&s, RX, c[i].line), 0);
    assert_int_equal(s.n, c[i].n);
    assert_string_equal(s.word[c[i].at], c[i].word);
    if (i < 5) {
      assert_true(rvg_lex_lookup(RX, s.word[c[i].at], &lk) > 0);
      assert_int_equal(RX->e[lk.idx[0]].cls, RVG_CLASS_FILE);
    }
    rvg_sentence_free(&s);
  }
  rvg_lookup lk;
  assert_int_equal(rvg_lex_lookup(RX, "...", &lk), 0);   /* dots alone name no file */
}

static void coordinates(void **st)
{
  (void)st;
  const char *in[] = { "move the arm to [8,0,0]", "move the arm to (8, 0, 0)",
                       "move the arm to 8 0 0", "move the arm to 8, 0, 0." };
  for (int i = 0; i < 4; i++) {
    rvg_sentence s;
    rvg_sentence_split(&s, RX, in[i]);
    assert_int_equal(s.n, 6);
    assert_string_equal(s.word[4], "[8,0,0]");
    assert_string_equal(s.word[5], ".");
    rvg_sentence_free(&s);
  }
  rvg_sentence s;
  rvg_sentence_split(&s, RX, "Put part1 on top of part2!");
  assert_int_equal(s.n, 5);
  assert_string_equal(s.word[2], "on_top_of");
  rvg_sentence_free(&s);
}

static void suggestions(void **st)
{
  (void)st;
  char out[3][64];
  int n = rvg_lex_suggest(RX, "pik", out, 3);
  assert_true(n >= 1);
  assert_string_equal(out[0], "pick");
  n = rvg_lex_suggest(RX, "gren", out, 3);
  assert_true(n >= 1);
  assert_string_equal(out[0], "green");
  assert_int_equal(rvg_lex_suggest(RX, "xyzzyq", out, 3), 0);
  assert_int_equal(rvg_lex_suggest(RX, "(", out, 3), 0);
  char longw[300];
  memset(longw, 'a', sizeof longw - 1);
  longw[sizeof longw - 1] = '\0';
  assert_int_equal(rvg_lex_suggest(RX, longw, out, 3), 0);   /* no overflow */
}

static void semantics_reject(void **st)
{
  (void)st;
  for (int strat = 0; strat < 2; strat++) {
    rvg_parser p;
    rvg_sentence s;
    rvg_parse_init(&p, RG, RX, strat);
    rvg_sentence_split(&s, RX, "put the red green block on part3");
    assert_int_equal(rvg_parse_run(&p, &s), RVG_FAIL);
    rvg_sentence_free(&s);
    rvg_sentence_split(&s, RX, "move the red arm to 1 1 1");
    assert_int_equal(rvg_parse_run(&p, &s), RVG_FAIL);
    rvg_sentence_free(&s);
    rvg_sentence_split(&s, RX, "put the small red cube on the big blue block");
    assert_int_equal(rvg_parse_run(&p, &s), RVG_OK);
    rvg_sentence_free(&s);
    rvg_parse_free(&p);
  }
}


int main(void)
{
  const struct CMUnitTest core[] = {
    cmocka_unit_test(thesis_match),
    cmocka_unit_test(thesis_change),
    cmocka_unit_test(wide_vectors),
    cmocka_unit_test(load_ok),
    cmocka_unit_test(syn_errors),
    cmocka_unit_test(lex_errors),
    cmocka_unit_test(parse_both),
    cmocka_unit_test(fuzz_regressions),
  };
  const struct CMUnitTest robot[] = {
    cmocka_unit_test(morphology),
    cmocka_unit_test(coordinates),
    cmocka_unit_test(file_names),
    cmocka_unit_test(semantics_reject),
    cmocka_unit_test(suggestions),
  };
  int f = cmocka_run_group_tests_name("rvg core", core, NULL, NULL);
  f += cmocka_run_group_tests_name("rvg robot language", robot, robot_setup, robot_teardown);
  return f ? 1 : 0;
}
