/*
** bench.c -- parser throughput: words/second, ns/word, memory/sentence.
**
** usage: bench_rvg G.syn G.lex SENTENCES [G2.syn G2.lex SENTENCES2] [-t TOKENS]
** SENTENCES is a corpus.tsv/expected.tsv style file (first column, '#'
** and '%' lines skipped).  Each corpus is parsed repeatedly for about a
** second per strategy; the time covers tokenizing, lexicon lookup and
** parsing.  With -t the robot corpus's tokens are written one sentence
** per line, for the SWI-Prolog DCG that runs beside it.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "parse.h"

static double now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static int read_corpus(const char *path, char ***out)
{
  FILE *f = fopen(path, "r");
  if (!f) { perror(path); return -1; }
  char line[4096];
  int n = 0, cap = 0;
  char **v = NULL;
  while (fgets(line, sizeof line, f)) {
    if (line[0] == '#' || strchr(line, '%')) continue;
    char *tab = strchr(line, '\t');
    if (tab) *tab = '\0';
    line[strcspn(line, "\r\n")] = '\0';
    if (!line[0]) continue;
    if (n == cap) { cap = cap ? cap * 2 : 64; v = realloc(v, sizeof *v * (size_t)cap); }
    v[n++] = strdup(line);
  }
  fclose(f);
  *out = v;
  return n;
}

static int bench(const char *syn, const char *lex, const char *corpus, const char *label, const char *tokfile)
{
  char err[512];
  rvg_grammar *g = rvg_syn_load(syn, err, sizeof err);
  if (!g) { fprintf(stderr, "%s\n", err); return 1; }
  rvg_lexicon *x = rvg_lex_load(g, lex, err, sizeof err);
  if (!x) { fprintf(stderr, "%s\n", err); return 1; }
  char **sent;
  int n = read_corpus(corpus, &sent);
  if (n <= 0) return 1;
  if (tokfile) {
    FILE *t = fopen(tokfile, "w");
    for (int i = 0; t && i < n; i++) {
      rvg_sentence s;
      rvg_sentence_split(&s, x, sent[i]);
      for (int k = 0; k < s.n; k++) fprintf(t, "%s%s", k ? " " : "", s.word[k]);
      fprintf(t, "\n");
      rvg_sentence_free(&s);
    }
    if (t) fclose(t);
  }
  static const char *sname[] = { "backtrack", "queue" };
  for (int st = 0; st < 2; st++) {
    rvg_parser p;
    rvg_parse_init(&p, g, x, st);
    long words = 0, ok = 0, rounds = 0;
    size_t mem = 0, memmax = 0;
    double t0 = now(), t1;
    do {
      for (int i = 0; i < n; i++) {
        rvg_sentence s;
        rvg_sentence_split(&s, x, sent[i]);
        if (rvg_parse_run(&p, &s) == RVG_OK && rounds == 0) ok++;
        if (rounds == 0) { mem += p.mem; if (p.mem > memmax) memmax = p.mem; }
        words += s.n;
        rvg_sentence_free(&s);
      }
      rounds++;
      t1 = now();
    } while (t1 - t0 < 1.0);
    double secs = t1 - t0;
    printf("%-6s %-9s %3d sentences (%ld parse) %6.0f words/s %7.0f ns/word  parse memory %5zu B/sentence (max %zu)\n",
           label, sname[st], n, ok, (double)words / secs, secs * 1e9 / (double)words,
           mem / (size_t)n, memmax);
    rvg_parse_free(&p);
  }
  for (int i = 0; i < n; i++) free(sent[i]);
  free(sent);
  rvg_lex_free(x);
  rvg_syn_free(g);
  return 0;
}

int main(int argc, char **argv)
{
  const char *tok = NULL;
  int na = 0;
  const char *a[6];
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "-t") && i + 1 < argc) tok = argv[++i];
    else if (na < 6) a[na++] = argv[i];
  }
  if (na != 3 && na != 6) {
    fprintf(stderr, "usage: bench_rvg G.syn G.lex SENTENCES [G2.syn G2.lex SENTENCES2] [-t TOKENS]\n");
    return 2;
  }
  if (bench(a[0], a[1], a[2], "robot", tok)) return 1;
  /* the second grammar is the peer's when its data is there, else ours */
  if (na == 6 && bench(a[3], a[4], a[5], strstr(a[3], "peer-rvg") ? "peer" : "arm", NULL)) return 1;
  return 0;
}
