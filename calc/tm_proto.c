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
** joint speeds of its §6.4), and every speed unit below 240 adds 0.125 ms, so
** speed 0 takes 32 ms per half-step.  All motors move together, so a move
** lasts as long as its longest joint.
**
** Protocol state: exactly one reply is outstanding after a command, none
** before the next.  take_stray() looks at the line before every command;
** bytes waiting there are a fault (line noise, or a duplicated reply) and
** a move is not sent over them.  A "done" (reply 1) is checked with a
** strict @READ: the line must have stayed quiet, its status line must be
** the only one, and the registers must be the move's target.
**
** Failure handling lives in one place, finish_move(): whatever went wrong,
** the move is not resent; the registers are re-read with @READ, compared
** with the move's path (registers off it mean the controller restarted),
** and if that fails too the result says the position is unknown.  Every
** failure message starts with the fault's words ("timeout (no reply to
** @STEP within 320 ms)"), so the caller can pass it on as it is.
*/
#include "tm_proto.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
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

int tm_proto_motion_timeout_ms(int speed, const int32_t j[TM_NMOTORS], double scale,
                               int reply_ms)
{
  double t = scale * 1.5 * tm_proto_move_ms(speed, j) + reply_ms;
  return !(t < 3600e3) ? 3600000 : (int)t;
}

int tm_proto_step_timeout_ms(int speed, const int32_t j[TM_NMOTORS], double scale)
{
  return tm_proto_motion_timeout_ms(speed, j, scale, TM_REPLY_MS);
}

static const struct { const char *name, *words; } fault_names[] = {
  [TM_FAULT_NONE]      = { "none", "no fault" },
  [TM_FAULT_LIMIT]     = { "joint_limit", "joint limit" },
  [TM_FAULT_STOP_KEY]  = { "stop_key", "STOP key" },
  [TM_FAULT_GARBLED]   = { "garbled", "garbled reply" },
  [TM_FAULT_TIMEOUT]   = { "timeout", "timeout" },
  [TM_FAULT_NOISE]     = { "noise", "line noise" },
  [TM_FAULT_DUPLICATE] = { "duplicate", "duplicated reply" },
  [TM_FAULT_HANGUP]    = { "hangup", "line closed" },
  [TM_FAULT_RESTART]   = { "restart", "controller restart" },
  [TM_FAULT_LINE]      = { "line_error", "serial line error" },
};

const char *tm_fault_name(tm_fault f)
{
  return (unsigned)f <= TM_FAULT_LINE ? fault_names[f].name : "unknown";
}

const char *tm_fault_str(tm_fault f)
{
  return (unsigned)f <= TM_FAULT_LINE ? fault_names[f].words : "unknown fault";
}

const char *tm_moved_name(tm_moved m)
{
  static const char *const names[] = { "unknown", "none", "part", "all", "off" };
  return (unsigned)m <= TM_MOVED_OFF ? names[m] : "unknown";
}

int tm_parse_double(const char *s, double lo, double hi, double *out)
{
  char *end;
  double v;
  if (s == NULL || *s == '\0' || isspace((unsigned char)*s)) return -1;
  errno = 0;
  v = strtod(s, &end);
  if (end == s || *end != '\0' || errno == ERANGE || !isfinite(v) || v < lo || v > hi)
    return -1;
  *out = v;
  return 0;
}

int tm_parse_long(const char *s, long lo, long hi, long *out)
{
  char *end;
  long v;
  if (s == NULL || *s == '\0' || isspace((unsigned char)*s)) return -1;
  errno = 0;
  v = strtol(s, &end, 10);
  if (end == s || *end != '\0' || errno == ERANGE || v < lo || v > hi) return -1;
  *out = v;
  return 0;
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
  int reply_ms;                /* wait for a reply without motion */
  double move_deadline;        /* when the motion command in hand must be answered */
  tm_fault stray;              /* what take_stray found before the last command */
  char stray_why[96];          /* its description */
  char noise[16];              /* line noise in the exchange in hand: its first bytes */
  size_t nnoise;               /* how many noise bytes the exchange has seen */
  size_t noise_before;         /* of them, read before the reply's status line */
  int replies;                 /* stray status lines (second replies) it has seen */
  tm_fault fault;              /* kind of the last failure */
  char err[TM_LINK_ERRLEN];    /* message of the last failure */
};

/* "WORDS (DETAIL)": the one shape of every failure message. */
static void vsay(char *buf, size_t n, tm_fault kind, const char *fmt, va_list ap)
{
  char detail[TM_LINK_ERRLEN];
  vsnprintf(detail, sizeof detail, fmt, ap);
  snprintf(buf, n, "%s (%.200s)", tm_fault_str(kind), detail);
}

static void say(char *buf, size_t n, tm_fault kind, const char *fmt, ...)
  __attribute__((format(printf, 4, 5)));
static void say(char *buf, size_t n, tm_fault kind, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsay(buf, n, kind, fmt, ap);
  va_end(ap);
}

/* The single error path of this layer: record KIND and its message, -1. */
static int fail(tm_proto *p, tm_fault kind, const char *fmt, ...)
  __attribute__((format(printf, 3, 4)));
static int fail(tm_proto *p, tm_fault kind, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsay(p->err, sizeof p->err, kind, fmt, ap);
  va_end(ap);
  p->fault = kind;
  return -1;
}

static int link_fail(tm_proto *p)
{
  return fail(p, tm_link_hung_up(p->link) ? TM_FAULT_HANGUP : TM_FAULT_LINE,
              "%s", tm_link_error(p->link));
}

/* BYTES for a message: printable ASCII as it is, the rest as \xNN. */
static void escape(char *out, size_t n, const char *s, size_t len)
{
  size_t k = 0, i = 0;
  for (; i < len && k + 8 < n; i++) {
    unsigned char c = (unsigned char)s[i];
    if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\') out[k++] = (char)c;
    else k += (size_t)snprintf(out + k, n - k, "\\x%02x", c);
  }
  if (i < len) k += (size_t)snprintf(out + k, n - k, "...");
  out[k] = '\0';
}

/* Line noise: a byte no TeachMover reply holds (replies are digits, signs,
** commas, blanks and CR/LF): a control byte other than tab, CR and LF, or
** a byte above 0x7E. */
static int is_noise(unsigned char c)
{
  return (c < 0x20 && c != '\t' && c != '\r' && c != '\n') || c >= 0x7f;
}

/* A new exchange: no noise, no second reply seen yet. */
static void exchange_begin(tm_proto *p)
{
  p->nnoise = p->noise_before = 0;
  p->replies = 0;
}

static void noise_add(tm_proto *p, const char *s, size_t n)
{
  for (size_t i = 0; i < n && p->nnoise + i < sizeof p->noise; i++)
    p->noise[p->nnoise + i] = s[i];
  p->nnoise += n;
}

/* The exchange saw line noise: "N stray bytes "..." WHERE the reply to
** WHAT", WHERE from when it came (NULL: before and after the status line
** are told apart).  -1. */
static int noise_fail(tm_proto *p, const char *where, const char *what)
{
  char esc[80];
  size_t kept = p->nnoise < sizeof p->noise ? p->nnoise : sizeof p->noise;
  if (where == NULL)
    where = p->noise_before == 0 ? "after" : p->noise_before == p->nnoise ? "before" : "around";
  escape(esc, sizeof esc, p->noise, kept);
  return fail(p, TM_FAULT_NOISE, "%zu stray byte%s \"%s%s\" %s the reply to %s", p->nnoise,
              p->nnoise == 1 ? "" : "s", esc, kept < p->nnoise ? "..." : "", where, what);
}

tm_proto *tm_proto_wrap(tm_link *link)
{
  tm_proto *p = calloc(1, sizeof *p);
  if (p == NULL) return NULL;
  p->link = link;
  p->ch = '@';
  p->scale = 1.0;
  p->reply_ms = TM_REPLY_MS;
  return p;
}

/* The environment's timeouts: 0, or -1 with a message naming the variable. */
static int env_timeouts(tm_proto *p, char *err, size_t errlen)
{
  const char *scale = getenv("TEACHMOVER_TIMEOUT_SCALE");
  const char *reply = getenv("TEACHMOVER_REPLY_MS");
  double k;
  long ms;
  if (scale && *scale) {
    if (tm_parse_double(scale, 0.001, 1000, &k) < 0) {
      snprintf(err, errlen, "TEACHMOVER_TIMEOUT_SCALE=\"%.40s\" is not a number in 0.001..1000",
               scale);
      return -1;
    }
    tm_proto_set_timeout_scale(p, k);
  }
  if (reply && *reply) {
    if (tm_parse_long(reply, 1, 60000, &ms) < 0) {
      snprintf(err, errlen, "TEACHMOVER_REPLY_MS=\"%.40s\" is not an integer in 1..60000",
               reply);
      return -1;
    }
    tm_proto_set_reply_ms(p, (int)ms);
  }
  return 0;
}

tm_proto *tm_proto_open(const char *port, char *err, size_t errlen)
{
  tm_link *l = tm_link_open(port, err, errlen);
  tm_proto *p = l ? tm_proto_wrap(l) : NULL;
  if (l && p == NULL) {
    snprintf(err, errlen, "out of memory");
    tm_link_close(l);
  }
  if (p && env_timeouts(p, err, errlen) < 0) {
    tm_proto_close(p);
    return NULL;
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
tm_fault tm_proto_fault(const tm_proto *p) { return p->fault; }
void tm_proto_set_timeout_scale(tm_proto *p, double scale)
{
  p->scale = scale > 0 && scale <= 1e6 ? scale : 1.0;
}
void tm_proto_set_reply_ms(tm_proto *p, int ms)
{
  if (ms >= 1 && ms <= 3600000) p->reply_ms = ms;
}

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

/* Next non-empty CR-terminated line before DEADLINE (ms, monotonic), in
** reply to WHAT, which was given MS to answer.  1 = a line; -1 = the
** fault in p->err: a timeout, a partial line (bytes but no CR), a line
** with control bytes or over TM_LINE_MAX bytes (garbled), a link error.
** Line noise in front of a line (is_noise bytes, whenever they came: with
** the last reply, or just now) is not part of it when the rest is a reply
** (numbers): it is taken off and counted in the exchange (p->nnoise), for
** the caller to name.  A line of nothing but noise is noise.  Noise inside
** a line, or in front of something that is no reply, garbles it: what it
** stands for cannot be told. */
static int get_line(tm_proto *p, char *line, size_t size, double deadline,
                    const char *what, int ms)
{
  char esc[64];
  long v[TM_LINE_MAX / 2 + 1];
  for (;;) {
    char *cr = memchr(p->in, '\r', p->nin);
    if (cr) {
      size_t len = (size_t)(cr - p->in), k = 0, lead = 0;
      int bad = len >= TM_LINE_MAX;
      while (lead < len && (p->in[lead] == '\n' || is_noise((unsigned char)p->in[lead])))
        lead++;
      for (size_t i = lead; i < len; i++) {
        unsigned char c = (unsigned char)p->in[i];
        if (c == '\n') continue;
        if ((c < 0x20 && c != '\t') || c >= 0x7f) bad = 1;
        if (k + 1 < size) line[k++] = (char)c;
      }
      line[k] = '\0';
      if (lead > 0 && k > 0 && !bad && tm_proto_parse_ints(line, v, TM_LINE_MAX / 2 + 1) < 1)
        for (size_t i = 0; i < lead; i++)   /* noise in front of no reply: garbled */
          if (p->in[i] != '\n') bad = 1;
      if (bad) escape(esc, sizeof esc, p->in, len);
      else
        for (size_t i = 0; i < lead; i++)
          if (p->in[i] != '\n') noise_add(p, p->in + i, 1);
      memmove(p->in, cr + 1, p->nin - len - 1);
      p->nin -= len + 1;
      if (bad && len >= TM_LINE_MAX)
        return fail(p, TM_FAULT_GARBLED, "a line of %zu bytes in reply to %s", len, what);
      if (bad) return fail(p, TM_FAULT_GARBLED, "\"%s\" in reply to %s", esc, what);
      if (k > 0) return 1;
      continue;
    }
    if (p->nin >= TM_LINE_MAX) {
      p->nin = 0;
      return fail(p, TM_FAULT_GARBLED, "a line longer than %d bytes in reply to %s",
                  TM_LINE_MAX, what);
    }
    double left = deadline - now_ms();
    int r = left <= 0 ? 0 : tm_link_read(p->link, p->in + p->nin, sizeof p->in - p->nin,
                                         left < 1 ? 1 : (int)left);
    if (r < 0) return link_fail(p);
    if (r == 0) {                            /* the link waited LEFT ms */
      size_t k = 0;
      while (k < p->nin && (p->in[k] == '\n' || is_noise((unsigned char)p->in[k]))) k++;
      if (k == p->nin) {                     /* nothing, or only noise: no reply */
        p->nin = 0;
        return fail(p, TM_FAULT_TIMEOUT, "no reply to %s within %d ms", what, ms);
      }
      escape(esc, sizeof esc, p->in, p->nin);
      p->nin = 0;
      return fail(p, TM_FAULT_GARBLED, "partial reply \"%s\" to %s, no CR within %d ms",
                  esc, what, ms);
    }
    p->nin += (size_t)r;
  }
}

/* Input waiting while no command is outstanding: what was left after the
** last reply, and whatever the line holds now.  All of it is dropped; what
** it was goes to p->stray: TM_FAULT_NONE (nothing, or only CR/LF),
** TM_FAULT_DUPLICATE (status lines: a second reply) or TM_FAULT_NOISE,
** described in p->stray_why; and it counts in the exchange, status lines
** in p->replies, the rest in p->nnoise.  The line is read until it is
** empty, not flushed: a byte that arrived between the last read and a
** flush would be lost uncounted (a flood of more than 64 reads is flushed).
** -1 only on a link error. */
static int take_stray(tm_proto *p)
{
  char buf[TM_LINE_MAX], esc[48], more[TM_LINE_MAX];
  size_t k = p->nin < sizeof buf ? p->nin : sizeof buf, lines = 0, extra = p->nin - k;
  int status_only = 1, drained = 0;
  memcpy(buf, p->in, k);
  p->nin = 0;
  p->stray = TM_FAULT_NONE;
  for (int i = 0; i < 64 && !drained; i++) {
    int full = k == sizeof buf;
    int r = tm_link_read(p->link, full ? more : buf + k, full ? sizeof more : sizeof buf - k, 0);
    if (r < 0) return link_fail(p);
    if (r == 0) drained = 1;
    else if (full) extra += (size_t)r;
    else k += (size_t)r;
  }
  if (!drained && tm_link_flush_input(p->link) < 0) return link_fail(p);
  for (size_t a = 0; a < k;) {               /* CR/LF-separated pieces */
    size_t b = a;
    char piece[TM_LINE_MAX + 1];               /* up to all of buf, and its NUL */
    while (b < k && buf[b] != '\r' && buf[b] != '\n') b++;
    if (b > a) {
      memcpy(piece, buf + a, b - a);
      piece[b - a] = '\0';
      lines++;
      if (memchr(piece, '\0', b - a) || tm_proto_parse_status(piece) < 0) {
        status_only = 0;
        noise_add(p, buf + a, b - a);
      } else {
        p->replies++;
      }
    }
    a = b + 1;
  }
  if (extra) {
    status_only = 0;
    p->nnoise += extra;
  }
  if (lines == 0 && extra == 0) return 0;
  k += extra;
  escape(esc, sizeof esc, buf, k - extra);
  p->stray = status_only ? TM_FAULT_DUPLICATE : TM_FAULT_NOISE;
  if (status_only)
    snprintf(p->stray_why, sizeof p->stray_why, "%zu stray repl%s \"%s\"", lines,
             lines == 1 ? "y" : "ies", esc);
  else
    snprintf(p->stray_why, sizeof p->stray_why, "%zu stray byte%s \"%s\"", k,
             k == 1 ? "" : "s", esc);
  return 0;
}

/* Send COMMAND (without the CR) once the line is quiet.  Stray input is
** dropped; with REFUSE_STRAY it is a fault and nothing is sent. */
static int send_cmd(tm_proto *p, int refuse_stray, const char *fmt, ...)
  __attribute__((format(printf, 3, 4)));
static int send_cmd(tm_proto *p, int refuse_stray, const char *fmt, ...)
{
  char buf[TM_LINE_MAX];
  va_list ap;
  int n;
  buf[0] = p->ch;
  va_start(ap, fmt);
  n = vsnprintf(buf + 1, sizeof buf - 2, fmt, ap);
  va_end(ap);
  if (n < 0 || (size_t)n + 2 >= sizeof buf) return fail(p, TM_FAULT_LINE, "command too long");
  n++;
  buf[n++] = '\r';
  if (take_stray(p) < 0) return -1;
  if (refuse_stray && p->stray != TM_FAULT_NONE) {
    char *sp = strchr(buf, ' ');
    int len = sp ? (int)(sp - buf) : n - 1;
    return fail(p, p->stray, "%s with no command outstanding; %.*s not sent",
                p->stray_why, len, buf);
  }
  if (tm_link_write(p->link, buf, (size_t)n, p->reply_ms) < 0) return link_fail(p);
  return 0;
}

/* Wait for a status reply; its code, or -1 with the fault. */
static int get_status(tm_proto *p, const char *what, int timeout_ms)
{
  char line[TM_LINE_MAX], esc[64];
  int code;
  if (get_line(p, line, sizeof line, now_ms() + timeout_ms, what, timeout_ms) < 0) return -1;
  code = tm_proto_parse_status(line);
  if (code < 0) {
    escape(esc, sizeof esc, line, strlen(line));
    return fail(p, TM_FAULT_GARBLED, "\"%s\" in reply to %s", esc, what);
  }
  return code;
}

/* @READ: a status line, then K1..K6,IN.  Lenient (AFTER NULL): stray input
** and line noise are dropped and up to three status lines before the
** register line are skipped (late replies to a failed move).  Strict, as
** the check of a "done" from AFTER, in the exchange AFTER began: line
** noise anywhere in it (before or with the move's reply, waiting before
** this @READ, or in front of its lines) is a fault, and so is a second
** status line (waiting, or in front of this @READ's own: a duplicated
** reply), worded the same whenever the bytes arrived; the registers are
** still read and p->reg_known says so.  An arm that said "done" too early
** answers only once the move is over, so the check may wait as long as the
** move's own deadline.  0, or -1 with the fault. */
static int read_regs(tm_proto *p, const char *after, int *in)
{
  char line[TM_LINE_MAX], esc[64];
  long v[TM_NMOTORS + 1];
  double start = now_ms(), deadline = start + p->reply_ms;
  int n, status_seen = 0, window = p->reply_ms;

  if (after && p->move_deadline > deadline) {
    deadline = p->move_deadline;
    window = (int)(deadline - start + 0.5);
  }

  p->reg_known = 0;
  if (send_cmd(p, 0, "READ") < 0) return -1;
  for (;;) {
    if (get_line(p, line, sizeof line, deadline, "@READ", window) < 0) return -1;
    if (tm_proto_parse_status(line) >= 0 && status_seen < 4) { status_seen++; continue; }
    n = tm_proto_parse_ints(line, v, TM_NMOTORS + 1);
    if (n < TM_NMOTORS || !status_seen) {
      escape(esc, sizeof esc, line, strlen(line));
      return fail(p, TM_FAULT_GARBLED, "\"%s\" in reply to @READ", esc);
    }
    break;
  }
  for (int i = 0; i < TM_NMOTORS; i++)
    if (v[i] < INT16_MIN || v[i] > INT16_MAX)
      return fail(p, TM_FAULT_GARBLED, "register %d out of range (%ld) in reply to @READ",
                  i + 1, v[i]);
  for (int i = 0; i < TM_NMOTORS; i++) p->reg[i] = (int32_t)v[i];
  p->reg_known = 1;
  if (in) *in = n > TM_NMOTORS ? (int)v[TM_NMOTORS] : 0;
  if (after && p->nnoise > 0) return noise_fail(p, NULL, after);
  if (after && p->replies + status_seen > 1)  /* the move's own reply is one */
    return fail(p, TM_FAULT_DUPLICATE, "%d replies to one %s", 1 + p->replies + status_seen - 1,
                after);
  return 0;
}

int tm_proto_read(tm_proto *p, int32_t reg[TM_NMOTORS], int *in)
{
  if (read_regs(p, NULL, in) < 0) return -1;
  if (reg) memcpy(reg, p->reg, sizeof p->reg);
  return 0;
}

/* REG on the straight line (in counts) from FROM by J, the way the arm
** moves every motor together?  Slack: 2 counts, plus 2 % of a long move. */
static int on_path(const int32_t from[TM_NMOTORS], const int32_t j[TM_NMOTORS],
                   const int32_t reg[TM_NMOTORS])
{
  int m = 0;
  for (int i = 1; i < TM_NMOTORS; i++)
    if (labs((long)j[i]) > labs((long)j[m])) m = i;
  long n = labs((long)j[m]);
  if (n == 0) return 0;
  long k = ((long)reg[m] - from[m]) * (j[m] < 0 ? -1 : 1);
  if (k < -2 || k > n + 2) return 0;
  k = k < 0 ? 0 : k > n ? n : k;
  for (int i = 0; i < TM_NMOTORS; i++) {
    double want = from[i] + (double)k * j[i] / (double)n;
    if (fabs(reg[i] - want) > 2.0 + labs((long)j[i]) / 50.0) return 0;
  }
  return 1;
}

/* REG is FROM + J: the move's target. */
static int at_target(const int32_t *from, const int32_t *j, const int32_t reg[TM_NMOTORS])
{
  for (int i = 0; i < TM_NMOTORS; i++)
    if (reg[i] != from[i] + j[i]) return 0;
  return 1;
}

/* How far a move FROM by J got, judging by REG (FROM NULL: unknown; J
** NULL: no fixed target).  A zero move counts as not moved. */
static tm_moved classify(const int32_t *from, const int32_t *j, const int32_t reg[TM_NMOTORS])
{
  if (from == NULL) return TM_MOVED_UNKNOWN;
  if (memcmp(reg, from, sizeof(int32_t) * TM_NMOTORS) == 0) return TM_MOVED_NONE;
  if (j == NULL) return TM_MOVED_PART;         /* @CLOSE, @RUN: no path to check */
  if (at_target(from, j, reg)) return TM_MOVED_ALL;
  return on_path(from, j, reg) ? TM_MOVED_PART : TM_MOVED_OFF;
}

static void restart_why(char *why, size_t n, const int32_t reg[TM_NMOTORS], const char *what)
{
  int zero = 1;
  for (int i = 0; i < TM_NMOTORS; i++) if (reg[i]) zero = 0;
  say(why, n, TM_FAULT_RESTART, zero ? "the registers read back as zero, off the path of %s"
      : "the registers read back off the path of %s: a restart, or the pendant", what);
}

/* After a motion command WHAT from registers FROM (NULL: unknown) by J
** (NULL: no fixed target): CODE is its reply, or -1 with the fault set. */
static tm_proto_status finish_move(tm_proto *p, int code, const int32_t *from,
                                   const int32_t *j, const char *what, tm_proto_result *res)
{
  char first[TM_LINK_ERRLEN];
  tm_fault kind;
  memset(res, 0, sizeof *res);
  res->reply = code;
  if (code == 1) {                             /* check the "done" */
    int r = read_regs(p, what, NULL);
    if (p->reg_known) {
      res->moved = classify(from, j, p->reg);
      res->reg_known = 1;
      memcpy(res->reg, p->reg, sizeof p->reg);
      if (r == 0 && (j == NULL || from == NULL || at_target(from, j, p->reg))) {
        res->status = TM_PROTO_OK;
        res->moved = from == NULL ? TM_MOVED_UNKNOWN : TM_MOVED_ALL;
        return res->status;
      }
      res->status = TM_PROTO_FAULT;
      if (res->moved == TM_MOVED_OFF) {
        res->fault = TM_FAULT_RESTART;
        restart_why(res->why, sizeof res->why, p->reg, what);
      } else if (r < 0) {
        res->fault = p->fault;
        snprintf(res->why, sizeof res->why, "%s", p->err);
      } else {
        res->fault = TM_FAULT_DUPLICATE;
        say(res->why, sizeof res->why, TM_FAULT_DUPLICATE,
            "a \"done\" from %s before the arm had finished", what);
      }
      return res->status;
    }
    kind = p->fault;                           /* the check itself failed */
    snprintf(first, sizeof first, "%s", p->err);
  } else if (code == 2) {
    kind = TM_FAULT_STOP_KEY;
    say(first, sizeof first, kind, "the move was aborted on the pendant");
  } else if (code == 0) {
    kind = TM_FAULT_LIMIT;
    first[0] = '\0';                           /* worded once the registers are known */
  } else {
    kind = p->fault;
    snprintf(first, sizeof first, "%s", p->err);
  }
  if (read_regs(p, NULL, NULL) < 0) {
    if (kind == TM_FAULT_LIMIT) say(first, sizeof first, kind, "reply 0 to %s", what);
    res->status = TM_PROTO_LOST;
    res->fault = p->fault == TM_FAULT_HANGUP ? TM_FAULT_HANGUP : kind;
    if (strcmp(first, p->err) == 0)
      snprintf(res->why, sizeof res->why, "%.200s; position unknown", first);
    else
      snprintf(res->why, sizeof res->why, "%.110s; position unknown: %.110s", first, p->err);
    return res->status;
  }
  res->reg_known = 1;
  memcpy(res->reg, p->reg, sizeof p->reg);
  res->moved = classify(from, j, p->reg);
  res->status = code == 2 ? TM_PROTO_STOPPED : code == 0 ? TM_PROTO_REFUSED : TM_PROTO_FAULT;
  if (res->moved == TM_MOVED_OFF) {
    kind = TM_FAULT_RESTART;
    res->status = TM_PROTO_FAULT;
    restart_why(first, sizeof first, p->reg, what);
  } else if (kind == TM_FAULT_LIMIT) {
    say(first, sizeof first, kind, res->moved == TM_MOVED_NONE
        ? "the controller refused the move" : "the controller cut the move short");
  }
  res->fault = kind;
  snprintf(res->why, sizeof res->why, "%s", first);
  return res->status;
}

/* Send a motion command over a quiet line and wait for its reply. */
static int motion_cmd(tm_proto *p, const char *what, int timeout_ms, const char *fmt, ...)
  __attribute__((format(printf, 4, 5)));
static int motion_cmd(tm_proto *p, const char *what, int timeout_ms, const char *fmt, ...)
{
  char buf[TM_LINE_MAX];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  p->move_deadline = 0;
  exchange_begin(p);
  if (send_cmd(p, 1, "%s", buf) < 0) return -1;
  p->move_deadline = now_ms() + timeout_ms;
  int code = get_status(p, what, timeout_ms);
  p->noise_before = p->nnoise;                 /* in front of the reply, or with it */
  return code;
}

tm_proto_status tm_proto_step(tm_proto *p, int speed, const int32_t j[TM_NMOTORS],
                        int out, tm_proto_result *res)
{
  char buf[TM_LINE_MAX];
  int32_t from[TM_NMOTORS];
  int known = tm_proto_registers(p, from);
  tm_proto_format_step(buf, sizeof buf, p->ch, speed, j, out);
  buf[strlen(buf) - 1] = '\0';                 /* send_cmd adds the CR */
  int code = motion_cmd(p, "@STEP",
                        tm_proto_motion_timeout_ms(speed, j, p->scale, p->reply_ms),
                        "%s", buf + 1);
  return finish_move(p, code, known ? from : NULL, j, "@STEP", res);
}

tm_proto_status tm_proto_close_grip(tm_proto *p, tm_proto_result *res)
{
  /* Closing from wide open at the slowest speed: 3 in = 1113 half-steps. */
  int32_t worst[TM_NMOTORS] = { 0, 0, 0, 0, 0, 1200 }, from[TM_NMOTORS];
  int known = tm_proto_registers(p, from);
  int code = motion_cmd(p, "@CLOSE",
                        tm_proto_motion_timeout_ms(0, worst, p->scale, p->reply_ms), "CLOSE");
  return finish_move(p, code, known ? from : NULL, NULL, "@CLOSE", res);
}

tm_proto_status tm_proto_run(tm_proto *p, int start, int timeout_ms, tm_proto_result *res)
{
  int32_t from[TM_NMOTORS];
  int known = tm_proto_registers(p, from);
  int code = start > 0 ? motion_cmd(p, "@RUN", timeout_ms, "RUN %d", start)
                       : motion_cmd(p, "@RUN", timeout_ms, "RUN");
  return finish_move(p, code, known ? from : NULL, NULL, "@RUN", res);
}

/* A command without motion: its reply code, or -1 with the fault. */
static int simple_cmd(tm_proto *p, const char *what, const char *fmt, ...)
  __attribute__((format(printf, 3, 4)));
static int simple_cmd(tm_proto *p, const char *what, const char *fmt, ...)
{
  char buf[TM_LINE_MAX];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  exchange_begin(p);
  if (send_cmd(p, 1, "%s", buf) < 0) return -1;
  int code = get_status(p, what, p->reply_ms);
  if (code >= 0 && p->nnoise > 0) return noise_fail(p, "before", what);
  return code;
}

int tm_proto_reset(tm_proto *p)
{
  int code = simple_cmd(p, "@RESET", "RESET");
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
  int code = simple_cmd(p, "@SET", "SET");
  p->reg_known = 0;                            /* the pendant may move it */
  return code;
}

int tm_proto_arm(tm_proto *p, char c)
{
  int code;
  if (!isgraph((unsigned char)c)) return fail(p, TM_FAULT_LINE, "@ARM: bad character");
  code = simple_cmd(p, "@ARM", "ARM %c", c);
  if (code == 1) p->ch = c;
  return code;
}

int tm_proto_qwrite(tm_proto *p, int n, const int16_t w[TM_PROG_WORDS])
{
  return simple_cmd(p, "@QWRITE", "QWRITE %d,%d,%d,%d,%d,%d,%d,%d", n, w[0], w[1], w[2],
                    w[3], w[4], w[5], w[6]);
}

int tm_proto_qdump(tm_proto *p, int16_t prog[TM_PROG_STEPS][TM_PROG_WORDS])
{
  char line[TM_LINE_MAX], esc[64];
  long v[1 + TM_PROG_WORDS];
  int code, n = 0;
  if ((code = simple_cmd(p, "@QDUMP", "QDUMP")) != 1)
    return code < 0 ? -1 : fail(p, TM_FAULT_GARBLED, "reply %d to @QDUMP", code);
  memset(prog, 0, sizeof(int16_t) * TM_PROG_STEPS * TM_PROG_WORDS);
  while (n < TM_PROG_STEPS) {
    if (get_line(p, line, sizeof line, now_ms() + p->reply_ms, "@QDUMP", p->reply_ms) < 0) {
      if (p->fault == TM_FAULT_TIMEOUT)
        fail(p, TM_FAULT_TIMEOUT, "no step %d of @QDUMP within %d ms", n, p->reply_ms);
      return -1;
    }
    if (tm_proto_parse_ints(line, v, 1 + TM_PROG_WORDS) != 1 + TM_PROG_WORDS || v[0] != n) {
      escape(esc, sizeof esc, line, strlen(line));
      return fail(p, TM_FAULT_GARBLED, "step %d of @QDUMP: \"%s\"", n, esc);
    }
    for (int k = 0; k < TM_PROG_WORDS; k++) {
      if (v[1 + k] < INT16_MIN || v[1 + k] > UINT16_MAX)
        return fail(p, TM_FAULT_GARBLED, "step %d of @QDUMP: word out of range", n);
      prog[n][k] = (int16_t)(uint16_t)(v[1 + k] & 0xFFFF);
    }
    n++;
  }
  if (p->nnoise > 0) return noise_fail(p, "in", "@QDUMP");
  return n;
}
