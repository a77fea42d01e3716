/*
** micc_parse.h: parser for MIC, from tokens to a list of statements.
**
** A recursive-descent parser over micc_lex, one token of lookahead,
** for the grammar in docs/mic.md.  Named points are resolved here (a
** point must be defined before it is used), so the code generator sees
** only concrete poses.  After a syntax error the parser skips to the
** next statement keyword and goes on, so one run reports every error
** (up to MICC_DIAG_MAX).  Nothing here does I/O.
*/
#ifndef micc_parse_h
#define micc_parse_h

#include <stddef.h>
#include <stdint.h>

#include "micc_diag.h"
#include "micc_lex.h"
#include "tm_kin.h"

typedef enum micc_skind {
  MICC_S_MOVE,      /* move to pose (literal or named point) */
  MICC_S_OPEN,      /* same position, gripper 3.0 in */
  MICC_S_GRIP,      /* same position, gripper `value` in */
  MICC_S_SPEED      /* later steps run at speed `value`; no step itself */
} micc_skind;

typedef struct micc_stmt {
  micc_skind kind;                   /* which statement */
  int line;                          /* line of its keyword */
  int col;                           /* column of its keyword */
  int end_line;                      /* line of its last token */
  tm_pose pose;                      /* MOVE: the pose */
  double value;                      /* GRIP: width; SPEED: speed */
  char name[MICC_TOKEN_MAX + 1];     /* MOVE by name: the point, upper case */
} micc_stmt;

typedef struct micc_point {
  char name[MICC_TOKEN_MAX + 1];     /* upper case */
  tm_pose pose;                      /* its value */
  int line;                          /* where it was defined */
} micc_point;

/* Step statements kept before the parser gives up on a program that is
** far past the arm's 126 steps (bounds memory on huge inputs). */
#define MICC_STEPS_MAX 4096

typedef struct micc_prog {
  micc_stmt *s;          /* statements in source order */
  size_t n;              /* number of statements */
  size_t cap;            /* allocated */
  micc_point *pt;        /* points in definition order (dense) */
  size_t npt;            /* points defined */
  size_t cappt;          /* room in pt */
  uint32_t *idx;         /* open addressing on the name: 1 + index in pt, 0 free */
  size_t capidx;         /* idx slots, a power of two (0 = none yet) */
  size_t nsteps;         /* statements that take a step (MOVE, OPEN, GRIP) */
  int nomem;             /* an allocation failed: the program is incomplete */
  int stopped;           /* MICC_STEPS_MAX reached: the rest was not read */
} micc_prog;

void micc_prog_init(micc_prog *p);
void micc_prog_free(micc_prog *p);

/* Parse the source into *prog, reporting errors to *diags.  Returns the
** number of errors this call reported (0 = the program is well-formed). */
int micc_parse(const char *src, size_t len, micc_prog *prog, micc_diags *diags);

/* The point called `name` (any case), or NULL. */
const micc_point *micc_prog_point(const micc_prog *prog, const char *name, size_t len);

#endif
