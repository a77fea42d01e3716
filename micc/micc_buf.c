/*
** micc_buf.c: growable byte buffers for micc's outputs.
**
** Doubling growth, sticky failure (see micc_buf.h).  Kept separate so the
** listing and code generator share one tested way of building text.
*/
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "micc_buf.h"

void micc_buf_init(micc_buf *b)
{
  b->p = NULL;
  b->n = b->cap = 0;
  b->failed = 0;
}

void micc_buf_free(micc_buf *b)
{
  free(b->p);
  micc_buf_init(b);
}

/* Make room for `more` bytes plus a NUL; 0 on failure. */
static int reserve(micc_buf *b, size_t more)
{
  size_t need, cap;
  char *p;
  if (b->failed)
    return 0;
  if (more > (size_t)-1 / 2 - b->n)
    goto fail;
  need = b->n + more + 1;
  if (need <= b->cap)
    return 1;
  cap = b->cap ? b->cap : 256;
  while (cap < need)
    cap *= 2;
  p = realloc(b->p, cap);
  if (p == NULL)
    goto fail;
  b->p = p;
  b->cap = cap;
  return 1;
fail:
  b->failed = 1;
  return 0;
}

int micc_buf_reserve(micc_buf *b, size_t more)
{
  size_t need, cap;
  char *p;
  if (b->failed)
    return 0;
  if (more > (size_t)-1 / 2 - b->n)
    return 0;
  need = b->n + more + 1;
  if (need <= b->cap)
    return 1;
  cap = need;
  p = realloc(b->p, cap);
  if (p == NULL)
    return 0;
  b->p = p;
  b->cap = cap;
  return 1;
}

void micc_buf_add(micc_buf *b, const char *s, size_t n)
{
  if (n == 0 || !reserve(b, n))
    return;
  memcpy(b->p + b->n, s, n);
  b->n += n;
}

void micc_buf_adds(micc_buf *b, const char *s)
{
  micc_buf_add(b, s, strlen(s));
}

void micc_buf_addc(micc_buf *b, char c)
{
  micc_buf_add(b, &c, 1);
}

void micc_buf_printf(micc_buf *b, const char *fmt, ...)
{
  va_list ap;
  int n;
  char small[256];
  va_start(ap, fmt);
  n = vsnprintf(small, sizeof small, fmt, ap);
  va_end(ap);
  if (n < 0) {
    b->failed = 1;
    return;
  }
  if ((size_t)n < sizeof small) {
    micc_buf_add(b, small, (size_t)n);
    return;
  }
  if (!reserve(b, (size_t)n))
    return;
  va_start(ap, fmt);
  vsnprintf(b->p + b->n, (size_t)n + 1, fmt, ap);
  va_end(ap);
  b->n += (size_t)n;
}

int micc_buf_ok(const micc_buf *b)
{
  return !b->failed;
}

const char *micc_buf_cstr(micc_buf *b)
{
  if (!reserve(b, 0))
    return "";
  b->p[b->n] = '\0';
  return b->p;
}
