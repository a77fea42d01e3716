/*
** fuzz_seam.c -- libFuzzer target for the C-to-Prolog boundary: any line, as rvg hands it over.
**
** Each input is one line.  It is split and parsed with the robot grammar
** as rvg does, its result built into the input term by plan.c and given
** to Pragma (prolog/pragma.pl) in the embedded SWI-Prolog: accepted
** parses are interpreted, rehearsed and performed offline, unknown words
** get suggestions, failures a message.  The world is reset before each
** input, questions back get no answer, Pragma's output goes to an
** unlinked temporary file truncated after each input, and the process
** works in a private temporary directory (a "save the moves" lands there).  Nothing any input
** holds may crash this path, make it report an internal error, or be
** taken as code: a line that reaches pragma_line/2 and comes back with an
** error status from the seam itself aborts the run.
*/
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <limits.h>
#include "parse.h"
#include "plan.h"
#include "shell.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv);

static rvg_grammar *G;
static rvg_lexicon *X;
static rvg_parser P;

/* plan.c asks the shell whether Ctrl-C was pressed: never, here. */
int rvg_shell_interrupted(void) { return 0; }

static int no_answer(void *ctx, const char *prompt, char **line)
{
  (void)ctx; (void)prompt; (void)line;
  return 0;
}

/* TREE/REL, TREE the source tree this binary was built in (rvg-c/..):
** found from the executable, not the working directory, which is a
** private one after start-up, and which libFuzzer's merge passes on to
** the processes it starts. */
static const char *tree_path(const char *rel, char *buf, size_t size)
{
  char exe[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) abort();
  exe[n] = '\0';
  char *slash = strrchr(exe, '/');
  if (slash) *slash = '\0';
  snprintf(buf, size, "%s/../%s", exe, rel);
  return buf;
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
  char err[1024], syn[PATH_MAX + 32], lex[PATH_MAX + 32], pl[PATH_MAX + 32];
  (void)argc;
  G = rvg_syn_load(tree_path("lexicon/robot.syn", syn, sizeof syn), err, sizeof err);
  X = G ? rvg_lex_load(G, tree_path("lexicon/robot.lex", lex, sizeof lex), err, sizeof err) : NULL;
  if (!X || rvg_parse_init(&P, G, X, RVG_QUEUE) < 0) { fprintf(stderr, "%s\n", err); abort(); }
  P.budget = 200000;
  char tmpl[] = "/tmp/fuzz_seam.XXXXXX";
  int fd = mkstemp(tmpl);
  if (fd < 0 || dup2(fd, 1) < 0) abort();
  unlink(tmpl);
  close(fd);
  /* "save the moves" writes MOVES.MIC where we are: somewhere private */
  static char prolog[PATH_MAX], dir[] = "/tmp/fuzz_seam_cwd.XXXXXX";
  if (!realpath(tree_path("prolog", pl, sizeof pl), prolog) || !mkdtemp(dir) || chdir(dir) < 0) abort();
  if (rvg_plan_open((*argv)[0], prolog, no_answer, NULL, err, sizeof err) < 0) {
    fprintf(stderr, "cannot start the planner: %s\n", err);
    abort();
  }
  rvg_plan_opts o = { 0, 1, 0, 0, NULL };
  if (rvg_plan_options(&o) < 0) abort();
  return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  char *line = malloc(size + 1);
  if (!line) return 0;
  memcpy(line, data, size);
  line[size] = '\0';
  for (char *c = line; *c; c++) if (*c == '\n' || *c == '\r') *c = ' ';   /* one line */
  rvg_sentence s;
  if (rvg_sentence_split(&s, X, line) == 0) {
    rvg_parse_run(&P, &s);
    if (rvg_plan_reset() < 0) abort();
    if (rvg_plan_line(line, &P, &s) == RVG_PLAN_ERROR) abort();
  }
  rvg_sentence_free(&s);
  free(line);
  fflush(stdout);
  if (ftruncate(1, 0) == 0) lseek(1, 0, SEEK_SET);
  return 0;
}
