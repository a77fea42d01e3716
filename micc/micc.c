/*
** micc.c: the MIC compiler as a function (see micc.h).
**
** The pipeline is parse -> generate -> list.  The code generator runs
** even after syntax errors, so that range errors and step addresses are
** reported for the statements that did parse; the opcode file is built
** only when no stage reported anything.  The steps are kept in the
** result (micc --html plays them).
*/
#include <stdio.h>
#include <string.h>

#include "micc.h"
#include "micc_code.h"
#include "micc_list.h"
#include "micc_parse.h"

int micc_compile(const char *src, size_t len, micc_result *r)
{
  micc_prog prog;
  micc_buf_init(&r->listing);
  micc_buf_init(&r->opcodes);
  micc_diag_init(&r->diags);
  micc_prog_init(&prog);
  micc_code_init(&r->code);
  (void)micc_parse(src, len, &prog, &r->diags);
  (void)micc_codegen(&prog, &r->code, &r->diags);
  if (micc_diag_full(&r->diags))
    micc_diag_add(&r->diags, MICC_PROGRAM, 0, 0,
                  "too many errors: compilation stopped after %d", MICC_DIAG_MAX);
  else if (r->code.n == 0 && r->diags.total == 0)
    micc_diag_add(&r->diags, MICC_PROGRAM, 0, 0,
                  "no program steps: the file holds no MOVE, OPEN or GRIP");
  r->nsteps = r->code.n;
  micc_prog_free(&prog);                /* the points are not needed again */
  micc_listing(src, len, &r->code, &r->diags, &r->listing);
  if (r->diags.total == 0)
    micc_code_opcodes(&r->code, &r->opcodes);
  if (!micc_buf_ok(&r->listing) || !micc_buf_ok(&r->opcodes)) {
    micc_diag_add(&r->diags, MICC_PROGRAM, 0, 0, "out of memory");
    micc_buf_free(&r->opcodes);
  }
  r->status = r->diags.total == 0 ? MICC_EXIT_OK : MICC_EXIT_ERRORS;
  micc_prog_free(&prog);
  return r->status;
}

void micc_result_free(micc_result *r)
{
  micc_buf_free(&r->listing);
  micc_buf_free(&r->opcodes);
  micc_code_free(&r->code);
}
