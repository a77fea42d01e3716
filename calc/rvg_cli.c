/*
** rvg_cli.c: bad usage reported the same way by every RVG System program.
**
** getopt_long only says "an option was refused"; a user wants to know
** which and why.  This names the case: a missing argument, an argument
** given to a flag, an unknown short or long option, or a long prefix
** that fits several names (the names are listed).  See rvg_cli.h.
*/
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "rvg_cli.h"

const char *rvg_cli_progname(const char *argv0, const char *fallback)
{
  const char *slash;
  if (argv0 == NULL || *argv0 == '\0') return fallback;
  slash = strrchr(argv0, '/');
  return slash && slash[1] ? slash + 1 : slash ? fallback : argv0;
}

int rvg_cli_usage_error(const char *prog, const char *fmt, ...)
{
  va_list ap;
  fprintf(stderr, "%s: ", prog);
  va_start(ap, fmt);
  vfprintf(stderr, fmt, ap);
  va_end(ap);
  fprintf(stderr, "\nTry '%s --help' for more information.\n", prog);
  return RVG_EXIT_USAGE;
}

/* How many long names start with the N characters at NAME. */
static int prefix_matches(const struct option *longopts, const char *name, size_t n)
{
  int i, k = 0;
  for (i = 0; longopts[i].name; i++)
    k += strncmp(longopts[i].name, name, n) == 0;
  return k;
}

int rvg_cli_bad_option(const char *prog, int c, char *const *argv,
                       const struct option *longopts)
{
  const char *arg = argv[optind - 1];
  int is_long = strncmp(arg, "--", 2) == 0;
  int n = (int)strcspn(arg, "="), i, flag = 0;
  for (i = 0; longopts[i].name; i++)
    flag |= longopts[i].has_arg == no_argument && longopts[i].val == optopt;
  if (c == ':' && is_long)
    return rvg_cli_usage_error(prog, "option '%.*s' needs an argument", n, arg);
  if (c == ':')
    return rvg_cli_usage_error(prog, "option '-%c' needs an argument", optopt);
  if (optopt && flag && is_long)
    return rvg_cli_usage_error(prog, "option '%.*s' takes no argument", n, arg);
  /* A short option may sit in a cluster ("-xv"): optopt names it, and
  ** argv[optind - 1] may be an earlier word, so it is not looked at. */
  if (optopt)
    return rvg_cli_usage_error(prog, "unknown option '-%c'", optopt);
  if (is_long && prefix_matches(longopts, arg + 2, (size_t)n - 2) > 1) {
    fprintf(stderr, "%s: option '%.*s' is ambiguous:", prog, n, arg);
    for (i = 0; longopts[i].name; i++)
      if (strncmp(longopts[i].name, arg + 2, (size_t)n - 2) == 0)
        fprintf(stderr, " --%s", longopts[i].name);
    fprintf(stderr, "\nTry '%s --help' for more information.\n", prog);
    return RVG_EXIT_USAGE;
  }
  return rvg_cli_usage_error(prog, "unknown option '%.*s'", n, arg);
}
