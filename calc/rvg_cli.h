/*
** rvg_cli.h: the command-line conventions every RVG System program shares.
**
** rvg, micc, CALC (rvg-calc) and tmsim parse their options with
** getopt_long and report bad usage the same way: one line on stderr
** naming the program and what is wrong, then "Try 'PROG --help' for more
** information.", and exit status 2.  The wording of each case (unknown,
** ambiguous prefix, missing argument, argument to a flag) lives here once.
*/
#ifndef RVG_CLI_H
#define RVG_CLI_H

#include <getopt.h>

/* Exit statuses of every program: done, a failed job, bad usage. */
#define RVG_EXIT_OK    0
#define RVG_EXIT_FAIL  1
#define RVG_EXIT_USAGE 2

/* The name a program was run by: the last part of argv[0] ("rvg-calc"
** when installed, "calc" in the tree), or FALLBACK when there is none. */
const char *rvg_cli_progname(const char *argv0, const char *fallback);

/* Print "PROG: MESSAGE" and the --help hint on stderr; RVG_EXIT_USAGE. */
int rvg_cli_usage_error(const char *prog, const char *fmt, ...)
  __attribute__((format(printf, 2, 3)));

/* Say what was wrong with the option getopt_long just refused (it returned
** C, '?' or ':'; run it with a leading ':' in its short options so that a
** missing argument is told apart); RVG_EXIT_USAGE. */
int rvg_cli_bad_option(const char *prog, int c, char *const *argv,
                       const struct option *longopts);

#endif
