/*
** micc_opc.c: read a TeachMover opcode file back into steps (micc_opc.h).
**
** Strict, because a replay of a misread file would show the user a
** program that is not theirs: exactly eight integers per line, the step
** numbers 0, 1, 2, ... in order, words within signed 16 bits, at most
** TM_MEM_STEPS lines; blank lines only at the end.  The pose of a step is
** the forward kinematics of its counts, so a step replays where the arm
** would really go; OPEN and GRIP are told from MOVE by the counts: only
** the gripper's motor changed (it is coupled to the elbow's, whose count
** is then the same too).  A pose the limit check refuses only by a
** count's rounding (see snap) is taken at the hundredth.
*/
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "micc_opc.h"

/* The pose to the hundredth, as MIC writes it: counts rounded to whole
** half-steps put a pose written at a limit (OPEN's 3.00 in) a hair past
** it (3.0008 in); the rounded pose is checked again before a step is
** called rejected. */
static tm_pose snap(const tm_pose *p)
{
  tm_pose q;
  q.x = round(p->x * 100) / 100;
  q.y = round(p->y * 100) / 100;
  q.z = round(p->z * 100) / 100;
  q.pitch = round(p->pitch * 100) / 100;
  q.roll = round(p->roll * 100) / 100;
  q.grip = round(p->grip * 100) / 100;
  return q;
}

/* Read one integer at s[*i..e); 0 and *v, or -1. */
static int read_int(const char *s, size_t *i, size_t e, long *v)
{
  size_t k = *i;
  long x = 0;
  int neg = 0, digits = 0;
  if (k < e && (s[k] == '-' || s[k] == '+'))
    neg = s[k++] == '-';
  while (k < e && isdigit((unsigned char)s[k])) {
    if (x > 1000000)
      return -1;
    x = x * 10 + (s[k++] - '0');
    digits++;
  }
  if (digits == 0)
    return -1;
  *v = neg ? -x : x;
  *i = k;
  return 0;
}

int micc_opc_read(const char *src, size_t len, micc_code *code, micc_diags *diags)
{
  size_t pos = 0;
  int line = 0, errors = 0, ended = 0, end_line = 0;
  tm_steps prev = { { 0 } };
  while (pos < len && !micc_diag_full(diags)) {
    const char *nl = memchr(src + pos, '\n', len - pos);
    size_t e = nl ? (size_t)(nl - src) : len, i = pos, f;
    long v[1 + TM_STEP_WORDS];
    int w[TM_STEP_WORDS], used = 0, bad = 0, speed;
    tm_steps j;
    micc_step *st;
    line++;
    if (e > pos && src[e - 1] == '\r')
      e--;
    if (e == pos) {                                 /* blank: only at the end */
      if (end_line == 0)
        end_line = line;
      pos = nl ? (size_t)(nl - src) + 1 : len;
      continue;
    }
    if (end_line != 0) {
      micc_diag_add(diags, MICC_SYNTAX, end_line, 1, "blank line inside the opcode file");
      errors++;
      end_line = 0;
    }
    for (f = 0; f < 1 + TM_STEP_WORDS && !bad; f++) {
      if (f > 0) {
        if (i >= e || src[i] != ',') bad = 1; else i++;
      }
      if (!bad && read_int(src, &i, e, &v[f]) != 0)
        bad = 1;
    }
    if (bad || i != e) {
      micc_diag_add(diags, MICC_SYNTAX, line, (int)(i - pos) + 1,
                    "not an opcode line: want N,W0,...,W6 (eight integers)");
      errors++;
      pos = nl ? (size_t)(nl - src) + 1 : len;
      continue;
    }
    pos = nl ? (size_t)(nl - src) + 1 : len;
    if (v[0] != line - 1) {
      micc_diag_add(diags, MICC_SYNTAX, line, 1, "step number %ld where %d was due", v[0], line - 1);
      errors++;
      continue;
    }
    if (line > TM_MEM_STEPS) {
      micc_diag_add(diags, MICC_PROGRAM, line, 1, "more than %d steps (0-%d)",
                    TM_MEM_STEPS, TM_MEM_STEPS - 1);
      errors++;
      break;
    }
    for (f = 0; f < TM_STEP_WORDS; f++) {
      if (v[f + 1] < -32768 || v[f + 1] > 32767) {
        micc_diag_add(diags, MICC_SYNTAX, line, 1, "word %zu (%ld) is outside -32768..32767", f, v[f + 1]);
        errors++;
        bad = 1;
        break;
      }
      w[f] = (int)v[f + 1];
      used |= w[f] != 0;
    }
    if (bad)
      continue;
    if (!used) {
      ended = ended ? ended : line;
      continue;
    }
    if (ended) {
      micc_diag_add(diags, MICC_PROGRAM, line, 1,
                    "step %ld after the end of the program (step %d is unused)", v[0], ended - 1);
      errors++;
      continue;
    }
    if (!tm_words_step(w, &j, &speed)) {
      micc_diag_add(diags, MICC_PROGRAM, line, 1,
                    "step %ld is not a move record (function byte %d)", v[0], w[0] & 0xff);
      errors++;
      continue;
    }
    if ((st = micc_code_add(code)) == NULL) {
      micc_diag_add(diags, MICC_PROGRAM, 0, 0, "out of memory");
      return errors + 1;
    }
    st->line = st->end_line = line;
    st->col = 1;
    st->speed = speed;
    st->placed = 1;
    st->j = j;
    memcpy(st->w, w, sizeof st->w);
    tm_fk_solve(&j, &st->pose);
    if ((st->st = tm_ik_check(&st->pose)) != TM_OK) {
      tm_pose q = snap(&st->pose);                  /* a count's rounding, not a limit */
      if (tm_ik_check(&q) == TM_OK) {
        st->pose = q;
        st->st = TM_OK;
      }
    }
    st->kind = MICC_S_MOVE;
    if (code->n > 1 && memcmp(prev.j, j.j, 5 * sizeof j.j[0]) == 0 && prev.j[5] != j.j[5])
      st->kind = fabs(st->pose.grip - 3.0) < 0.005 ? MICC_S_OPEN : MICC_S_GRIP;
    prev = j;
  }
  if (errors == 0 && code->n == 0) {
    micc_diag_add(diags, MICC_PROGRAM, 0, 0, "no program steps: every step is unused");
    errors++;
  }
  return errors;
}
