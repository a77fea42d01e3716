/*
** micc_list.c: the compiler listing, in the format of Appendix D.
**
** The listing is the user's program as the compiler understood it, so
** it is built from the raw source bytes (not from tokens) and annotated
** with the step addresses and the errors.  See micc_list.h for the
** exact format and docs/mic.md for the reasons behind it.
*/
#include <string.h>

#include "micc_list.h"

/* Print the errors stored for `line` (all with d->line == line). */
static void put_errors(const micc_diags *ds, const int *order, int line, int *k,
                       micc_buf *out)
{
  while (*k < ds->n && ds->d[order[*k]].line == line) {
    const micc_diag1 *d = &ds->d[order[*k]];
    const char *kind = d->kind == MICC_SYNTAX ? "SYNTAX" :
                       d->kind == MICC_RANGE ? "RANGE" : "PROGRAM";
    if (d->col > 0)
      micc_buf_printf(out, "*** %s ERROR (column %d): %s\n", kind, d->col, d->msg);
    else
      micc_buf_printf(out, "*** %s ERROR: %s\n", kind, d->msg);
    ++*k;
  }
}

void micc_listing(const char *src, size_t len, const micc_code *code,
                  const micc_diags *ds, micc_buf *out)
{
  int order[MICC_DIAG_MAX + 1];
  size_t pos = 0, step = 0;
  int line = 0, k = 0;
  micc_diag_order(ds, order);
  {
    /* The listing's size is known closely: the source, and per line two
    ** numbers and two spaces; errors are few (MICC_DIAG_MAX).  One
    ** allocation, so a large program is not copied as the buffer grows. */
    size_t lines = 1;
    const char *q = src, *e = src + len;
    while ((q = memchr(q, '\n', (size_t)(e - q))) != NULL) { lines++; q++; }
    (void)micc_buf_reserve(out, len + lines * 24 + (size_t)(ds->n + 2) * 160 + 64);
  }
  micc_buf_adds(out, "Line Addr Source\n");
  while (pos < len) {
    const char *nl = memchr(src + pos, '\n', len - pos);
    size_t end = nl ? (size_t)(nl - src) : len, e = end, i;
    line++;
    while (step < code->n && code->s[step].end_line < line)
      step++;
    if (e > pos && src[e - 1] == '\r')
      e--;
    micc_buf_printf(out, "%d %zu", line, step);
    if (e > pos) {
      micc_buf_addc(out, ' ');
      for (i = pos; i < e; i++) {
        char c = src[i];
        micc_buf_addc(out, c >= 'a' && c <= 'z' ? (char)(c - 'a' + 'A') : c);
      }
    }
    micc_buf_addc(out, '\n');
    put_errors(ds, order, line, &k, out);
    pos = nl ? end + 1 : len;
  }
  /* errors past the last line (at end of file) and whole-file errors */
  while (k < ds->n) {
    const micc_diag1 *d = &ds->d[order[k]];
    put_errors(ds, order, d->line, &k, out);
  }
  if (ds->total > ds->n)
    micc_buf_printf(out, "*** %d more errors not shown\n", ds->total - ds->n);
  if (ds->total > 0)
    micc_buf_printf(out, "*** %d error%s; no opcode file written\n", ds->total,
                    ds->total == 1 ? "" : "s");
}
