/*
** calc_main.c: the calc command line, CALC by hand.
**
**   calc ik X Y Z PITCH ROLL GRIP        counts relative to home
**   calc fk J1 J2 J3 J4 J5 J6            pose of counts
**   calc [--port PORT] read              the arm's registers and pose
**   calc [--port PORT] [--speed S] move X Y Z PITCH ROLL GRIP
**   calc [--port PORT] close             @CLOSE on the object
**   calc [--port PORT] reset             @RESET: here is home now
**   calc [--port PORT] qdump             program memory, as Appendix E prints it
**   calc [--port PORT] run               @RUN the stored program from step 0
**
** PORT defaults to $TEACHMOVER_PORT; S (0..15, the planner's scale)
** defaults to 14.  Exit status: 0 done, 1 the arm or the kinematics said
** no (rejected, stopped, lost), 2 usage: an unknown command or option, or
** an argument that is not a number in range (X..GRIP finite decimals,
** J1..J6 integers in -32768..32767, S an integer in 0..15), named on
** stderr.  Every answer is one line, so a script can read it.
*/
#include <float.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "calc_core.h"

static int usage(void)
{
  fprintf(stderr,
          "usage: calc ik X Y Z PITCH ROLL GRIP\n"
          "       calc fk J1 J2 J3 J4 J5 J6\n"
          "       calc [--port PORT] read | close | reset | qdump | run\n"
          "       calc [--port PORT] [--speed 0..15] move X Y Z PITCH ROLL GRIP\n"
          "PORT defaults to $TEACHMOVER_PORT.\n");
  return 2;
}

/* A bad argument: say which, exit status 2. */
static int bad_arg(const char *what, const char *arg, const char *want)
{
  fprintf(stderr, "calc: %s \"%.40s\" is not %s\n", what, arg, want);
  return 2;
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
  case CALC_REJECTED: printf("rejected: %s\n", r->reason); return 1;
  case CALC_STOPPED:
    print_pose("stopped", r);
    fprintf(stderr, "calc: %s\n", r->reason);
    return 1;
  case CALC_LOST: printf("lost: %s\n", r->reason); return 1;
  }
  return 1;
}

/* @RUN, waiting as long as the stored program takes: @QDUMP it first and
** add up the arm time of its moves from the current registers. */
static int run_program(calc *c, calc_result *r)
{
  static int16_t prog[TM_PROG_STEPS][TM_PROG_WORDS];
  int32_t reg[TM_NMOTORS], pos[TM_NMOTORS], d[TM_NMOTORS];
  double ms = 0;
  int speed;
  tm_proto_result pr;
  tm_proto *p = calc_proto(c);
  if (!tm_proto_registers(p, reg) || tm_proto_qdump(p, prog) < 0) {
    printf("lost: %s\n", tm_proto_error(p));
    return 1;
  }
  for (int s = 0; s < TM_PROG_STEPS && tm_proto_unpack(prog[s], &speed, pos) == 0x01; s++) {
    for (int i = 0; i < TM_NMOTORS; i++) d[i] = pos[i] - reg[i];
    ms += tm_proto_step_timeout_ms(speed, d, 1.0) - TM_REPLY_MS;
    memcpy(reg, pos, sizeof reg);
  }
  tm_proto_run(p, 0, (int)(ms + TM_REPLY_MS), &pr);
  memset(r, 0, sizeof *r);
  if (pr.status == TM_PROTO_LOST) {
    printf("lost: %s\n", pr.why);
    return 1;
  }
  r->outcome = pr.status == TM_PROTO_OK ? CALC_OK : CALC_STOPPED;
  r->fault = pr.fault;
  r->moved = pr.moved;
  snprintf(r->reason, sizeof r->reason, "%s", pr.why);
  r->known = 1;
  memcpy(r->reg, pr.reg, sizeof r->reg);
  calc_fk(r->reg, &r->actual);
  return report(r);
}

int main(int argc, char **argv)
{
  const char *port = getenv("TEACHMOVER_PORT");
  int speed = 14, i = 1, rc;
  char err[TM_LINK_ERRLEN];
  calc_result r;
  calc *c;

  for (; i < argc && strncmp(argv[i], "--", 2) == 0; i += 2) {
    long v;
    if (i + 1 >= argc) return usage();
    if (strcmp(argv[i], "--port") == 0) port = argv[i + 1];
    else if (strcmp(argv[i], "--speed") != 0) return usage();
    else if (tm_parse_long(argv[i + 1], 0, CALC_SPEED_MAX, &v) < 0)
      return bad_arg("--speed", argv[i + 1], "an integer in 0..15");
    else speed = (int)v;
  }
  if (i >= argc) return usage();
  const char *cmd = argv[i++];
  int nargs = argc - i;

  if (strcmp(cmd, "ik") == 0) {
    tm_pose p;
    int32_t k[TM_NMOTORS];
    const char *why;
    if (nargs != 6) return usage();
    if ((rc = get_pose(argv + i, &p)) != 0) return rc;
    if (calc_ik(&p, k, &why) < 0) { printf("rejected: %s\n", why); return 1; }
    printf("%d %d %d %d %d %d\n", k[0], k[1], k[2], k[3], k[4], k[5]);
    return 0;
  }
  if (strcmp(cmd, "fk") == 0) {
    int32_t k[TM_NMOTORS];
    tm_pose p;
    if (nargs != 6) return usage();
    if ((rc = get_counts(argv + i, k)) != 0) return rc;
    calc_fk(k, &p);
    printf("%.4f %.4f %.4f %.4f %.4f %.4f\n", p.x, p.y, p.z, p.pitch, p.roll, p.grip);
    return 0;
  }
  if (strcmp(cmd, "read") && strcmp(cmd, "move") && strcmp(cmd, "reset") &&
      strcmp(cmd, "close") && strcmp(cmd, "qdump") && strcmp(cmd, "run"))
    return usage();
  if (strcmp(cmd, "move") == 0 ? nargs != 6 : nargs != 0) return usage();
  if (port == NULL || *port == '\0') {
    fprintf(stderr, "calc: no port: give --port PORT or set TEACHMOVER_PORT\n");
    return 2;
  }
  if (strcmp(cmd, "move") == 0) {            /* range check before connecting */
    tm_pose p;
    const char *why;
    if ((rc = get_pose(argv + i, &p)) != 0) return rc;
    if ((why = calc_check(&p)) != NULL) { printf("rejected: %s\n", why); return 1; }
  }
  if ((c = calc_connect(port, err, sizeof err)) == NULL) {
    printf("lost: %s\n", err);
    return 1;
  }
  if (strcmp(cmd, "read") == 0) {
    rc = calc_read(c, &r) < 0 ? (printf("lost: %s\n", r.reason), 1) : report(&r);
  } else if (strcmp(cmd, "reset") == 0) {
    rc = calc_reset(c, &r) < 0 ? (printf("lost: %s\n", r.reason), 1) : report(&r);
  } else if (strcmp(cmd, "qdump") == 0) {
    static int16_t prog[TM_PROG_STEPS][TM_PROG_WORDS];
    int n = tm_proto_qdump(calc_proto(c), prog);
    if (n < 0) printf("lost: %s\n", tm_proto_error(calc_proto(c)));
    for (int s = 0; s < n; s++)
      printf("%d,%d,%d,%d,%d,%d,%d,%d\n", s, prog[s][0], prog[s][1], prog[s][2],
             prog[s][3], prog[s][4], prog[s][5], prog[s][6]);
    rc = n < 0;
  } else if (strcmp(cmd, "run") == 0) {
    rc = run_program(c, &r);
  } else if (strcmp(cmd, "close") == 0) {
    calc_close_grip(c, &r);
    rc = report(&r);
  } else {
    tm_pose p;
    get_pose(argv + i, &p);
    calc_move(c, &p, speed, &r);
    rc = report(&r);
  }
  calc_disconnect(c);
  return rc;
}
