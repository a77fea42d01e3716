/*
** world.c -- a read-only view of the planner's world model.
**
** The thesis kept two world models, Pragma's and the planner's, and
** passed files between them (4.1.3, its open problem).  Here there is one:
** the planner's database.  Before Pragma interprets a clause it asks the
** planner for a snapshot of that database (positions, dimensions,
** attributes, the arm, the held object) and reads it into this struct;
** every change goes back through the planner.  The snapshot is a value,
** so Denote and the question answering are pure functions of it and can
** be unit-tested without Prolog.
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "world.h"

static int read_obj(rvg_world *w, const char *line)
{
  if (w->n >= RVG_WORLD_MAXOBJ) return -1;
  rvg_object *o = &w->obj[w->n];
  memset(o, 0, sizeof *o);
  int used = 0;
  if (sscanf(line, "obj %31s %lf %lf %lf %lf %lf %lf %lf %lf %lf%n", o->name,
             &o->pos[0], &o->pos[1], &o->pos[2], &o->ori[0], &o->ori[1], &o->ori[2],
             &o->dim[0], &o->dim[1], &o->dim[2], &used) != 10)
    return -1;
  const char *p = line + used;
  while (*p && o->nattr < RVG_WORLD_MAXATTR) {
    while (*p == ' ') p++;
    if (!*p) break;
    const char *eq = strchr(p, '='), *sp = strchr(p, ' ');
    if (!sp) sp = p + strlen(p);
    if (eq && eq < sp) {
      snprintf(o->key[o->nattr], sizeof o->key[0], "%.*s", (int)(eq - p), p);
      snprintf(o->val[o->nattr], sizeof o->val[0], "%.*s", (int)(sp - eq - 1), eq + 1);
      o->nattr++;
    }
    p = sp;
  }
  w->n++;
  return 0;
}

int rvg_world_read(rvg_world *w, const char *text)
{
  memset(w, 0, sizeof *w);
  strcpy(w->holding, "nothing");
  int rc = 0;
  const char *p = text;
  while (p && *p) {
    const char *nl = strchr(p, '\n');
    size_t len = nl ? (size_t)(nl - p) : strlen(p);
    char line[1024];
    snprintf(line, sizeof line, "%.*s", (int)(len < sizeof line ? len : sizeof line - 1), p);
    if (!strncmp(line, "obj ", 4)) { if (read_obj(w, line) < 0) rc = -1; }
    else if (!strncmp(line, "arm ", 4)) {
      if (sscanf(line, "arm %lf %lf %lf %lf %lf %lf", &w->arm[0], &w->arm[1], &w->arm[2],
                 &w->armori[0], &w->armori[1], &w->armori[2]) != 6) rc = -1;
    } else if (!strncmp(line, "holding ", 8)) {
      if (sscanf(line, "holding %31s", w->holding) != 1) rc = -1;
    } else if (line[0]) rc = -1;
    p = nl ? nl + 1 : NULL;
  }
  return rc;
}

const rvg_object *rvg_world_find(const rvg_world *w, const char *name)
{
  for (int i = 0; i < w->n; i++)
    if (strcmp(w->obj[i].name, name) == 0) return &w->obj[i];
  return NULL;
}

const char *rvg_world_attr(const rvg_object *o, const char *key)
{
  for (int i = 0; i < o->nattr; i++)
    if (strcmp(o->key[i], key) == 0) return o->val[i];
  return NULL;
}

#define EPS 0.01                     /* inches: the planner's positions are exact */

int rvg_world_on(const rvg_object *a, const rvg_object *b)
{
  if (a == b) return 0;
  return fabs(a->pos[2] - (b->pos[2] + b->dim[2])) < EPS &&
         fabs(a->pos[0] - b->pos[0]) <= b->dim[0] / 2 + EPS &&
         fabs(a->pos[1] - b->pos[1]) <= b->dim[1] / 2 + EPS;
}

int rvg_world_on_table(const rvg_object *o)
{
  return fabs(o->pos[2]) < EPS;
}

int rvg_world_at(const rvg_object *o, const double p[3])
{
  return fabs(o->pos[0] - p[0]) < EPS && fabs(o->pos[1] - p[1]) < EPS &&
         fabs(o->pos[2] - p[2]) < EPS;
}

static void fmt_num(double v, char *buf, int size)
{
  if (fabs(v - round(v)) < 1e-9) snprintf(buf, (size_t)size, "%.0f", round(v) == 0 ? 0.0 : v);
  else snprintf(buf, (size_t)size, "%g", v);
}

void rvg_world_fmt_pos(const double p[3], char *buf, int size)
{
  char a[32], b[32], c[32];
  fmt_num(p[0], a, sizeof a);
  fmt_num(p[1], b, sizeof b);
  fmt_num(p[2], c, sizeof c);
  snprintf(buf, (size_t)size, "[%s,%s,%s]", a, b, c);
}
