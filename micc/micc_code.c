/*
** micc_code.c: code generator, from MIC statements to TeachMover steps.
**
** Step addresses follow the thesis: the first step is 0, each MOVE, OPEN
** and GRIP takes one, SPEED and POINT take none.  OPEN and GRIP repeat
** the last position with a new gripper width (3.0 in for OPEN) and are
** stored as ordinary move records, exactly as Appendix E shows.  A step
** that fails its limit check still takes its address, so the listing's
** addresses stay those of the program the user wrote.
*/
#include <stdlib.h>
#include <string.h>

#include "micc_code.h"

#define OPEN_WIDTH 3.0     /* OPEN = gripper fully open, inches */

void micc_code_init(micc_code *c)
{
  memset(c, 0, sizeof *c);
}

void micc_code_free(micc_code *c)
{
  free(c->s);
  micc_code_init(c);
}

micc_step *micc_code_add(micc_code *c)
{
  if (c->n == c->cap) {
    size_t cap = c->cap ? c->cap * 2 : 128;
    micc_step *p = realloc(c->s, cap * sizeof *p);
    if (p == NULL) {
      c->nomem = 1;
      return NULL;
    }
    c->s = p;
    c->cap = cap;
  }
  memset(&c->s[c->n], 0, sizeof c->s[0]);
  return &c->s[c->n++];
}

static const char *kw_name(micc_skind k)
{
  switch (k) {
  case MICC_S_MOVE:  return "MOVE";
  case MICC_S_OPEN:  return "OPEN";
  case MICC_S_GRIP:  return "GRIP";
  case MICC_S_SPEED: return "SPEED";
  }
  return "?";
}

int micc_codegen(const micc_prog *prog, micc_code *code, micc_diags *diags)
{
  size_t i;
  int errors = 0, speed = MICC_SPEED_DEFAULT, have_pos = 0;
  tm_pose pos = tm_home;
  for (i = 0; i < prog->n && !micc_diag_full(diags); i++) {
    const micc_stmt *s = &prog->s[i];
    micc_step *st;
    if (s->kind == MICC_S_SPEED) {
      speed = (int)s->value;
      continue;
    }
    if (s->kind == MICC_S_MOVE) {
      pos = s->pose;
      have_pos = 1;
    } else if (!have_pos) {
      micc_diag_add(diags, MICC_PROGRAM, s->line, s->col,
                    "%s before the first MOVE: no position to hold", kw_name(s->kind));
      errors++;
    } else {
      pos.grip = s->kind == MICC_S_OPEN ? OPEN_WIDTH : s->value;
    }
    if ((st = micc_code_add(code)) == NULL)
      break;
    st->kind = s->kind;
    st->placed = have_pos;
    st->pose = pos;
    st->speed = speed;
    st->line = s->line;
    st->col = s->col;
    st->end_line = s->end_line;
    if (code->n == TM_MEM_STEPS + 1) {
      micc_diag_add(diags, MICC_PROGRAM, s->line, s->col,
                    "too many steps: step %d does not fit; the TeachMover holds %d "
                    "steps (0-%d)", TM_MEM_STEPS, TM_MEM_STEPS, TM_MEM_STEPS - 1);
      errors++;
    }
    if (!have_pos)
      continue;
    st->st = tm_ik_solve(&pos, &st->j);
    if (st->st != TM_OK) {
      micc_diag_add(diags, MICC_RANGE, s->line, s->col,
                    "step %zu, point (%.2f, %.2f, %.2f, %.2f, %.2f, %.2f) out of "
                    "range: %s", code->n - 1, pos.x, pos.y, pos.z, pos.pitch,
                    pos.roll, pos.grip, tm_status_limit(st->st));
      errors++;
      continue;
    }
    tm_step_words(&st->j, speed, st->w);
  }
  if (code->nomem) {
    micc_diag_add(diags, MICC_PROGRAM, 0, 0, "out of memory");
    errors++;
  }
  return errors;
}

void micc_code_opcodes(const micc_code *code, micc_buf *out)
{
  size_t n;
  int i;
  for (n = 0; n < TM_MEM_STEPS; n++) {
    micc_buf_printf(out, "%zu", n);
    for (i = 0; i < TM_STEP_WORDS; i++)
      micc_buf_printf(out, ",%d", n < code->n ? code->s[n].w[i] : 0);
    micc_buf_addc(out, '\n');
  }
}
