/*
** micc_code.h: code generator, from MIC statements to TeachMover steps.
**
** Turns the parsed statements into program steps (one per MOVE, OPEN
** and GRIP), solves each pose with the shared kinematics (tm_kin) and
** encodes it as the seven memory words @QWRITE stores.  Range errors
** name the limit broken.  The opcode file of Appendix E is printed from
** here too, into a buffer: the module does no I/O.
*/
#ifndef micc_code_h
#define micc_code_h

#include <stddef.h>

#include "micc_buf.h"
#include "micc_diag.h"
#include "micc_parse.h"
#include "tm_kin.h"

#define MICC_SPEED_DEFAULT TM_SPEED_THESIS   /* 221, as in Appendix E */

typedef struct micc_step {
  micc_skind kind;            /* MOVE, OPEN or GRIP */
  int placed;                 /* a MOVE came before: pose is a position */
  tm_pose pose;               /* where the arm goes */
  int speed;                  /* 0..240 */
  int line;                   /* the statement's first line */
  int col;                    /* and column */
  int end_line;               /* its last line (for listing addresses) */
  tm_status st;               /* TM_OK, or the limit broken */
  tm_steps j;                 /* counts relative to home (if st == TM_OK) */
  int w[TM_STEP_WORDS];       /* the memory words (if st == TM_OK) */
} micc_step;

typedef struct micc_code {
  micc_step *s;      /* steps, address = index */
  size_t n;          /* number of steps (may exceed TM_MEM_STEPS: an error) */
  size_t cap;        /* allocated */
  int nomem;         /* an allocation failed */
} micc_code;

void micc_code_init(micc_code *c);
void micc_code_free(micc_code *c);

/* A new zeroed step at the end (address c->n - 1), or NULL with c->nomem
** set when memory ran out. */
micc_step *micc_code_add(micc_code *c);

/* Generate steps; returns the number of errors reported. */
int micc_codegen(const micc_prog *prog, micc_code *code, micc_diags *diags);

/* The opcode file: TM_MEM_STEPS lines "n,w0,...,w6", unused steps zero. */
void micc_code_opcodes(const micc_code *code, micc_buf *out);

#endif
