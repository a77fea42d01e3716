/*
** tmsim_arm.c: the simulated TeachMover controller (commands, motion, memory).
**
** This is the arm tmsim pretends to be, written as a state machine with no
** I/O so it can be tested without a pty or a clock.  Replies follow
** docs/teachmover.md §4 where the sources agree; where they are silent the
** choice is made here and documented in docs/calc.md: every command answers
** a status line ("1" done, "0" refused, "2" stopped), @READ and @QDUMP add
** their data lines after it, and a malformed or unknown command gets "0".
*/
#include "tmsim_arm.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tm_kin.h"

int tmsim_arm_kin_limit(const int32_t reg[TM_NMOTORS], char *why, size_t n)
{
  tm_steps s;
  tm_pose p;
  tm_status st;
  for (int i = 0; i < TM_NMOTORS; i++) s.j[i] = reg[i];
  if (tm_fk_solve(&s, &p) != TM_OK) {
    snprintf(why, n, "registers have no pose");
    return 1;
  }
  /* Forward kinematics of integer counts lands a hair off a boundary
  ** (a closed gripper at -0.0001 in): give each limit half a count. */
  if (p.grip < TM_GRIP_MIN && p.grip > TM_GRIP_MIN - 0.01) p.grip = TM_GRIP_MIN;
  if (p.grip > TM_GRIP_MAX && p.grip < TM_GRIP_MAX + 0.01) p.grip = TM_GRIP_MAX;
  st = tm_ik_check(&p);
  if (st == TM_OK) return 0;
  snprintf(why, n, "%s", tm_status_limit(st));
  return 1;
}

void tmsim_arm_init(tmsim_arm *a)
{
  memset(a, 0, sizeof *a);
  a->ch = '@';
  a->powered = 1;
  a->object_in = -1;
  a->grip_per_in = tm_default_consts()->c[5];
  a->limit = tmsim_arm_kin_limit;
}

/* ---- motion ---------------------------------------------------------- */

static long labs_(long x) { return x < 0 ? -x : x; }

/* Start a segment from the current registers by D at SPEED. */
static void begin_segment(tmsim_arm *a, tmsim_motion *m, const int32_t d[TM_NMOTORS],
                          int speed)
{
  m->n = 0;
  for (int i = 0; i < TM_NMOTORS; i++) {
    m->from[i] = a->reg[i];
    m->d[i] = d[i];
    if (labs_(d[i]) > m->n) m->n = labs_(d[i]);
  }
  m->k = 0;
  m->period_ms = tm_proto_halfstep_ms(speed);
}

/* Load program step S of a @RUN; 0 when the program ends there. */
static int load_run_step(tmsim_arm *a, tmsim_motion *m, int s)
{
  int32_t pos[TM_NMOTORS], d[TM_NMOTORS];
  int speed;
  if (s >= TM_PROG_STEPS || tm_proto_unpack(a->prog[s], &speed, pos) != 0x01)
    return 0;
  for (int i = 0; i < TM_NMOTORS; i++) d[i] = pos[i] - a->reg[i];
  m->run_step = s;
  begin_segment(a, m, d, speed);
  return 1;
}

static void finish(tmsim_motion *m, int result)
{
  m->active = 0;
  m->result = result;
}

/* Where motor I is at half-step K of the segment (rounded to nearest). */
static int32_t at(const tmsim_motion *m, int i, long k)
{
  long d = m->d[i], q = (2 * k * labs_(d) + m->n) / (2 * m->n);
  return m->from[i] + (int32_t)(d < 0 ? -q : q);
}

int tmsim_arm_advance(tmsim_arm *a, tmsim_motion *m, double dt_ms)
{
  char why[96];
  m->t_ms += dt_ms;
  while (m->active) {
    if (m->mark && m->k >= m->mark_k) {          /* injected: pause here, once */
      m->mark = 0;
      m->at_mark = 1;
      break;
    }
    if (m->cut && m->k >= m->cut_k) {            /* injected: a STOP or a limit */
      if (m->cut_result == 2) a->last_key = 7;
      else snprintf(m->why, sizeof m->why, "injected limit after %ld half-steps", m->k);
      finish(m, m->cut_result);
      break;
    }
    if (m->k == m->n) {                          /* segment complete */
      m->t_ms -= (double)m->n * m->period_ms;
      if (m->kind == TMSIM_MOVE_RUN && load_run_step(a, m, m->run_step + 1))
        continue;
      finish(m, 1);
      break;
    }
    if ((double)(m->k + 1) * m->period_ms > m->t_ms) break;
    int32_t next[TM_NMOTORS];
    for (int i = 0; i < TM_NMOTORS; i++) next[i] = at(m, i, m->k + 1);
    if (a->limit(next, why, sizeof why) && !a->limit(a->reg, why + 48, 48)) {
      snprintf(m->why, sizeof m->why, "%s", why);
      finish(m, 0);
      break;
    }
    memcpy(a->reg, next, sizeof next);
    m->k++;
  }
  return m->active;
}

double tmsim_arm_next_ms(const tmsim_motion *m)
{
  double t = (double)(m->k + 1) * m->period_ms - m->t_ms;
  return t < 0 ? 0 : t;
}

void tmsim_arm_stop(tmsim_arm *a, tmsim_motion *m)
{
  a->last_key = 7;
  if (m->active) finish(m, 2);
}

void tmsim_arm_cut(tmsim_motion *m, long k, int result)
{
  m->cut = 1;
  m->cut_k = k < 0 ? m->n / 2 : k > m->n ? m->n : k;
  m->cut_result = result;
}

void tmsim_arm_mark(tmsim_motion *m, long k)
{
  m->mark = 1;
  m->mark_k = k < 0 ? m->n / 2 : k > m->n ? m->n : k;
  m->at_mark = 0;
}

int tmsim_arm_motion_reply(const tmsim_motion *m, char *reply, size_t n)
{
  return snprintf(reply, n, "%d\r", m->result);
}

/* ---- commands -------------------------------------------------------- */

static int say(char *reply, size_t n, int code)
{
  snprintf(reply, n, "%d\r", code);
  return 0;
}

static int cmd_step(tmsim_arm *a, const long *v, int nv, char *reply, size_t n,
                    tmsim_motion *m)
{
  int32_t d[TM_NMOTORS];
  if (nv != 7 && nv != 8) return say(reply, n, 0);
  if (v[0] < 0 || v[0] > TM_SPEED_MAX) return say(reply, n, 0);
  for (int i = 0; i < TM_NMOTORS; i++) {
    if (v[1 + i] < -32768 || v[1 + i] > 32767) return say(reply, n, 0);
    d[i] = (int32_t)v[1 + i];
  }
  if (nv == 8) a->out_bits = (int)(v[7] & 0x1F);
  a->powered = 1;
  memset(m, 0, sizeof *m);
  m->kind = TMSIM_MOVE_STEP;
  begin_segment(a, m, d, (int)v[0]);
  m->active = 1;
  return 1;
}

static int cmd_close(tmsim_arm *a, char *reply, size_t n, tmsim_motion *m)
{
  long g = (long)a->reg[5] - a->reg[2];          /* opening, half-steps */
  long obj = a->object_in < 0 ? 0 : lround(a->object_in * a->grip_per_in);
  int32_t d[TM_NMOTORS] = { 0, 0, 0, 0, 0, 0 };
  if (obj > g + 2) obj = 0;                      /* wider than the opening: not between */
  if (g <= obj) return say(reply, n, 1);
  d[5] = (int32_t)(obj - g);
  a->powered = 1;
  memset(m, 0, sizeof *m);
  m->kind = TMSIM_MOVE_CLOSE;
  begin_segment(a, m, d, TMSIM_CLOSE_SPEED);
  m->active = 1;
  return 1;
}

static int cmd_run(tmsim_arm *a, const long *v, int nv, char *reply, size_t n,
                   tmsim_motion *m)
{
  if (nv > 1 || (nv == 1 && (v[0] < 0 || v[0] >= TM_PROG_STEPS))) return say(reply, n, 0);
  int start = nv == 1 ? (int)v[0] : 0;
  memset(m, 0, sizeof *m);
  m->kind = TMSIM_MOVE_RUN;
  if (!load_run_step(a, m, start)) return say(reply, n, 1);
  a->powered = 1;
  m->active = 1;
  return 1;
}

static int cmd_qwrite(tmsim_arm *a, const long *v, int nv, char *reply, size_t n)
{
  if (nv != 1 + TM_PROG_WORDS || v[0] < 0 || v[0] >= TM_PROG_STEPS)
    return say(reply, n, 0);
  for (int k = 0; k < TM_PROG_WORDS; k++)
    if (v[1 + k] < -32768 || v[1 + k] > 65535) return say(reply, n, 0);
  for (int k = 0; k < TM_PROG_WORDS; k++)
    a->prog[v[0]][k] = (int16_t)(uint16_t)(v[1 + k] & 0xFFFF);
  return say(reply, n, 1);
}

static int cmd_qdump(const tmsim_arm *a, char *reply, size_t n)
{
  size_t len = (size_t)snprintf(reply, n, "1\r");
  for (int s = 0; s < TM_PROG_STEPS && len < n; s++) {
    const int16_t *w = a->prog[s];
    len += (size_t)snprintf(reply + len, n - len, "%d,%d,%d,%d,%d,%d,%d,%d\r",
                            s, w[0], w[1], w[2], w[3], w[4], w[5], w[6]);
  }
  return 0;
}

int tmsim_arm_command(tmsim_arm *a, const char *line, char *reply, size_t n,
                      tmsim_motion *m)
{
  char word[16];
  long v[10];
  int nv, k = 0;
  const char *s = line;

  reply[0] = '\0';
  while (*s == ' ' || *s == '\n') s++;
  if (*s == '\0' || *s != a->ch) return 0;       /* not for this arm */
  s++;
  while (isalpha((unsigned char)*s) && k + 1 < (int)sizeof word)
    word[k++] = (char)toupper((unsigned char)*s++);
  word[k] = '\0';
  a->pendant = 0;

  if (strcmp(word, "ARM") == 0) {
    while (*s == ' ' || *s == ',') s++;
    if (!isgraph((unsigned char)*s)) return say(reply, n, 0);
    a->ch = *s;
    return say(reply, n, 1);
  }
  while (*s == ' ' || *s == ',') s++;            /* "@RESET, 0" is accepted */
  char args[128];
  snprintf(args, sizeof args, "%s", s);
  size_t al = strlen(args);
  while (al > 0 && (args[al - 1] == ',' || args[al - 1] == ' ')) args[--al] = '\0';
  nv = tm_proto_parse_ints(args, v, 10);
  if (nv < 0) return say(reply, n, 0);

  if (strcmp(word, "STEP") == 0) return cmd_step(a, v, nv, reply, n, m);
  if (strcmp(word, "READ") == 0) {
    snprintf(reply, n, "1\r%d,%d,%d,%d,%d,%d,%d\r", a->reg[0], a->reg[1], a->reg[2],
             a->reg[3], a->reg[4], a->reg[5], (a->last_key << 8) | (a->in_bits & 0xFF));
    return 0;
  }
  if (strcmp(word, "CLOSE") == 0) return cmd_close(a, reply, n, m);
  if (strcmp(word, "RESET") == 0) {
    memset(a->reg, 0, sizeof a->reg);
    a->powered = 0;
    return say(reply, n, 1);
  }
  if (strcmp(word, "SET") == 0) { a->pendant = 1; return say(reply, n, 1); }
  if (strcmp(word, "DELAY") == 0) return say(reply, n, 1);
  if (strcmp(word, "STOP") == 0) return say(reply, n, 1);
  if (strcmp(word, "QWRITE") == 0) return cmd_qwrite(a, v, nv, reply, n);
  if (strcmp(word, "QDUMP") == 0) return cmd_qdump(a, reply, n);
  if (strcmp(word, "RUN") == 0) return cmd_run(a, v, nv, reply, n, m);
  return say(reply, n, 0);
}
