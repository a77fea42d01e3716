/*
** micc_diag.c: diagnostics (errors) collected while compiling.
**
** A fixed array, no allocation: an out-of-memory condition can never
** lose an error message.  See micc_diag.h.
*/
#include <stdarg.h>
#include <stdio.h>

#include "micc_diag.h"

void micc_diag_init(micc_diags *ds)
{
  ds->n = ds->total = 0;
}

void micc_diag_add(micc_diags *ds, micc_kind kind, int line, int col,
                   const char *fmt, ...)
{
  va_list ap;
  ds->total++;
  if (ds->n > MICC_DIAG_MAX || (ds->n == MICC_DIAG_MAX && line != 0))
    return;
  ds->d[ds->n].kind = kind;
  ds->d[ds->n].line = line;
  ds->d[ds->n].col = col;
  va_start(ap, fmt);
  vsnprintf(ds->d[ds->n].msg, MICC_MSG_MAX, fmt, ap);
  va_end(ap);
  ds->n++;
}

int micc_diag_full(const micc_diags *ds)
{
  return ds->total >= MICC_DIAG_MAX;
}

const char *micc_kind_name(micc_kind k)
{
  switch (k) {
  case MICC_SYNTAX:  return "syntax";
  case MICC_RANGE:   return "range";
  case MICC_PROGRAM: return "program";
  }
  return "unknown";
}

void micc_diag_order(const micc_diags *ds, int *order)
{
  int i, j;
  for (i = 0; i < ds->n; i++) {
    int li = ds->d[i].line > 0 ? ds->d[i].line : 1 << 30;
    for (j = i; j > 0; j--) {
      int lj = ds->d[order[j - 1]].line > 0 ? ds->d[order[j - 1]].line : 1 << 30;
      if (lj <= li)
        break;
      order[j] = order[j - 1];
    }
    order[j] = i;
  }
}
