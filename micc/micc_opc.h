/*
** micc_opc.h: read a TeachMover opcode file back into steps.
**
** The opcode file micc writes (Appendix E's format: lines
** "N,W0,...,W6", steps 0..125, unused steps all zero) is read so that
** micc --html can replay a program for which only the opcodes remain.
** Each used step's counts are decoded (tm_words_step) and turned back
** into a pose by the forward kinematics; its limit status is that of the
** pose.  The program ends at the first unused step; a used step after
** it, a line that is not eight integers, a step number out of order or a
** word outside 16 bits is an error naming the line and column.
*/
#ifndef micc_opc_h
#define micc_opc_h

#include <stddef.h>

#include "micc_code.h"
#include "micc_diag.h"

/* Fill *code (initialised by the caller) from the opcode text; returns
** the number of errors reported to *diags. */
int micc_opc_read(const char *src, size_t len, micc_code *code, micc_diags *diags);

#endif
