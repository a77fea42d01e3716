/*
** micc.h: the MIC compiler as a function, source bytes in, listing and
** opcode file out.
**
** micc_compile() runs lexer, parser, code generator and listing over a
** source held in memory and returns both outputs as buffers with the
** errors and an exit status.  It touches no file, so the command-line
** tool, the tests, the bench and the fuzz target all drive the same
** code, and the caller alone decides what gets written where.
*/
#ifndef micc_h
#define micc_h

#include <stddef.h>

#include "micc_buf.h"
#include "micc_code.h"
#include "micc_diag.h"

/* Exit statuses of micc (and of micc_compile). */
#define MICC_EXIT_OK     0    /* compiled cleanly, both files written */
#define MICC_EXIT_ERRORS 1    /* errors in the program: listing only */
#define MICC_EXIT_USAGE  2    /* bad usage, unreadable or unwritable file */

typedef struct micc_result {
  micc_buf listing;     /* the listing (always built) */
  micc_buf opcodes;     /* the opcode file (empty unless status is OK) */
  micc_diags diags;     /* every error, in the order found */
  size_t nsteps;        /* program steps */
  micc_code code;       /* the steps themselves, poses and limits (for --html) */
  int status;           /* MICC_EXIT_OK or MICC_EXIT_ERRORS */
} micc_result;

/* Compile; the result must be released with micc_result_free. */
int micc_compile(const char *src, size_t len, micc_result *r);
void micc_result_free(micc_result *r);

#endif
