/*
** micc_diag.h: diagnostics (errors) collected while compiling.
**
** Every layer (lexer, parser, code generator) reports through this one
** path, so that each error is printed the same way twice: on stderr as
** FILE:LINE:COL: KIND error: MESSAGE, and in the listing under the line
** it belongs to.  Errors are stored, not printed, to keep the compiler
** itself free of I/O.  The list is capped; past the cap only the count
** grows and the compile stops early (micc_diag_full); one slot beyond
** the cap is kept for the note saying so.
*/
#ifndef micc_diag_h
#define micc_diag_h

#include <stddef.h>

#define MICC_DIAG_MAX   50      /* errors kept; more are counted only */
#define MICC_MSG_MAX    200     /* bytes per message, including NUL */

typedef enum micc_kind {
  MICC_SYNTAX = 0,    /* lexical or grammatical error */
  MICC_RANGE,         /* a point the arm cannot reach or a limit broken */
  MICC_PROGRAM        /* anything else: too many steps, no steps, ... */
} micc_kind;

typedef struct micc_diag1 {
  micc_kind kind;             /* which of the three */
  int line;                   /* 1-based source line; 0 = the whole file */
  int col;                    /* 1-based byte column; 0 = none */
  char msg[MICC_MSG_MAX];     /* the message, without file or position */
} micc_diag1;

typedef struct micc_diags {
  micc_diag1 d[MICC_DIAG_MAX + 1]; /* first errors in order, + a closing note */
  int n;                        /* errors stored */
  int total;                    /* errors reported, stored or not */
} micc_diags;

void micc_diag_init(micc_diags *ds);
void micc_diag_add(micc_diags *ds, micc_kind kind, int line, int col,
                   const char *fmt, ...) __attribute__((format(printf, 5, 6)));
int micc_diag_full(const micc_diags *ds);
/* order[0..n-1] = indices of the stored errors by line, stable; line 0
** (whole file) last.  order must hold MICC_DIAG_MAX + 1 entries. */
void micc_diag_order(const micc_diags *ds, int *order);
/* "syntax", "range", "program" */
const char *micc_kind_name(micc_kind k);

#endif
