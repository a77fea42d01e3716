/*
** tm_proto.c: the TeachMover host protocol over a tm_link.
**
** The pure functions at the top (formatting, parsing, packing, the timing
** model) do no I/O and are shared with tmsim.  The session functions below
** them send one command, wait for its CR-terminated reply within a deadline
** and parse it; the reply to a move is awaited for as long as the real arm
** would take at that speed, times 1.5, plus two seconds.
**
** Timing model (no source gives speed -> steps/s, docs/teachmover.md §9):
** at speed 240 a half-step takes 2 ms (about 500 half-steps/s, the no-load
** joint speeds of §5.4), and every speed unit below 240 adds 0.125 ms, so
** speed 0 takes 32 ms per half-step.  All motors move together, so a move
** lasts as long as its longest joint.
**
** Failure handling lives in one place, finish_move(): whatever went wrong,
** the move is not resent; the registers are re-read with @READ, and if that
** fails too the result says the position is unknown.
*/
#include "tm_proto.h"

#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* ---- pure half ------------------------------------------------------- */

static int clamp_speed(int speed)
{
  return speed < 0 ? 0 : speed > TM_SPEED_MAX ? TM_SPEED_MAX : speed;
}

int tm_proto_format_step(char *buf, size_t n, char ch, int speed,
                         const int32_t j[TM_NMOTORS], int out)
{
  int len = snprintf(buf, n, "%cSTEP %d,%ld,%ld,%ld,%ld,%ld,%ld", ch,
                     clamp_speed(speed), (long)j[0], (long)j[1], (long)j[2],
                     (long)j[3], (long)j[4], (long)j[5]);
  if (out >= 0 && len >= 0 && (size_t)len < n)
    len += snprintf(buf + len, n - (size_t)len, ",%d", out);
  if (len >= 0 && (size_t)len + 1 < n) {
    buf[len++] = '\r';
    buf[len] = '\0';
  }
  return len;
}

int tm_proto_parse_ints(const char *s, long *v, int max)
{
  int n = 0;
  for (;;) {
    char *end;
    while (*s == ' ' || *s == '\t') s++;
    if (*s == '\0') return n;
    if (n == max) return -1;
    if (!(isdigit((unsigned char)*s) || ((*s == '-' || *s == '+') &&
          isdigit((unsigned char)s[1])))) return -1;
    errno = 0;
    v[n++] = strtol(s, &end, 10);
    if (errno) return -1;
    s = end;
    while (*s == ' ' || *s == '\t') s++;
    if (*s == ',') s++;
    else if (*s != '\0') return -1;
  }
}

int tm_proto_parse_status(const char *line)
{
  long v;
  if (tm_proto_parse_ints(line, &v, 1) != 1 || v < 0 || v > 2) return -1;
  return (int)v;
}

double tm_proto_halfstep_ms(int speed)
{
  return 2.0 + 0.125 * (TM_SPEED_MAX - clamp_speed(speed));
}

double tm_proto_move_ms(int speed, const int32_t j[TM_NMOTORS])
{
  long most = 0;
  for (int i = 0; i < TM_NMOTORS; i++) {
    long a = j[i] < 0 ? -(long)j[i] : (long)j[i];
    if (a > most) most = a;
  }
  return (double)most * tm_proto_halfstep_ms(speed);
}

int tm_proto_step_timeout_ms(int speed, const int32_t j[TM_NMOTORS], double scale)
{
  double t = scale * 1.5 * tm_proto_move_ms(speed, j) + TM_REPLY_MS;
  return t > 3600e3 ? 3600000 : (int)t;
}

static uint8_t lo(int32_t x) { return (uint8_t)((uint32_t)x & 0xFF); }
static uint8_t hi(int32_t x) { return (uint8_t)(((uint32_t)x >> 8) & 0xFF); }
static int16_t word(uint8_t high, uint8_t low)
{
  return (int16_t)(uint16_t)((high << 8) | low);
}

void tm_proto_pack(int speed, const int32_t pos[TM_NMOTORS], int16_t w[TM_PROG_WORDS])
{
  w[0] = word((uint8_t)(255 - clamp_speed(speed)), 0x01);
  for (int k = 0; k < 3; k++) {
    w[1 + k] = word(lo(pos[2 * k + 1]), lo(pos[2 * k]));
    w[4 + k] = word(hi(pos[2 * k + 1]), hi(pos[2 * k]));
  }
}

int tm_proto_unpack(const int16_t w[TM_PROG_WORDS], int *speed, int32_t pos[TM_NMOTORS])
{
  uint16_t u[TM_PROG_WORDS];
  for (int k = 0; k < TM_PROG_WORDS; k++) u[k] = (uint16_t)w[k];
  *speed = 255 - (u[0] >> 8);
  for (int k = 0; k < 3; k++) {
    pos[2 * k] = (int16_t)(uint16_t)((u[1 + k] & 0xFF) | ((u[4 + k] & 0xFF) << 8));
    pos[2 * k + 1] = (int16_t)(uint16_t)((u[1 + k] >> 8) | (u[4 + k] & 0xFF00));
  }
  return u[0] & 0xFF;
}

/* ---- session half ---------------------------------------------------- */

struct tm_proto {
  tm_link *link;               /* the port */
  char ch;                     /* command character, '@' until @ARM */
  char in[TM_LINE_MAX * 2];    /* received bytes not yet consumed */
  size_t nin;                  /* how many */
  int32_t reg[TM_NMOTORS];     /* last known registers */
  int reg_known;               /* reg[] is trustworthy */
  double scale;                /* multiplies motion timeouts */
  char err[TM_LINK_ERRLEN];    /* message of the last failure */
};

static int fail(tm_proto *p, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int fail(tm_proto *p, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(p->err, sizeof p->err, fmt, ap);
  va_end(ap);
  return -1;
}

tm_proto *tm_proto_wrap(tm_link *link)
{
  tm_proto *p = calloc(1, sizeof *p);
  if (p == NULL) return NULL;
  p->link = link;
  p->ch = '@';
  p->scale = 1.0;
  return p;
}

tm_proto *tm_proto_open(const char *port, char *err, size_t errlen)
{
  tm_link *l = tm_link_open(port, err, errlen);
  tm_proto *p = l ? tm_proto_wrap(l) : NULL;
  if (l && p == NULL) {
    snprintf(err, errlen, "out of memory");
    tm_link_close(l);
  }
  return p;
}

void tm_proto_close(tm_proto *p)
{
  if (p == NULL) return;
  tm_link_close(p->link);
  free(p);
}

tm_link *tm_proto_link(tm_proto *p) { return p->link; }
const char *tm_proto_error(const tm_proto *p) { return p->err[0] ? p->err : "no error"; }
void tm_proto_set_timeout_scale(tm_proto *p, double scale) { p->scale = scale > 0 ? scale : 1.0; }

int tm_proto_registers(const tm_proto *p, int32_t reg[TM_NMOTORS])
{
  if (p->reg_known) memcpy(reg, p->reg, sizeof p->reg);
  return p->reg_known;
}

static double now_ms(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

/* Next non-empty CR-terminated line before DEADLINE (ms, monotonic).
** 1 = a line, 0 = timeout, -1 = link error, -2 = overlong line. */
static int get_line(tm_proto *p, char *line, size_t size, double deadline)
{
  for (;;) {
    char *cr = memchr(p->in, '\r', p->nin);
    if (cr) {
      size_t len = (size_t)(cr - p->in), k = 0;
      for (size_t i = 0; i < len && k + 1 < size; i++)
        if (p->in[i] != '\n') line[k++] = p->in[i];
      line[k] = '\0';
      memmove(p->in, cr + 1, p->nin - len - 1);
      p->nin -= len + 1;
      if (k > 0) return 1;
      continue;
    }
    if (p->nin >= TM_LINE_MAX) {
      p->nin = 0;
      fail(p, "garbled reply (line longer than %d bytes)", TM_LINE_MAX);
      return -2;
    }
    double left = deadline - now_ms();
    if (left <= 0) return 0;
    int r = tm_link_read(p->link, p->in + p->nin, sizeof p->in - p->nin,
                         left < 1 ? 1 : (int)left);
    if (r < 0) { fail(p, "%s", tm_link_error(p->link)); return -1; }
    if (r == 0) return 0;                    /* the link waited LEFT ms */
    p->nin += (size_t)r;
  }
}

/* Drop stale input, then send COMMAND (without the CR). */
static int send_cmd(tm_proto *p, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int send_cmd(tm_proto *p, const char *fmt, ...)
{
  char buf[TM_LINE_MAX];
  va_list ap;
  int n;
  buf[0] = p->ch;
  va_start(ap, fmt);
  n = vsnprintf(buf + 1, sizeof buf - 2, fmt, ap);
  va_end(ap);
  if (n < 0 || (size_t)n + 2 >= sizeof buf) return fail(p, "command too long");
  n++;
  buf[n++] = '\r';
  p->nin = 0;
  if (tm_link_flush_input(p->link) < 0 ||
      tm_link_write(p->link, buf, (size_t)n, TM_REPLY_MS) < 0)
    return fail(p, "%s", tm_link_error(p->link));
  return 0;
}

/* Wait for a status reply; its code, or -1 with a message. */
static int get_status(tm_proto *p, const char *what, int timeout_ms)
{
  char line[TM_LINE_MAX];
  int r = get_line(p, line, sizeof line, now_ms() + timeout_ms);
  if (r == 0) return fail(p, "%s: no reply within %d ms", what, timeout_ms);
  if (r < 0) return -1;
  int code = tm_proto_parse_status(line);
  if (code < 0) return fail(p, "%s: garbled reply \"%.40s\"", what, line);
  return code;
}

int tm_proto_read(tm_proto *p, int32_t reg[TM_NMOTORS], int *in)
{
  char line[TM_LINE_MAX];
  long v[TM_NMOTORS + 1];
  double deadline = now_ms() + TM_REPLY_MS;
  int n, r, status_seen = 0;

  p->reg_known = 0;
  if (send_cmd(p, "READ") < 0) return -1;
  /* A status line, then K1..K6,IN.  A late reply to an earlier move may
  ** precede them: skip status lines until the register line comes. */
  for (;;) {
    r = get_line(p, line, sizeof line, deadline);
    if (r == 0) return fail(p, "@READ: no reply within %d ms", TM_REPLY_MS);
    if (r < 0) return -1;
    if (tm_proto_parse_status(line) >= 0 && status_seen < 3) { status_seen++; continue; }
    n = tm_proto_parse_ints(line, v, TM_NMOTORS + 1);
    if (n < TM_NMOTORS || !status_seen)
      return fail(p, "@READ: garbled reply \"%.40s\"", line);
    break;
  }
  for (int i = 0; i < TM_NMOTORS; i++) {
    if (v[i] < INT16_MIN || v[i] > INT16_MAX)
      return fail(p, "@READ: register %d out of range (%ld)", i + 1, v[i]);
    p->reg[i] = (int32_t)v[i];
  }
  p->reg_known = 1;
  if (reg) memcpy(reg, p->reg, sizeof p->reg);
  if (in) *in = n > TM_NMOTORS ? (int)v[TM_NMOTORS] : 0;
  return 0;
}

/* After a motion command: CODE is its reply (or -1 with p->err set). */
static tm_proto_status finish_move(tm_proto *p, int code, const int32_t j[TM_NMOTORS],
                             const char *what, tm_proto_result *res)
{
  char first[TM_LINK_ERRLEN];
  memset(res, 0, sizeof *res);
  res->reply = code;
  if (code == 1) {
    if (j && p->reg_known)
      for (int i = 0; i < TM_NMOTORS; i++) p->reg[i] += j[i];
    else if (tm_proto_read(p, NULL, NULL) < 0) {
      res->status = TM_PROTO_LOST;
      snprintf(res->why, sizeof res->why, "%s done, but %.200s", what, p->err);
      return res->status;
    }
    res->status = TM_PROTO_OK;
  } else {
    if (code == 2) snprintf(first, sizeof first, "%s aborted by the STOP key", what);
    else if (code == 0) snprintf(first, sizeof first, "%s refused or cut short (reply 0)", what);
    else snprintf(first, sizeof first, "%s", p->err);
    if (tm_proto_read(p, NULL, NULL) < 0) {
      res->status = TM_PROTO_LOST;
      snprintf(res->why, sizeof res->why, "%.110s; position unknown: %.110s", first, p->err);
      return res->status;
    }
    res->status = code == 2 ? TM_PROTO_STOPPED : code == 0 ? TM_PROTO_REFUSED : TM_PROTO_NOREPLY;
    snprintf(res->why, sizeof res->why, "%s", first);
  }
  res->reg_known = 1;
  memcpy(res->reg, p->reg, sizeof p->reg);
  return res->status;
}

tm_proto_status tm_proto_step(tm_proto *p, int speed, const int32_t j[TM_NMOTORS],
                        int out, tm_proto_result *res)
{
  char buf[TM_LINE_MAX];
  int code = -1;
  tm_proto_format_step(buf, sizeof buf, p->ch, speed, j, out);
  buf[strlen(buf) - 1] = '\0';                 /* send_cmd adds the CR */
  if (send_cmd(p, "%s", buf + 1) == 0)
    code = get_status(p, "@STEP", tm_proto_step_timeout_ms(speed, j, p->scale));
  return finish_move(p, code, j, "@STEP", res);
}

tm_proto_status tm_proto_close_grip(tm_proto *p, tm_proto_result *res)
{
  int code = -1;
  /* Closing from wide open at the slowest speed: 3 in = 1113 half-steps. */
  int32_t worst[TM_NMOTORS] = { 0, 0, 0, 0, 0, 1200 };
  if (send_cmd(p, "CLOSE") == 0)
    code = get_status(p, "@CLOSE", tm_proto_step_timeout_ms(0, worst, p->scale));
  return finish_move(p, code, NULL, "@CLOSE", res);
}

tm_proto_status tm_proto_run(tm_proto *p, int start, int timeout_ms, tm_proto_result *res)
{
  int code = -1;
  if (send_cmd(p, start > 0 ? "RUN %d" : "RUN", start) == 0)
    code = get_status(p, "@RUN", timeout_ms);
  return finish_move(p, code, NULL, "@RUN", res);
}

int tm_proto_reset(tm_proto *p)
{
  int code = send_cmd(p, "RESET") < 0 ? -1 : get_status(p, "@RESET", TM_REPLY_MS);
  if (code == 1) {
    memset(p->reg, 0, sizeof p->reg);
    p->reg_known = 1;
  } else {
    p->reg_known = 0;
  }
  return code;
}

int tm_proto_set(tm_proto *p)
{
  int code = send_cmd(p, "SET") < 0 ? -1 : get_status(p, "@SET", TM_REPLY_MS);
  p->reg_known = 0;                            /* the pendant may move it */
  return code;
}

int tm_proto_arm(tm_proto *p, char c)
{
  int code;
  if (!isgraph((unsigned char)c)) return fail(p, "@ARM: bad character");
  code = send_cmd(p, "ARM %c", c) < 0 ? -1 : get_status(p, "@ARM", TM_REPLY_MS);
  if (code == 1) p->ch = c;
  return code;
}

int tm_proto_qwrite(tm_proto *p, int n, const int16_t w[TM_PROG_WORDS])
{
  if (send_cmd(p, "QWRITE %d,%d,%d,%d,%d,%d,%d,%d", n, w[0], w[1], w[2],
               w[3], w[4], w[5], w[6]) < 0) return -1;
  return get_status(p, "@QWRITE", TM_REPLY_MS);
}

int tm_proto_qdump(tm_proto *p, int16_t prog[TM_PROG_STEPS][TM_PROG_WORDS])
{
  char line[TM_LINE_MAX];
  long v[1 + TM_PROG_WORDS];
  int code, n = 0;
  if (send_cmd(p, "QDUMP") < 0) return -1;
  if ((code = get_status(p, "@QDUMP", TM_REPLY_MS)) != 1)
    return code < 0 ? -1 : fail(p, "@QDUMP: reply %d", code);
  memset(prog, 0, sizeof(int16_t) * TM_PROG_STEPS * TM_PROG_WORDS);
  while (n < TM_PROG_STEPS) {
    int r = get_line(p, line, sizeof line, now_ms() + TM_REPLY_MS);
    if (r == 0) return fail(p, "@QDUMP: no step %d within %d ms", n, TM_REPLY_MS);
    if (r < 0) return -1;
    if (tm_proto_parse_ints(line, v, 1 + TM_PROG_WORDS) != 1 + TM_PROG_WORDS || v[0] != n)
      return fail(p, "@QDUMP: garbled step %d \"%.40s\"", n, line);
    for (int k = 0; k < TM_PROG_WORDS; k++) {
      if (v[1 + k] < INT16_MIN || v[1 + k] > UINT16_MAX)
        return fail(p, "@QDUMP: step %d word out of range", n);
      prog[n][k] = (int16_t)(uint16_t)(v[1 + k] & 0xFFFF);
    }
    n++;
  }
  return n;
}
