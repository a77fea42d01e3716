/*
** shell.h -- the rvg front ends: syntax-only filter, -c runner, shell.
*/
#ifndef rvg_shell_h
#define rvg_shell_h

typedef struct rvg_options {
  const char *argv0;                 /* for finding the data files */
  const char *grammar;               /* --grammar, or NULL for the robot's */
  const char *lexicon;               /* --lexicon */
  const char *planner;               /* --planner */
  const char *port;                  /* --port */
  int strategy;                      /* enum rvg_strategy */
  int syntax_only;                   /* --syntax-only */
  int edit;                          /* rvg edit */
  int trace;                         /* --trace */
  int goals;                         /* --goals */
  int quiet;                         /* --quiet */
  int reset;                         /* --reset */
  int answer;                        /* 'y', 'n' or 0 (ask when interactive) */
  int echo;                          /* --echo: print "> SENTENCE" first */
  int prolog;                        /* --prolog: "?- Goal" lines run */
  const char *world;                 /* --world: initialize(File) first */
  int web_port;                      /* --web PORT (0: a free one), or -1 */
  const char *web_address;           /* --web-address, or NULL (127.0.0.1) */
  char **cmds;                       /* -c sentences */
  int ncmds;                         /* how many */
} rvg_options;

/* --syntax-only: stdin lines to result lines; 0, or 1 on load errors. */
int rvg_shell_syntax(const rvg_options *o);
/* -c sentences or the interactive shell; 0, 1 if a sentence failed. */
int rvg_shell_run(const rvg_options *o);
/* rvg edit. */
int rvg_shell_edit(const rvg_options *o);
/* Whether Ctrl-C was pressed since the last call (and clear it). */
int rvg_shell_interrupted(void);
/* Find a data file (lexicon/robot.syn ...) relative to the binary. */
const char *rvg_shell_datafile(const char *argv0, const char *rel, char *buf, int size);

#endif
