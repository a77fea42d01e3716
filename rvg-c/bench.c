/*
** bench.c -- parser throughput: words/second, ns/word, memory/sentence.
**
** usage: bench_rvg G.syn G.lex SENTENCES [G2.syn G2.lex SENTENCES2]
**                  [-t TOKENS] [-r RVG]
** SENTENCES is a corpus.tsv/expected.tsv style file (first column, '#'
** and '%' lines skipped).  Each corpus is parsed repeatedly for about a
** second per strategy; the time covers tokenizing, lexicon lookup and
** parsing.  With -t the robot corpus's tokens are written one sentence
** per line, for the SWI-Prolog DCG that runs beside it.
**
** With -r, the whole process as well: the program RVG runs
** `--syntax-only` on the corpus repeated to 100,000 sentences, its
** output once into a pipe this program drains and once into a regular
** file, best of three runs each; words are counted as above (the tokens
** of each sentence, the supplied '.' included).  Its baseline is the
** in-process figure of the same strategy, just measured.  Then, for the
** first grammar, one line of at least 2,000 tokens, built from the
** corpus's sentences joined by "and", ", then" or ". " (a piece is kept
** only if the line still parses), is given to RVG the same way, as many
** times as make about the same number of words; its baseline is the
** short sentences' whole-process figure.  Each prints the goal (at most
** 60 ns a word; long sentences no slower per word than short ones) and
** whether it is met.
*/
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include "parse.h"

#define PROCESS_SENTENCES 100000     /* sentences per whole-process run */
#define LONG_TOKENS 2000             /* the long sentence's least length */
#define GOAL_NS 60.0                 /* issue 11: ns a word, whole process */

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

/* The file name the whole-process runs read, and the one they write. */
static const char *const proc_in = "bench-process.in";
static const char *const proc_out = "bench-process.out";

/* Run RVG --syntax-only on proc_in, its stdout a pipe drained here
** (to_file 0) or proc_out (1); the seconds it took, or -1 if it failed
** or did not print one line per sentence. */
static double run_process(const char *rvg, const char *syn, const char *lex,
                          const char *strategy, int to_file, long lines)
{
  int fd[2] = { -1, -1 };
  int in = open(proc_in, O_RDONLY);
  int out = to_file ? open(proc_out, O_WRONLY | O_CREAT | O_TRUNC, 0644) : -1;
  if (in < 0 || (to_file && out < 0) || (!to_file && pipe(fd) < 0)) {
    perror("bench_rvg: process run");
    if (in >= 0) close(in);
    if (out >= 0) close(out);
    return -1;
  }
  double t0 = now();
  pid_t pid = fork();
  if (pid == 0) {
    dup2(in, 0);
    dup2(to_file ? out : fd[1], 1);
    close(in);
    if (to_file) close(out); else { close(fd[0]); close(fd[1]); }
    execl(rvg, rvg, "--syntax-only", "--grammar", syn, "--lexicon", lex,
          "--strategy", strategy, (char *)NULL);
    perror(rvg);
    _exit(127);
  }
  close(in);
  if (to_file) close(out); else close(fd[1]);
  long nl = 0;
  if (!to_file) {                    /* drain the pipe, counting lines */
    static char buf[1 << 16];
    ssize_t got;
    while ((got = read(fd[0], buf, sizeof buf)) > 0)
      for (ssize_t i = 0; i < got; i++) nl += buf[i] == '\n';
    close(fd[0]);
  }
  int st = 0;
  if (pid < 0 || waitpid(pid, &st, 0) < 0) return -1;
  double t = now() - t0;
  if (to_file) {                     /* count the file's lines, untimed */
    FILE *f = fopen(proc_out, "r");
    int c;
    while (f && (c = getc(f)) != EOF) nl += c == '\n';
    if (f) fclose(f);
  }
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0 || nl != lines) {
    fprintf(stderr, "bench_rvg: %s --strategy %s printed %ld lines for %ld sentences (status %d)\n",
            rvg, strategy, nl, lines, st);
    return -1;
  }
  return t;
}

/* The best of three runs of run_process, in ns a word. */
static double process_ns(const char *rvg, const char *syn, const char *lex,
                         const char *strategy, int to_file, long lines, long words)
{
  double best = -1;
  for (int r = 0; r < 3; r++) {
    double t = run_process(rvg, syn, lex, strategy, to_file, lines);
    if (t < 0) return -1;
    if (best < 0 || t < best) best = t;
  }
  return best * 1e9 / (double)words;
}

/* Write lines copies of the sentences (in turn) to proc_in; the number of
** tokens they hold, or -1. */
static long write_input(const rvg_lexicon *x, char **sent, int n, long lines)
{
  FILE *f = fopen(proc_in, "w");
  if (!f) { perror(proc_in); return -1; }
  long *tok = calloc((size_t)n, sizeof *tok), words = 0;
  for (int i = 0; tok && i < n; i++) {
    rvg_sentence s;
    rvg_sentence_split(&s, x, sent[i]);
    tok[i] = s.n;
    rvg_sentence_free(&s);
  }
  for (long k = 0; tok && k < lines; k++) {
    fprintf(f, "%s\n", sent[k % n]);
    words += tok[k % n];
  }
  free(tok);
  if (fclose(f) != 0 || !tok) return -1;
  return words;
}

/* Does line parse (with strategy st)?  Its token count in *ntok. */
static int parses(rvg_parser *p, const rvg_lexicon *x, const char *line, int *ntok)
{
  rvg_sentence s;
  if (rvg_sentence_split(&s, x, line) < 0) return 0;
  int ok = rvg_parse_run(p, &s) == RVG_OK;
  *ntok = s.n;
  rvg_sentence_free(&s);
  return ok;
}

/* One line of at least LONG_TOKENS tokens that parses with both
** strategies, built from the corpus (malloc'd), or NULL; its tokens in
** *ntok. */
static char *long_line(const rvg_grammar *g, const rvg_lexicon *x, char **sent, int n, int *ntok)
{
  static const char *join[] = { " and ", ", then ", ". " };
  rvg_parser p, q;
  size_t cap = 1 << 16, len = 0;
  char *line = malloc(cap), *try = malloc(cap);
  int tokens = 0, tried = 0;
  if (!line || !try || rvg_parse_init(&p, g, x, RVG_BACKTRACK) < 0 ||
      rvg_parse_init(&q, g, x, RVG_QUEUE) < 0) { free(line); free(try); return NULL; }
  line[0] = '\0';
  for (int i = 0; tokens < LONG_TOKENS && tried < 4 * n; i = (i + 1) % n, tried++) {
    char piece[4096];
    snprintf(piece, sizeof piece, "%s", sent[i]);
    size_t k = strlen(piece);
    while (k && (piece[k - 1] == '.' || piece[k - 1] == '!' || piece[k - 1] == ' ')) piece[--k] = '\0';
    if (!k || strchr(piece, '?') || len + k + 16 >= cap) continue;
    for (int j = 0; j < (len ? 3 : 1); j++) {
      int t;
      snprintf(try, cap, "%s%s%s", line, len ? join[j] : "", piece);
      if (parses(&p, x, try, &t)) {
        len = strlen(try);
        memcpy(line, try, len + 1);
        tokens = t;
        break;
      }
    }
  }
  free(try);
  int ok = tokens >= LONG_TOKENS && parses(&q, x, line, ntok);
  rvg_parse_free(&p);
  rvg_parse_free(&q);
  if (!ok) { free(line); return NULL; }
  return line;
}

static const char *sname[] = { "backtrack", "queue" };

/* The whole-process lines for one grammar; inproc[] is the in-process
** ns/word of each strategy.  With longs, also the long-sentence line. */
static int process_bench(const char *rvg, const rvg_grammar *g, const rvg_lexicon *x,
                         const char *syn, const char *lex, char **sent, int n,
                         const char *label, const double inproc[2], int longs)
{
  long words = write_input(x, sent, n, PROCESS_SENTENCES);
  if (words <= 0) return 1;
  double shortns[2];
  for (int st = 0; st < 2; st++) {
    double pipe_ns = process_ns(rvg, syn, lex, sname[st], 0, PROCESS_SENTENCES, words);
    double file_ns = process_ns(rvg, syn, lex, sname[st], 1, PROCESS_SENTENCES, words);
    if (pipe_ns < 0 || file_ns < 0) return 1;
    double worst = pipe_ns > file_ns ? pipe_ns : file_ns;
    shortns[st] = worst;
    printf("%-6s %-9s process %d sentences %ld words: pipe %4.0f ns/word, file %4.0f ns/word"
           " | in-process %4.0f ns/word, ratio %.2fx | goal <= %.0f ns/word: %s\n",
           label, sname[st], PROCESS_SENTENCES, words, pipe_ns, file_ns, inproc[st],
           worst / inproc[st], GOAL_NS, worst <= GOAL_NS ? "met" : "NOT met");
    printf("goal | rvg whole process, %s grammar, %s, %d sentences | %.0f ns/word | in-process parse %.0f ns/word"
           " | %.2fx | <= %.0f ns/word | %s\n", label, sname[st], PROCESS_SENTENCES, worst, inproc[st],
           worst / inproc[st], GOAL_NS, worst <= GOAL_NS ? "met" : "NOT met");
  }
  if (!longs) return 0;
  int ntok = 0;
  char *line = long_line(g, x, sent, n, &ntok);
  if (!line) {
    printf("%-6s long      no line of %d tokens parses: not measured\n", label, LONG_TOKENS);
    return 0;
  }
  long lines = words / ntok + 1;
  char *one[1] = { line };
  long lw = write_input(x, one, 1, lines);
  for (int st = 0; st < 2 && lw > 0; st++) {
    double pipe_ns = process_ns(rvg, syn, lex, sname[st], 0, lines, lw);
    double file_ns = process_ns(rvg, syn, lex, sname[st], 1, lines, lw);
    if (pipe_ns < 0 || file_ns < 0) { lw = -1; break; }
    double worst = pipe_ns > file_ns ? pipe_ns : file_ns;
    printf("%-6s %-9s long    %ld sentences of %d tokens (parse): pipe %4.0f ns/word, file %4.0f ns/word"
           " | short sentences %4.0f ns/word, ratio %.2fx | goal <= 1x: %s\n",
           label, sname[st], lines, ntok, pipe_ns, file_ns, shortns[st], worst / shortns[st],
           worst <= shortns[st] ? "met" : "NOT met");
    printf("goal | rvg, %d-token sentences, %s grammar, %s | %.0f ns/word | short sentences %.0f ns/word"
           " | %.2fx | <= 1x | %s\n", ntok, label, sname[st], worst, shortns[st], worst / shortns[st],
           worst <= shortns[st] ? "met" : "NOT met");
  }
  free(line);
  return lw > 0 ? 0 : 1;
}

static int bench(const char *syn, const char *lex, const char *corpus, const char *label,
                 const char *tokfile, const char *rvg, int longs)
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
  double inproc[2];
  for (int st = 0; st < 2; st++) {
    rvg_parser p;
    rvg_parse_init(&p, g, x, st);
    long words = 0, ok = 0, rounds = 0;
    size_t mem = 0, memmax = 0;
    rvg_sentence s;                  /* one sentence's memory, reused */
    memset(&s, 0, sizeof s);         /* as rvg --syntax-only does */
    double t0 = now(), t1;
    do {
      for (int i = 0; i < n; i++) {
        rvg_sentence_resplit(&s, x, sent[i]);
        if (rvg_parse_run(&p, &s) == RVG_OK && rounds == 0) ok++;
        if (rounds == 0) { mem += p.mem; if (p.mem > memmax) memmax = p.mem; }
        words += s.n;
      }
      rounds++;
      t1 = now();
    } while (t1 - t0 < 1.0);
    rvg_sentence_free(&s);
    double secs = t1 - t0;
    printf("%-6s %-9s %3d sentences (%ld parse) %6.0f words/s %7.0f ns/word  parse memory %5zu B/sentence (max %zu)\n",
           label, sname[st], n, ok, (double)words / secs, secs * 1e9 / (double)words,
           mem / (size_t)n, memmax);
    inproc[st] = secs * 1e9 / (double)words;
    rvg_parse_free(&p);
  }
  int rc = rvg ? process_bench(rvg, g, x, syn, lex, sent, n, label, inproc, longs) : 0;
  for (int i = 0; i < n; i++) free(sent[i]);
  free(sent);
  rvg_lex_free(x);
  rvg_syn_free(g);
  return rc;
}

int main(int argc, char **argv)
{
  const char *tok = NULL, *rvg = NULL;
  int na = 0;
  const char *a[6];
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "-t") && i + 1 < argc) tok = argv[++i];
    else if (!strcmp(argv[i], "-r") && i + 1 < argc) rvg = argv[++i];
    else if (na < 6) a[na++] = argv[i];
  }
  if (na != 3 && na != 6) {
    fprintf(stderr, "usage: bench_rvg G.syn G.lex SENTENCES [G2.syn G2.lex SENTENCES2] [-t TOKENS] [-r RVG]\n");
    return 2;
  }
  int rc = bench(a[0], a[1], a[2], "robot", tok, rvg, 1);
  /* the second grammar is the peer's when its data is there, else ours */
  if (!rc && na == 6)
    rc = bench(a[3], a[4], a[5], strstr(a[3], "peer-rvg") ? "peer" : "arm", NULL, rvg, 0);
  if (rvg) { remove(proc_in); remove(proc_out); }
  return rc;
}
