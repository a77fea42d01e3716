/*
** fuzz_link.c: libFuzzer target for everything that parses bytes from a wire.
**
** The input is split in two at its first NUL.  The first part is what the
** "arm" says: it is fed through the fake link, in random-sized pieces, to a
** host session running @READ, @STEP, @CLOSE and @QDUMP, which must never
** crash, hang or send a move twice (it may send it not at all: a move is
** not sent over stray bytes), and whose "ok" always comes with registers.  The second part is a stream of host
** commands for the simulated controller (tmsim_arm), line by line, whose
** moves are run to the end.
*/
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "tm_link_fake.h"
#include "tm_proto.h"
#include "tmsim_arm.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int count_steps(const char *s)
{
  int n = 0;
  for (; (s = strstr(s, "@STEP")) != NULL; s++) n++;
  return n;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  const uint8_t *nul = memchr(data, 0, size);
  size_t n1 = nul ? (size_t)(nul - data) : size;
  char err[256], *reply = malloc(n1 + 1);
  static int16_t prog[TM_PROG_STEPS][TM_PROG_WORDS];
  int32_t reg[TM_NMOTORS], j[TM_NMOTORS] = { 1, -2, 3, -4, 5, -6 };
  tm_proto_result r;
  tm_proto *p = tm_proto_open("fake:fuzz", err, sizeof err);

  if (p == NULL || reply == NULL) abort();
  memcpy(reply, data, n1);
  reply[n1] = '\0';
  /* the same reply bytes, readable from the first command on */
  tm_link_fake_max_read(tm_proto_link(p), n1 % 7 + 1);
  tm_link_fake_reply(tm_proto_link(p), 1, reply);
  tm_proto_read(p, reg, NULL);
  tm_proto_step(p, 221, j, -1, &r);
  if (count_steps(tm_link_fake_sent(tm_proto_link(p))) > 1) abort();
  if (r.status == TM_PROTO_OK && !r.reg_known) abort();
  if (r.status != TM_PROTO_OK && r.status != TM_PROTO_LOST && !r.reg_known) abort();
  tm_proto_close_grip(p, &r);
  tm_proto_qdump(p, prog);
  tm_proto_close(p);
  free(reply);

  if (nul) {
    static tmsim_arm a;
    tmsim_motion m;
    static char out[TMSIM_REPLY_MAX];
    const char *s = (const char *)nul + 1, *end = (const char *)data + size;
    tmsim_arm_init(&a);
    while (s < end) {
      char line[256];
      size_t k = 0;
      while (s < end && *s != '\r' && *s != '\n' && *s != '\0' && k + 1 < sizeof line)
        line[k++] = *s++;
      line[k] = '\0';
      s++;
      if (tmsim_arm_command(&a, line, out, sizeof out, &m) == 1) {
        int guard = 0;
        while (tmsim_arm_advance(&a, &m, 1e9) && guard++ < 1000) {}
        if (m.active) abort();
      }
    }
  }
  return 0;
}
