/*
** vec.c -- ternary feature vectors of any length.
**
** This file is the "machine code" of Register Vector Grammar: every
** production test is one rvg_vec_match and every state update one
** rvg_vec_change (both inline, in vec.h).  Both are a loop over words of
** plain AND/OR/NOT, which is what the thesis means by vectors "compared
** by ternary operators in a very fast bit-wise fashion".  Nothing here allocates or does I/O, so the
** parser can run these on vectors it keeps in arenas.
*/
#include <string.h>
#include "vec.h"

#define HI(v)      (v)               /* HI half of a vector */
#define LO(v, nw)  ((v) + (nw))      /* LO half of a vector */

int rvg_vec_words(int nfeat)
{
  return nfeat <= 0 ? 1 : (nfeat + 63) / 64;
}

void rvg_vec_clear(rvg_word *v, int nw)
{
  memset(v, 0, sizeof(rvg_word) * 2 * (size_t)nw);
}

void rvg_vec_set(rvg_word *v, int nw, int i, char val)
{
  rvg_word bit = (rvg_word)1 << (i % 64);
  int w = i / 64;
  if (i < 0 || w >= nw) return;
  switch (val) {
    case '+': case '1': HI(v)[w] |= bit; LO(v, nw)[w] &= ~bit; break;
    case '-': case '0': HI(v)[w] &= ~bit; LO(v, nw)[w] |= bit; break;
    case '?': case '2': HI(v)[w] &= ~bit; LO(v, nw)[w] &= ~bit; break;
    default: break;
  }
}

char rvg_vec_get(const rvg_word *v, int nw, int i)
{
  rvg_word bit = (rvg_word)1 << (i % 64);
  int w = i / 64;
  if (i < 0 || w >= nw) return '?';
  if (HI(v)[w] & bit) return '+';
  if (LO(v, nw)[w] & bit) return '-';
  return '?';
}

int rvg_vec_equal(const rvg_word *a, const rvg_word *b, int nw)
{
  return memcmp(a, b, sizeof(rvg_word) * 2 * (size_t)nw) == 0;
}

int rvg_vec_from_digits(rvg_word *v, int nw, const char *digits)
{
  rvg_vec_clear(v, nw);
  for (int i = 0; digits[i]; i++) {
    if (i >= nw * 64) return -1;
    if (digits[i] < '0' || digits[i] > '2') return -1;
    rvg_vec_set(v, nw, i, digits[i]);
  }
  return 0;
}

void rvg_vec_to_digits(const rvg_word *v, int nw, int nfeat, char *buf)
{
  for (int i = 0; i < nfeat; i++) {
    char c = rvg_vec_get(v, nw, i);
    buf[i] = c == '+' ? '1' : c == '-' ? '0' : '2';
  }
  buf[nfeat] = '\0';
}

size_t rvg_vec_format(const rvg_word *v, int nw, int nfeat,
                      char *const *names, int show_mask, char *buf,
                      size_t size)
{
  size_t n = 0;
  for (int i = 0; i < nfeat; i++) {
    char c = rvg_vec_get(v, nw, i);
    if (c == '?' && !show_mask) continue;
    size_t len = strlen(names[i]);
    size_t need = (n ? 1 : 0) + 1 + len;
    if (size && n + need < size) {
      if (n) buf[n] = ' ';
      buf[n + (n ? 1 : 0)] = c;
      memcpy(buf + n + (n ? 1 : 0) + 1, names[i], len);
    }
    n += need;
  }
  if (size) buf[n < size ? n : size - 1] = '\0';
  return n;
}
