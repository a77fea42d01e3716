/*
** download.c: micc --download: @QWRITE every step, @QDUMP, compare.
**
** The opcode file micc writes is exactly what @QDUMP prints (Appendix E),
** so the download parses it back into the 126 x 7 memory image, writes all
** 126 slots (the unused ones as zeros, so that nothing left from an earlier
** program survives), then dumps the memory and compares.  Nothing is
** retried: a refused or unanswered @QWRITE stops the download with the
** step number, because a half-written program must not look like a good
** one.  The bar is drawn only when stderr is a terminal.
*/
#include "download.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "tm_proto.h"

/* Parse micc's opcode text into IMG; -1 with a message on a bad line. */
static int parse_image(const char *opc, size_t n, int16_t img[TM_PROG_STEPS][TM_PROG_WORDS],
                       char *err, size_t errlen)
{
  size_t i = 0;
  int line = 0;
  memset(img, 0, sizeof(int16_t) * TM_PROG_STEPS * TM_PROG_WORDS);
  while (i < n) {
    char buf[160];
    size_t k = 0;
    long v[1 + TM_PROG_WORDS];
    while (i < n && opc[i] != '\n' && k + 1 < sizeof buf) buf[k++] = opc[i++];
    while (i < n && opc[i] != '\n') i++;
    i++;
    buf[k] = '\0';
    if (k > 0 && buf[k - 1] == '\r') buf[--k] = '\0';
    line++;
    if (k == 0) continue;
    if (tm_proto_parse_ints(buf, v, 1 + TM_PROG_WORDS) != 1 + TM_PROG_WORDS ||
        v[0] < 0 || v[0] >= TM_PROG_STEPS) {
      snprintf(err, errlen, "opcode line %d is not 'step,w0,...,w6'", line);
      return -1;
    }
    for (int w = 0; w < TM_PROG_WORDS; w++)
      img[v[0]][w] = (int16_t)(uint16_t)(v[1 + w] & 0xFFFF);
  }
  return 0;
}

static void bar(int on, const char *what, int done, int total)
{
  int width = 40, fill = total ? done * width / total : width;
  if (!on) return;
  fprintf(stderr, "\r%-9s [", what);
  for (int i = 0; i < width; i++) fputc(i < fill ? '#' : '.', stderr);
  fprintf(stderr, "] %3d/%d", done, total);
  fflush(stderr);
}

int micc_download(const char *port, const char *opc, size_t n, int progress,
                  char *err, size_t errlen)
{
  static int16_t img[TM_PROG_STEPS][TM_PROG_WORDS], back[TM_PROG_STEPS][TM_PROG_WORDS];
  int on = progress && isatty(2), rc = -1;
  tm_proto *p;

  if (parse_image(opc, n, img, err, errlen) < 0) return -1;
  if ((p = tm_proto_open(port, err, errlen)) == NULL) return -1;
  for (int s = 0; s < TM_PROG_STEPS; s++) {
    int code = tm_proto_qwrite(p, s, img[s]);
    bar(on, "writing", s + 1, TM_PROG_STEPS);
    if (code != 1) {
      snprintf(err, errlen, "%s: @QWRITE of step %d %s", port, s,
               code < 0 ? tm_proto_error(p) : "refused by the arm");
      goto done;
    }
  }
  bar(on, "verifying", 0, TM_PROG_STEPS);
  if (tm_proto_qdump(p, back) != TM_PROG_STEPS) {
    snprintf(err, errlen, "%s: @QDUMP: %s", port, tm_proto_error(p));
    goto done;
  }
  for (int s = 0; s < TM_PROG_STEPS; s++)
    if (memcmp(img[s], back[s], sizeof img[s]) != 0) {
      snprintf(err, errlen, "%s: step %d reads back different from what was written",
               port, s);
      goto done;
    }
  bar(on, "verified", TM_PROG_STEPS, TM_PROG_STEPS);
  rc = 0;
done:
  if (on) fputc('\n', stderr);
  tm_proto_close(p);
  return rc;
}
