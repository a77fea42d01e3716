/*
** micc_buf.h: growable byte buffers for micc's outputs.
**
** The listing and the opcode file are built in memory and written in one
** piece (temp file + rename) only when complete, so no half-written file
** can ever appear.  Allocation failure is sticky: once a buffer fails to
** grow it stays failed and micc_buf_ok() reports it, so callers check
** once at the end instead of after every append.
*/
#ifndef micc_buf_h
#define micc_buf_h

#include <stddef.h>

typedef struct micc_buf {
  char *p;        /* bytes, not NUL-terminated (see micc_buf_cstr) */
  size_t n;       /* bytes used */
  size_t cap;     /* bytes allocated */
  int failed;     /* set once an allocation fails; appends are then dropped */
} micc_buf;

void micc_buf_init(micc_buf *b);
void micc_buf_free(micc_buf *b);
/* Room for `more` bytes beyond what b holds, allocated at once (a caller
** that knows the final size saves the doubling's copies); 0 on failure. */
int micc_buf_reserve(micc_buf *b, size_t more);
void micc_buf_add(micc_buf *b, const char *s, size_t n);
void micc_buf_adds(micc_buf *b, const char *s);
void micc_buf_addc(micc_buf *b, char c);
void micc_buf_printf(micc_buf *b, const char *fmt, ...)
  __attribute__((format(printf, 2, 3)));
int micc_buf_ok(const micc_buf *b);
/* NUL-terminated view (appends a NUL outside n); "" on failure. */
const char *micc_buf_cstr(micc_buf *b);

#endif
