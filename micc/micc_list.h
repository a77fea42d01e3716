/*
** micc_list.h: the compiler listing, in the format of the thesis's
** Appendix D.
**
** A header "Line Addr Source", then every source line as
** "LINE ADDR SOURCE" (single spaces; the source upper-cased, trailing
** CR dropped; an empty line is "LINE ADDR" with no trailing blank).  ADDR
** is the address of the step being built when the line begins: a
** statement's own address on its lines, the next step's address on a
** comment or blank line.  Errors follow the line they belong to, then
** file-level errors and a summary; a clean listing has no extra lines.
*/
#ifndef micc_list_h
#define micc_list_h

#include <stddef.h>

#include "micc_buf.h"
#include "micc_code.h"
#include "micc_diag.h"

void micc_listing(const char *src, size_t len, const micc_code *code,
                  const micc_diags *diags, micc_buf *out);

#endif
