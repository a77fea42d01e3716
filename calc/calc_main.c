/*
** calc_main.c: the calc command line (installed as rvg-calc), CALC by hand.
**
**   calc [OPTION]... ik X Y Z PITCH ROLL GRIP      counts relative to home
**   calc [OPTION]... fk J1 J2 J3 J4 J5 J6          pose of counts
**   calc [OPTION]... read                          the arm's registers and pose
**   calc [OPTION]... move X Y Z PITCH ROLL GRIP    one @STEP there
**   calc [OPTION]... close | reset | qdump | run   @CLOSE, @RESET, @QDUMP, @RUN
**   calc --help | --version
**
** Options (getopt_long): -p/--port PORT (default $TEACHMOVER_PORT),
** -s/--speed S (0..15, the planner's scale, default 14), -h/--help,
** -V/--version.  They may come before or after the command and its
** arguments; an argument that is a number ("-90", "-1e3") is never an
** option, and "--" ends them.  Messages name the program as it was
** invoked (the basename of argv[0]: "rvg-calc" once installed, since
** Debian has a calc of its own).
**
** Every answer is one line on stdout, so a script can read it: "ok J1..J6
** pose X Y Z PITCH ROLL GRIP", "rejected: REASON", "stopped J1..J6 pose
** ...", "lost: REASON".  Exit status: 0 done; 1 the job failed (the
** kinematics rejected the point, the move stopped short or was not
** confirmed, the position is lost, no arm answers), and then the reason is
** also on stderr after the program's name; 2 bad usage: an unknown command
** or option, a missing port, or an argument that is not a number in range
** (X..GRIP finite decimals, J1..J6 integers in -32768..32767, S an integer
** in 0..15), named on stderr.
*/
#include <ctype.h>
#include <float.h>
#include <stdarg.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "calc_core.h"
#include "rvg_cli.h"

#ifndef RVG_VERSION
#error "RVG_VERSION is not defined: build with calc/Makefile, which passes it"
#endif

static const char *prog = "calc";     /* the name we were invoked by */

typedef struct calc_cmd {
  const char *name;             /* the command word */
  int nargs;                    /* how many arguments it takes */
  const char *args;             /* what they are, for a message */
} calc_cmd;

static const calc_cmd commands[] = {
  { "ik", 6, "X Y Z PITCH ROLL GRIP" },
  { "fk", 6, "J1 J2 J3 J4 J5 J6" },
  { "read", 0, "" },
  { "move", 6, "X Y Z PITCH ROLL GRIP" },
  { "close", 0, "" },
  { "reset", 0, "" },
  { "qdump", 0, "" },
  { "run", 0, "" },
};

static const char synopsis[] =
  "usage: %1$s [--port PORT] read | close | reset | qdump | run\n"
  "       %1$s [--port PORT] [--speed S] move X Y Z PITCH ROLL GRIP\n"
  "       %1$s ik X Y Z PITCH ROLL GRIP\n"
  "       %1$s fk J1 J2 J3 J4 J5 J6\n"
  "       %1$s --help | --version\n";

static void help(void)
{
  printf(synopsis, prog);
  printf(
    "CALC, the thesis's program between the planner and the Microbot TeachMover:\n"
    "points to motor counts, one @STEP per move, range-checked before anything\n"
    "is sent, the registers read back after every move.\n"
    "\n"
    "Commands:\n"
    "  ik X Y Z PITCH ROLL GRIP   the register counts of a point (no arm needed)\n"
    "  fk J1 J2 J3 J4 J5 J6       the point of register counts (no arm needed)\n"
    "  read                       the arm's registers and their point\n"
    "  move X Y Z PITCH ROLL GRIP move there with one @STEP (inches, degrees)\n"
    "  close                      @CLOSE: close the gripper on the object\n"
    "  reset                      @RESET: the registers count from here (home)\n"
    "  qdump                      the program memory, as Appendix E prints it\n"
    "  run                        @RUN the stored program from step 0\n"
    "\n"
    "Options (before or after the command; a number is never an option):\n"
    "  -p, --port PORT   the serial port, a tmsim pty or its link\n"
    "                    (default $TEACHMOVER_PORT)\n"
    "  -s, --speed S     planner speed 0..15 for move (default 14; @STEP speed 16*S)\n"
    "  -h, --help        print this help and exit\n"
    "  -V, --version     print the version and exit\n"
    "\n"
    "Output: one line, \"ok J1..J6 pose X Y Z PITCH ROLL GRIP\", \"rejected: REASON\",\n"
    "\"stopped J1..J6 pose ...\" or \"lost: REASON\".\n"
    "\n"
    "Environment:\n"
    "  TEACHMOVER_PORT           the port when --port is not given\n"
    "  TEACHMOVER_TIMEOUT_SCALE  multiplies every motion timeout (0.001..1000)\n"
    "  TEACHMOVER_REPLY_MS       the wait for a reply without motion, in ms\n"
    "                            (1..60000, default 2000)\n"
    "\n"
    "Exit status: 0 done; 1 the job failed (rejected, stopped, lost, no arm\n"
    "answers: the reason also on stderr); 2 bad usage.\n");
}

/* Bad usage: PROG: MESSAGE and the --help hint (rvg_cli.h), exit status 2. */
static int usage_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static int usage_error(const char *fmt, ...)
{
  char msg[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  return rvg_cli_usage_error(prog, "%s", msg);
}

/* A bad argument: say which, exit status 2. */
static int bad_arg(const char *what, const char *arg, const char *want)
{
  fprintf(stderr, "%s: %s \"%.40s\" is not %s\n", prog, what, arg, want);
  return 2;
}

/* A failed job: the answer "TAG: REASON" on stdout, the reason on stderr; 1. */
static int job_failed(const char *tag, const char *reason)
{
  printf("%s: %s\n", tag, reason);
  fprintf(stderr, "%s: %s\n", prog, reason);
  return 1;
}

/* X Y Z PITCH ROLL GRIP: six finite numbers.  0, or the exit status 2. */
static int get_pose(char **argv, tm_pose *p)
{
  static const char *const names[6] = { "X", "Y", "Z", "PITCH", "ROLL", "GRIP" };
  double v[6];
  for (int i = 0; i < 6; i++)
    if (tm_parse_double(argv[i], -DBL_MAX, DBL_MAX, &v[i]) < 0)
      return bad_arg(names[i], argv[i], "a finite number");
  *p = (tm_pose){ v[0], v[1], v[2], v[3], v[4], v[5] };
  return 0;
}

/* J1..J6: six 16-bit register counts.  0, or the exit status 2. */
static int get_counts(char **argv, int32_t k[TM_NMOTORS])
{
  static const char *const names[6] = { "J1", "J2", "J3", "J4", "J5", "J6" };
  for (int i = 0; i < TM_NMOTORS; i++) {
    long v;
    if (tm_parse_long(argv[i], INT16_MIN, INT16_MAX, &v) < 0)
      return bad_arg(names[i], argv[i], "an integer in -32768..32767");
    k[i] = (int32_t)v;
  }
  return 0;
}

static void print_pose(const char *tag, const calc_result *r)
{
  printf("%s %d %d %d %d %d %d pose %.4f %.4f %.4f %.4f %.4f %.4f\n", tag,
         r->reg[0], r->reg[1], r->reg[2], r->reg[3], r->reg[4], r->reg[5],
         r->actual.x, r->actual.y, r->actual.z, r->actual.pitch, r->actual.roll,
         r->actual.grip);
}

static int report(const calc_result *r)
{
  switch (r->outcome) {
  case CALC_OK: print_pose("ok", r); return 0;
  case CALC_REJECTED: return job_failed("rejected", r->reason);
  case CALC_STOPPED:
    print_pose("stopped", r);
    fprintf(stderr, "%s: %s\n", prog, r->reason);
    return 1;
  case CALC_LOST: return job_failed("lost", r->reason);
  }
  return 1;
}

/* @RUN, waiting as long as the stored program takes: @QDUMP it first and
** add up the arm time of its moves from the current registers. */
static int run_program(calc *c, calc_result *r)
{
  static int16_t prog_mem[TM_PROG_STEPS][TM_PROG_WORDS];
  int32_t reg[TM_NMOTORS], pos[TM_NMOTORS], d[TM_NMOTORS];
  double ms = 0;
  int speed;
  tm_proto_result pr;
  tm_proto *p = calc_proto(c);
  if (!tm_proto_registers(p, reg) || tm_proto_qdump(p, prog_mem) < 0)
    return job_failed("lost", tm_proto_error(p));
  for (int s = 0; s < TM_PROG_STEPS && tm_proto_unpack(prog_mem[s], &speed, pos) == 0x01; s++) {
    for (int i = 0; i < TM_NMOTORS; i++) d[i] = pos[i] - reg[i];
    ms += tm_proto_step_timeout_ms(speed, d, 1.0) - TM_REPLY_MS;
    memcpy(reg, pos, sizeof reg);
  }
  tm_proto_run(p, 0, (int)(ms + TM_REPLY_MS), &pr);
  memset(r, 0, sizeof *r);
  if (pr.status == TM_PROTO_LOST) return job_failed("lost", pr.why);
  r->outcome = pr.status == TM_PROTO_OK ? CALC_OK : CALC_STOPPED;
  r->fault = pr.fault;
  r->moved = pr.moved;
  snprintf(r->reason, sizeof r->reason, "%s", pr.why);
  r->known = 1;
  memcpy(r->reg, pr.reg, sizeof r->reg);
  calc_fk(r->reg, &r->actual);
  return report(r);
}

/* A number ("-90", "-.5", "-1e3", "-inf"), never an option. */
static int is_number(const char *a)
{
  char *end;
  if (a[0] != '-') return 0;
  if (isdigit((unsigned char)a[1]) || a[1] == '.') return 1;
  (void)strtod(a, &end);
  return end != a && *end == '\0';
}

static const struct option options[] = {
  { "port", required_argument, NULL, 'p' },
  { "speed", required_argument, NULL, 's' },
  { "help", no_argument, NULL, 'h' },
  { "version", no_argument, NULL, 'V' },
  { NULL, 0, NULL, 0 }
};

/* The options, wherever they are, into PORT and SPEED; the command and its
** arguments into POS (NPOS of them).  -1 to go on, else the exit status. */
static int parse_args(int argc, char **argv, const char **port, int *speed,
                      char **pos, int *npos)
{
  int ended = 0, c;
  long v;
  opterr = 0;
  optind = 1;
  *npos = 0;
  while (optind < argc) {
    const char *a = argv[optind];
    if (!ended && strcmp(a, "--") == 0) { ended = 1; optind++; continue; }
    if (ended || a[0] != '-' || a[1] == '\0' || is_number(a)) {
      pos[(*npos)++] = argv[optind++];
      continue;
    }
    switch (c = getopt_long(argc, argv, "+:p:s:hV", options, NULL)) {
    case 'p': *port = optarg; break;
    case 's':
      if (tm_parse_long(optarg, 0, CALC_SPEED_MAX, &v) < 0)
        return bad_arg("--speed", optarg, "an integer in 0..15");
      *speed = (int)v;
      break;
    case 'h': help(); return fflush(stdout) == 0 ? 0 : 1;
    case 'V': printf("%s (RVG System) %s\n", prog, RVG_VERSION); return fflush(stdout) == 0 ? 0 : 1;
    case -1: pos[(*npos)++] = argv[optind++]; break;   /* not reached: "+" and a[0] == '-' */
    default: return rvg_cli_bad_option(prog, c, argv, options);
    }
  }
  return -1;
}

int main(int argc, char **argv)
{
  const char *port = getenv("TEACHMOVER_PORT");
  int speed = 14, rc, npos;
  char err[TM_LINK_ERRLEN];
  calc_result r;
  calc *c;
  char **pos = calloc((size_t)(argc > 0 ? argc : 1), sizeof *pos);

  prog = rvg_cli_progname(argc > 0 ? argv[0] : NULL, "calc");
  if (pos == NULL) { fprintf(stderr, "%s: out of memory\n", prog); return 1; }
  if ((rc = parse_args(argc, argv, &port, &speed, pos, &npos)) >= 0) { free(pos); return rc; }
  if (npos == 0) { free(pos); return usage_error("no command (ik, fk, read, move, close, reset, qdump or run)"); }

  const char *cmd = pos[0];
  char **args = pos + 1;
  int nargs = npos - 1;
  const calc_cmd *k = NULL;
  for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
    if (strcmp(cmd, commands[i].name) == 0) k = &commands[i];
  if (k == NULL) {
    rc = usage_error("unknown command '%.40s' (ik, fk, read, move, close, reset, qdump or run)", cmd);
    free(pos);
    return rc;
  }
  if (nargs != k->nargs) {
    rc = k->nargs ? usage_error("%s takes 6 arguments, %s; %d given", cmd, k->args, nargs)
                  : usage_error("%s takes no arguments; %d given", cmd, nargs);
    free(pos);
    return rc;
  }

  if (strcmp(cmd, "ik") == 0) {
    tm_pose p;
    int32_t kk[TM_NMOTORS];
    const char *why;
    if ((rc = get_pose(args, &p)) == 0) {
      if (calc_ik(&p, kk, &why) < 0) rc = job_failed("rejected", why);
      else printf("%d %d %d %d %d %d\n", kk[0], kk[1], kk[2], kk[3], kk[4], kk[5]);
    }
    free(pos);
    return rc;
  }
  if (strcmp(cmd, "fk") == 0) {
    int32_t kk[TM_NMOTORS];
    tm_pose p;
    if ((rc = get_counts(args, kk)) == 0) {
      calc_fk(kk, &p);
      printf("%.4f %.4f %.4f %.4f %.4f %.4f\n", p.x, p.y, p.z, p.pitch, p.roll, p.grip);
    }
    free(pos);
    return rc;
  }
  if (port == NULL || *port == '\0') {
    free(pos);
    fprintf(stderr, "%s: no port: give --port PORT or set TEACHMOVER_PORT\n", prog);
    return 2;
  }
  tm_pose to;
  if (strcmp(cmd, "move") == 0) {            /* range check before connecting */
    const char *why;
    if ((rc = get_pose(args, &to)) == 0 && (why = calc_check(&to)) != NULL)
      rc = job_failed("rejected", why);
    if (rc != 0) { free(pos); return rc; }
  }
  free(pos);
  if ((c = calc_connect(port, err, sizeof err)) == NULL) return job_failed("lost", err);
  if (strcmp(cmd, "read") == 0) {
    rc = calc_read(c, &r) < 0 ? job_failed("lost", r.reason) : report(&r);
  } else if (strcmp(cmd, "reset") == 0) {
    rc = calc_reset(c, &r) < 0 ? job_failed("lost", r.reason) : report(&r);
  } else if (strcmp(cmd, "qdump") == 0) {
    static int16_t prog_mem[TM_PROG_STEPS][TM_PROG_WORDS];
    int n = tm_proto_qdump(calc_proto(c), prog_mem);
    for (int s = 0; s < n; s++)
      printf("%d,%d,%d,%d,%d,%d,%d,%d\n", s, prog_mem[s][0], prog_mem[s][1], prog_mem[s][2],
             prog_mem[s][3], prog_mem[s][4], prog_mem[s][5], prog_mem[s][6]);
    rc = n < 0 ? job_failed("lost", tm_proto_error(calc_proto(c))) : 0;
  } else if (strcmp(cmd, "run") == 0) {
    rc = run_program(c, &r);
  } else if (strcmp(cmd, "close") == 0) {
    calc_close_grip(c, &r);
    rc = report(&r);
  } else {
    calc_move(c, &to, speed, &r);
    rc = report(&r);
  }
  calc_disconnect(c);
  return rc;
}
