/*
** micc_fuzz.c: libFuzzer target for the whole MIC compiler.
**
** Any byte string is a MIC source: it goes through micc_compile (lexer,
** parser, code generator, listing) exactly as the micc command would
** send it.  The target checks the compiler's promises besides "no crash
** and no sanitizer report": the status is 0 or 1, a clean compile has
** an opcode file of 126 lines, a failed one has none, and the listing
** always starts with the Appendix D header.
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
  micc_result_free(&r);
  return 0;
}
