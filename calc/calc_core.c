/*
** calc_core.c: CALC: planner points to @STEP moves, with range checking
** before anything is sent and recovery after anything goes wrong.
**
** A move is: check the target with the kinematics (a refusal sends
** nothing), take the registers (cached from the last exchange, else
** @READ), send target counts minus registers as one @STEP, and map the
** protocol's outcome onto the planner's four: ok, rejected, stopped (the
** registers were re-read, so the actual pose is known), lost (they could
** not be, or the controller restarted and reset them).  Once lost, the
** connection refuses motion until it is reconnected, because a planner
** that moves from a wrong position can drive the arm into the table.
*/
#include "calc_core.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct calc {
  tm_proto *p;                  /* the protocol session */
  int lost;                     /* position unknown since the last failure */
  tm_fault lost_fault;          /* the fault that lost it */
  char why_lost[TM_LINK_ERRLEN];/* what lost it */
};

int calc_speed_byte(int s)
{
  int b = 16 * (s < 0 ? 0 : s > CALC_SPEED_MAX ? CALC_SPEED_MAX : s);
  return b > TM_SPEED_MAX ? TM_SPEED_MAX : b;
}

const char *calc_check(const tm_pose *p)
{
  tm_status st = tm_ik_check(p);
  return st == TM_OK ? NULL : tm_status_str(st);
}

int calc_ik(const tm_pose *p, int32_t counts[TM_NMOTORS], const char **why)
{
  tm_steps s;
  tm_status st = tm_ik_solve(p, &s);
  if (st != TM_OK) {
    if (why) *why = tm_status_str(st);
    return -1;
  }
  for (int i = 0; i < TM_NMOTORS; i++) counts[i] = (int32_t)s.j[i];
  return 0;
}

void calc_fk(const int32_t counts[TM_NMOTORS], tm_pose *p)
{
  tm_steps s;
  for (int i = 0; i < TM_NMOTORS; i++) s.j[i] = counts[i];
  if (tm_fk_solve(&s, p) != TM_OK) memset(p, 0, sizeof *p);
}

/* The simplest point whose IK is these counts to within one half-step on
** every motor: FK rounded to 1, 2 or 3 decimals if one of those maps back
** to REG, else FK as it is.  So the registers of a planned point read back
** as that point (8, 0, 5, ...), not 8.0047, and the registers zeroed at
** home read back as (5, 0, 0, -90, 0, 0) although Appendix E's rounding
** puts home itself at J2 = +1.  One half-step is below the arm's
** resolution, and moves are computed from the registers, never from this. */
static void fk_snap(const int32_t reg[TM_NMOTORS], tm_pose *p)
{
  calc_fk(reg, p);
  for (double scale = 10; scale <= 1000; scale *= 10) {
    double *f[6], v[6];
    tm_pose q = *p;
    int32_t k[TM_NMOTORS];
    f[0] = &q.x; f[1] = &q.y; f[2] = &q.z; f[3] = &q.pitch; f[4] = &q.roll; f[5] = &q.grip;
    for (int i = 0; i < 6; i++) {
      v[i] = round(*f[i] * scale) / scale;
      *f[i] = v[i] == 0 ? 0.0 : v[i];
    }
    if (calc_ik(&q, k, NULL) == 0) {
      int close = 1;
      for (int i = 0; i < TM_NMOTORS; i++)
        if (k[i] - reg[i] > 1 || reg[i] - k[i] > 1) close = 0;
      if (close) {
        *p = q;
        return;
      }
    }
  }
}

static void set_reason(calc_result *r, calc_outcome o, const char *why)
{
  r->outcome = o;
  snprintf(r->reason, sizeof r->reason, "%s", why);
}

static void set_known(calc_result *r, const int32_t reg[TM_NMOTORS])
{
  r->known = 1;
  memcpy(r->reg, reg, sizeof r->reg);
  fk_snap(reg, &r->actual);
}

static void lose(calc *c, calc_result *r, tm_fault f, const char *why)
{
  c->lost = 1;
  c->lost_fault = f;
  snprintf(c->why_lost, sizeof c->why_lost, "%s", why);
  set_reason(r, CALC_LOST, why);
  r->fault = f;
  r->known = 0;
}

/* Motion refused because an earlier fault lost the position. */
static calc_outcome still_lost(calc *c, calc_result *r)
{
  snprintf(r->reason, sizeof r->reason,
           "position unknown since an earlier fault (%.180s); reconnect", c->why_lost);
  r->outcome = CALC_LOST;
  r->fault = c->lost_fault;
  return r->outcome;
}

calc *calc_connect(const char *port, char *err, size_t errlen)
{
  calc *c;
  tm_proto *p = tm_proto_open(port, err, errlen);
  if (p == NULL) return NULL;
  if (tm_proto_read(p, NULL, NULL) < 0) {
    snprintf(err, errlen, "%s: no TeachMover answers: %s", port, tm_proto_error(p));
    tm_proto_close(p);
    return NULL;
  }
  if ((c = calloc(1, sizeof *c)) == NULL) {
    snprintf(err, errlen, "out of memory");
    tm_proto_close(p);
    return NULL;
  }
  c->p = p;
  return c;
}

void calc_disconnect(calc *c)
{
  if (c == NULL) return;
  tm_proto_close(c->p);
  free(c);
}

int calc_is_lost(const calc *c) { return c->lost; }
tm_proto *calc_proto(calc *c) { return c->p; }

/* Map the protocol's result of a motion command onto CALC's outcomes.  A
** controller restart loses the position although the registers were read:
** they were reset, and no longer say where a real arm is. */
static calc_outcome finish(calc *c, const tm_proto_result *pr, calc_result *r)
{
  if (pr->status == TM_PROTO_LOST || pr->fault == TM_FAULT_RESTART) {
    lose(c, r, pr->fault, pr->why);
    return r->outcome;
  }
  set_known(r, pr->reg);
  r->moved = pr->moved;
  if (pr->status == TM_PROTO_OK) {
    r->outcome = CALC_OK;
  } else {
    set_reason(r, CALC_STOPPED, pr->why);
    r->fault = pr->fault;
  }
  return r->outcome;
}

calc_outcome calc_move(calc *c, const tm_pose *to, int s, calc_result *r)
{
  int32_t target[TM_NMOTORS], reg[TM_NMOTORS], d[TM_NMOTORS];
  const char *why = NULL;
  tm_proto_result pr;

  memset(r, 0, sizeof *r);
  if (calc_ik(to, target, &why) < 0) {
    set_reason(r, CALC_REJECTED, why);
    return r->outcome;
  }
  if (c->lost) return still_lost(c, r);
  if (!tm_proto_registers(c->p, reg) && tm_proto_read(c->p, reg, NULL) < 0) {
    lose(c, r, tm_proto_fault(c->p), tm_proto_error(c->p));
    return r->outcome;
  }
  for (int i = 0; i < TM_NMOTORS; i++) d[i] = target[i] - reg[i];
  tm_proto_step(c->p, calc_speed_byte(s), d, -1, &pr);
  return finish(c, &pr, r);
}

calc_outcome calc_close_grip(calc *c, calc_result *r)
{
  tm_proto_result pr;
  memset(r, 0, sizeof *r);
  if (c->lost) return still_lost(c, r);
  tm_proto_close_grip(c->p, &pr);
  return finish(c, &pr, r);
}

int calc_read(calc *c, calc_result *r)
{
  int32_t reg[TM_NMOTORS];
  memset(r, 0, sizeof *r);
  if (tm_proto_read(c->p, reg, NULL) < 0) {
    lose(c, r, tm_proto_fault(c->p), tm_proto_error(c->p));
    return -1;
  }
  r->outcome = CALC_OK;         /* known again, but motion waits for a reconnect */
  set_known(r, reg);
  return 0;
}

int calc_reset(calc *c, calc_result *r)
{
  int32_t zero[TM_NMOTORS] = { 0 };
  int code = tm_proto_reset(c->p);
  memset(r, 0, sizeof *r);
  if (code != 1) {
    lose(c, r, code < 0 ? tm_proto_fault(c->p) : code == 2 ? TM_FAULT_STOP_KEY : TM_FAULT_LIMIT,
         code < 0 ? tm_proto_error(c->p) : code == 2 ? "STOP key (@RESET aborted)"
                                                      : "joint limit (@RESET refused, reply 0)");
    return -1;
  }
  c->lost = 0;
  r->outcome = CALC_OK;
  set_known(r, zero);
  return 0;
}
