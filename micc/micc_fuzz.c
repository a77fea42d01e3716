/*
** micc_fuzz.c: libFuzzer target for the whole MIC compiler.
**
** Any byte string is a MIC source: it goes through micc_compile (lexer,
** parser, code generator, listing) exactly as the micc command would
** send it.  The target checks the compiler's promises besides "no crash
** and no sanitizer report": the status is 0 or 1, a clean compile has
** an opcode file of 126 lines, a failed one has none, and the listing
** always starts with the Appendix D header.  The same bytes also go
** through the opcode reader of --html (micc_opc_read), and every clean
** compile's opcode file is read back: the same steps, word for word, no
** error.  Each compile with 1..16 steps is made into a replay page
** (micc_html_page, with stand-ins for three.js), which must succeed.
**
** Built with -fno-sanitize-recover=all, undefined behaviour aborts the
** run like a crash.  MICC_FUZZ_UB_PROBE=1 commits one signed overflow at
** start-up so that `make fuzz` can check exactly that before fuzzing.
*/
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "micc.h"
#include "micc_html.h"
#include "micc_opc.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
  const char *probe = getenv("MICC_FUZZ_UB_PROBE");
  (void)argc;
  (void)argv;
  if (probe != NULL) {
    volatile int big = INT_MAX;
    int n = atoi(probe);
    printf("micc_fuzz: UB probe: INT_MAX + %d = %d (not reached if UB stops)\n", n, big + n);
  }
  return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  micc_result r;
  int st = micc_compile((const char *)data, size, &r);
  size_t i, nl = 0;
  if (st != MICC_EXIT_OK && st != MICC_EXIT_ERRORS)
    abort();
  if (r.listing.n < 17 || memcmp(r.listing.p, "Line Addr Source\n", 17) != 0)
    abort();
  for (i = 0; i < r.opcodes.n; i++)
    nl += r.opcodes.p[i] == '\n';
  if (st == MICC_EXIT_OK ? nl != 126 : r.opcodes.n != 0)
    abort();
  {
    micc_code c;
    micc_diags ds;
    micc_code_init(&c);
    micc_diag_init(&ds);
    (void)micc_opc_read((const char *)data, size, &c, &ds);
    micc_code_free(&c);
    if (st == MICC_EXIT_OK) {                  /* the round trip */
      micc_diag_init(&ds);
      if (micc_opc_read(r.opcodes.p, r.opcodes.n, &c, &ds) != 0 || c.n != r.code.n)
        abort();
      for (i = 0; i < c.n; i++)
        if (memcmp(c.s[i].w, r.code.s[i].w, sizeof c.s[i].w) != 0)
          abort();
      micc_code_free(&c);
    }
  }
  if (r.code.n > 0 && r.code.n <= 16) {     /* bigger pages only slow the search */
    micc_html_in in;
    micc_buf page;
    memset(&in, 0, sizeof in);
    in.source = "fuzz.mic";
    in.kind = "mic";
    in.version = "fuzz";
    in.listing = r.listing.p;
    in.listing_len = r.listing.n;
    in.header = 1;
    in.code = &r.code;
    in.three = in.orbit = "/* three */";
    in.three_len = in.orbit_len = 11;
    micc_buf_init(&page);
    if (micc_html_page(&in, &page) != 0)
      abort();
    micc_buf_free(&page);
  }
  micc_result_free(&r);
  return 0;
}
