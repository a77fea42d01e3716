/*
** vec.h -- ternary feature vectors of any length.
**
** A ternary vector holds one value per feature: '+' (on), '-' (off) or
** '?' (mask, don't care).  It is stored as two bit vectors, HI and LO, of
** nw 64-bit words each, laid out in one array: words [0,nw) are HI and
** words [nw,2nw) are LO.  '+' is HI=1 LO=0, '-' is HI=0 LO=1, '?' is
** HI=0 LO=0.  Feature i is bit i%64 of word i/64.  Match and change are
** word-wide bit operations, so a vector of 200 features costs four words
** per operation, not 200 comparisons.
*/
#ifndef rvg_vec_h
#define rvg_vec_h

#include <stddef.h>
#include <stdint.h>

typedef uint64_t rvg_word;           /* one word of a HI or LO bit vector */

/* Number of words per bit vector for nfeat features (at least 1). */
int rvg_vec_words(int nfeat);
/* Set every feature of v to '?'. */
void rvg_vec_clear(rvg_word *v, int nw);
/* Copy src to dst (inline: the parser copies a CSSR at every fork). */
static inline void rvg_vec_copy(rvg_word *dst, const rvg_word *src, int nw)
{
  for (int w = 0; w < 2 * nw; w++) dst[w] = src[w];
}
/* Set feature i to '+', '-' or '?'; other characters are ignored. */
void rvg_vec_set(rvg_word *v, int nw, int i, char val);
/* The value of feature i: '+', '-' or '?'. */
char rvg_vec_get(const rvg_word *v, int nw, int i);
/* True unless one vector has '+' where the other has '-'.  (Inline, as
** rvg_vec_change: they are the parser's inner loop, one or two words.) */
static inline int rvg_vec_match(const rvg_word *a, const rvg_word *b, int nw)
{
  rvg_word clash = 0;
  for (int w = 0; w < nw; w++)
    clash |= (a[w] & b[nw + w]) | (a[nw + w] & b[w]);
  return clash == 0;
}
/* Where c is not '?', s takes c's value. */
static inline void rvg_vec_change(rvg_word *s, const rvg_word *c, int nw)
{
  for (int w = 0; w < nw; w++) {
    rvg_word hi = (s[w] | c[w]) & ~c[nw + w];
    rvg_word lo = (s[nw + w] | c[nw + w]) & ~c[w];
    s[w] = hi;
    s[nw + w] = lo;
  }
}
/* True if both vectors are identical. */
int rvg_vec_equal(const rvg_word *a, const rvg_word *b, int nw);
/* Read the thesis's digit notation (1 on, 0 off, 2 mask); -1 on error. */
int rvg_vec_from_digits(rvg_word *v, int nw, const char *digits);
/* Write nfeat digits and a NUL to buf (size nfeat+1). */
void rvg_vec_to_digits(const rvg_word *v, int nw, int nfeat, char *buf);
/* Write "+S -T ?TR ..." (all features) or only the set ones to buf;
** returns the length it needed (snprintf style). */
size_t rvg_vec_format(const rvg_word *v, int nw, int nfeat,
                      char *const *names, int show_mask, char *buf,
                      size_t size);

#endif
