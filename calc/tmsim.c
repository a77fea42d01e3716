/*
** tmsim.c: a TeachMover on a pseudo-terminal, for tests and for running
** the RVG system without an arm.
**
**   tmsim [--link PATH] [--speed-factor F | --instant] [--log FILE]
**         [--object W | --object-file FILE] [--fault-file FILE]
**         [--state FILE] [--quiet]
**
** tmsim opens a pty, prints the slave's name on stdout (and makes PATH a
** symlink to it), and answers the TeachMover command set on it; the
** controller itself is tmsim_arm.c.  This file is only the I/O around it:
** the pty, the clock (a move takes as long as the real arm would at that
** speed, times F, 0 < F <= 1000; default F = 0.01 so tests run fast;
** --instant: no time at all), the log (--log FILE: one time-stamped line
** per command received), and the signals:
**
**   SIGUSR1          the STOP key: the move in flight ends where it is, reply 2
**   SIGTERM, SIGINT  quit (the pty closes: a client sees a hangup)
**
** --link PATH is refused if PATH exists (a file, a directory, a symlink,
** even a dangling one): tmsim never deletes what it did not create.  On
** exit it removes the link only if it is still its own symlink to its pty.
**
** Object widths: @CLOSE closes until the fingers meet an object as wide as
** the one between them.  --object W says an object W inches wide (0..3) is
** there; --object-file FILE is read at every @CLOSE (a number in inches,
** 0..3; missing, empty or not a number: nothing there), so a test can
** change it while tmsim runs.  With neither, @CLOSE closes fully.
**
** Fault injection, for tests (docs/calc.md, the fault table): --fault-file
** FILE is read at every motion command (@STEP, @CLOSE, @RUN).  One line,
**
**   ID KIND [ARG] [after N]
**
** arms fault KIND for the motion command after the next N (default 0); a
** new ID arms a new fault, the same ID is not fired twice.  KIND is one of
**
**   silent [N]   that command and the N-1 after it get no reply and do nothing
**   mute         it is carried out, its reply withheld
**   garbage      its reply replaced by bytes that are no status line
**   partial      only the first byte of its reply, no CR
**   split [MS]   its reply a byte at a time, MS ms apart (default 20): no fault
**   duplicate    its reply sent twice
**   early        a "1" when the move starts, and its real reply at the end
**   noise        its reply, then stray bytes on the line
**   stop [K]     the STOP key K half-steps into the move (default half way)
**   limit [K]    the move ends K half-steps in with reply 0, as at a joint limit
**   restart      the controller restarts as the command arrives: registers
**                and memory zero, no reply
**   hangup       the line closes as the command arrives; tmsim opens a new
**                pty and points its --link at it (a cable pulled and put back)
**
** --state FILE is rewritten (atomically) with the six registers,
** "J1 J2 J3 J4 J5 J6", before every reply and after every fault: what the
** arm really holds, for a test to compare with what the host believes.
**
** tmsim keeps the slave side open itself, so a client may close the port
** and open it again (robot_connect after a failure) without losing the arm.
*/
#include "tmsim_arm.h"

#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

/* Injectable faults (--fault-file), in the order of the usage text. */
typedef enum fault_kind {
  F_NONE = 0, F_SILENT, F_MUTE, F_GARBAGE, F_PARTIAL, F_SPLIT, F_DUPLICATE,
  F_EARLY, F_NOISE, F_STOP, F_LIMIT, F_RESTART, F_HANGUP
} fault_kind;

static const char *const fault_words[] = {
  "none", "silent", "mute", "garbage", "partial", "split", "duplicate",
  "early", "noise", "stop", "limit", "restart", "hangup"
};

typedef struct tmsim_fault {
  fault_kind kind;             /* what, F_NONE if nothing is armed */
  long arg;                    /* its number, -1 for the default */
  long skip;                   /* motion commands to let pass first */
} tmsim_fault;

typedef struct tmsim {
  tmsim_arm arm;               /* the simulated controller */
  tmsim_motion m;              /* the move in flight, if any */
  int master;                  /* pty master: our side of the wire */
  int slave;                   /* pty slave, held open across clients */
  char name[128];              /* slave path, e.g. /dev/pts/3 */
  const char *link;            /* --link symlink, or NULL */
  int own_link;                /* 1 while the link is ours */
  double factor;               /* --speed-factor; 0 with --instant */
  FILE *log;                   /* --log, or NULL */
  const char *object_file;     /* --object-file, or NULL */
  const char *fault_file;      /* --fault-file, or NULL */
  const char *state_file;      /* --state, or NULL */
  char fault_id[64];           /* ID of the last fault read from the file */
  tmsim_fault armed;           /* the fault waiting for its command */
  tmsim_fault shaping;         /* the fault shaping the reply in hand */
  long silent;                 /* commands still to ignore */
  char line[256];              /* command being received */
  size_t nline;                /* its length so far */
  char pend[4096];             /* bytes received while a move is in flight */
  size_t npend;                /* how many */
} tmsim;

static volatile sig_atomic_t stop_key, quit;

static void on_usr1(int sig) { (void)sig; stop_key = 1; }
static void on_quit(int sig) { (void)sig; quit = 1; }

static double now_ms(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static void logf_(tmsim *t, const char *what, const char *text)
{
  struct timespec ts;
  struct tm tm;
  char stamp[32];
  if (t->log == NULL) return;
  clock_gettime(CLOCK_REALTIME, &ts);
  gmtime_r(&ts.tv_sec, &tm);
  strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &tm);
  fprintf(t->log, "%s.%03ldZ %s%s\n", stamp, ts.tv_nsec / 1000000, what, text);
  fflush(t->log);
}

static void send_bytes(tmsim *t, const char *s, size_t n)
{
  size_t done = 0;
  while (done < n) {
    ssize_t w = write(t->master, s + done, n - done);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && errno == EAGAIN) { poll(&(struct pollfd){ t->master, POLLOUT, 0 }, 1, 100); continue; }
    if (w < 0) return;                           /* nobody listening */
    done += (size_t)w;
  }
}

/* --state: the registers, written to FILE.tmp and renamed over FILE. */
static void write_state(tmsim *t)
{
  char tmp[PATH_MAX];
  FILE *f;
  const int32_t *r = t->arm.reg;
  if (t->state_file == NULL) return;
  if ((size_t)snprintf(tmp, sizeof tmp, "%s.tmp", t->state_file) >= sizeof tmp) return;
  if ((f = fopen(tmp, "w")) == NULL) { logf_(t, "# state: cannot write ", tmp); return; }
  fprintf(f, "%d %d %d %d %d %d\n", r[0], r[1], r[2], r[3], r[4], r[5]);
  if (fclose(f) != 0 || rename(tmp, t->state_file) != 0)
    logf_(t, "# state: cannot write ", t->state_file);
}

/* The reply to the command in hand, shaped by an injected fault. */
static void send_reply(tmsim *t, const char *s)
{
  size_t n = strlen(s);
  tmsim_fault f = t->shaping;
  t->shaping.kind = F_NONE;
  write_state(t);
  switch (f.kind) {
  case F_MUTE: logf_(t, "# fault: ", "reply withheld"); return;
  case F_GARBAGE: send_bytes(t, "\x7f?E\r", 4); return;
  case F_PARTIAL: send_bytes(t, s, n ? 1 : 0); return;
  case F_DUPLICATE: send_bytes(t, s, n); send_bytes(t, s, n); return;
  case F_NOISE: send_bytes(t, s, n); send_bytes(t, "\x15\xfe\x80", 3); return;
  case F_SPLIT:
    for (size_t i = 0; i < n; i++) {
      send_bytes(t, s + i, 1);
      if (i + 1 < n) usleep((useconds_t)(f.arg < 0 ? 20 : f.arg) * 1000);
    }
    return;
  default: send_bytes(t, s, n); return;
  }
}

/* Strict width in inches, 0..3, from the first line of FILE; -1: none. */
static double read_width(const char *file)
{
  char buf[64];
  double w;
  FILE *f = fopen(file, "r");
  size_t n;
  if (f == NULL) return -1;
  n = fread(buf, 1, sizeof buf - 1, f);
  fclose(f);
  buf[n] = '\0';
  while (n > 0 && isspace((unsigned char)buf[n - 1])) buf[--n] = '\0';
  return tm_parse_double(buf, 0, 3, &w) == 0 ? w : -1;
}

static void read_object_file(tmsim *t)
{
  if (t->object_file) t->arm.object_in = read_width(t->object_file);
}

/* --fault-file: arm the fault it names if its ID is new. */
static void read_fault_file(tmsim *t)
{
  char buf[160], *tok[8], *save = NULL;
  long arg = -1, skip = 0;
  int n = 0, k, i = 2, ok = 1;
  FILE *f;
  if (t->fault_file == NULL || (f = fopen(t->fault_file, "r")) == NULL) return;
  if (fgets(buf, sizeof buf, f) == NULL) buf[0] = '\0';
  fclose(f);
  buf[strcspn(buf, "\n")] = '\0';
  for (char *w = strtok_r(buf, " \t", &save); w && n < 8; w = strtok_r(NULL, " \t", &save))
    tok[n++] = w;
  if (n < 2 || strcmp(tok[0], t->fault_id) == 0) return;
  snprintf(t->fault_id, sizeof t->fault_id, "%s", tok[0]);
  for (k = F_SILENT; k <= F_HANGUP; k++)
    if (strcmp(tok[1], fault_words[k]) == 0) break;
  if (k > F_HANGUP) ok = 0;
  if (ok && i < n && strcmp(tok[i], "after") != 0)
    ok = tm_parse_long(tok[i++], 0, 1000000, &arg) == 0;
  if (ok && i < n)
    ok = strcmp(tok[i], "after") == 0 && i + 2 == n &&
         tm_parse_long(tok[i + 1], 0, 1000000, &skip) == 0;
  if (!ok) {
    logf_(t, "# fault file: not understood: ", tok[1]);
    return;
  }
  t->armed = (tmsim_fault){ (fault_kind)k, arg, skip };
  logf_(t, "# fault armed: ", tok[1]);
}

/* The fault for this command, if it is a motion command and one is due. */
static tmsim_fault due_fault(tmsim *t, const char *line)
{
  tmsim_fault none = { F_NONE, -1, 0 }, f;
  char word[8];
  size_t k = 0;
  if (line[0] != t->arm.ch) return none;
  for (const char *s = line + 1; isalpha((unsigned char)*s) && k + 1 < sizeof word; s++)
    word[k++] = (char)toupper((unsigned char)*s);
  word[k] = '\0';
  if (strcmp(word, "STEP") && strcmp(word, "CLOSE") && strcmp(word, "RUN")) return none;
  read_fault_file(t);
  if (t->armed.kind == F_NONE) return none;
  if (t->armed.skip > 0) { t->armed.skip--; return none; }
  f = t->armed;
  t->armed.kind = F_NONE;
  logf_(t, "# fault: ", fault_words[f.kind]);
  return f;
}

/* The pty, raw at 9600 baud, and the link to it. */
static int open_line(tmsim *t)
{
  struct termios tio;
  if (openpty(&t->master, &t->slave, t->name, NULL, NULL) < 0) {
    perror("tmsim: openpty");
    return -1;
  }
  if (tcgetattr(t->slave, &tio) == 0) {
    cfmakeraw(&tio);
    cfsetispeed(&tio, B9600);
    cfsetospeed(&tio, B9600);
    tcsetattr(t->slave, TCSANOW, &tio);
  }
  fcntl(t->master, F_SETFL, fcntl(t->master, F_GETFL) | O_NONBLOCK);
  chmod(t->name, 0666);
  return 0;
}

/* Is the link still our symlink to the pty OLD? */
static int link_is_ours(const tmsim *t, const char *old)
{
  char target[sizeof t->name];
  struct stat st;
  ssize_t n;
  if (!t->link || !t->own_link || lstat(t->link, &st) < 0 || !S_ISLNK(st.st_mode)) return 0;
  n = readlink(t->link, target, sizeof target - 1);
  if (n < 0) return 0;
  target[n] = '\0';
  return strcmp(target, old) == 0;
}

/* The injected hangup: a new line first, our link pointed at it, and only
** then the old line closed, so a client that sees the hangup and reopens
** the link finds the new line. */
static void hang_up(tmsim *t)
{
  char old[sizeof t->name], tmp[PATH_MAX];
  int master = t->master, slave = t->slave;
  snprintf(old, sizeof old, "%s", t->name);
  t->nline = t->npend = 0;
  memset(&t->m, 0, sizeof t->m);
  if (open_line(t) < 0) { quit = 1; return; }
  if (link_is_ours(t, old) &&
      (size_t)snprintf(tmp, sizeof tmp, "%s.tmsim-%d", t->link, (int)getpid()) < sizeof tmp &&
      symlink(t->name, tmp) == 0) {
    if (rename(tmp, t->link) != 0) { unlink(tmp); t->own_link = 0; }
  } else if (t->link) {
    t->own_link = 0;
  }
  close(master);
  close(slave);
  logf_(t, "# fault: line closed; the new line is ", t->name);
  printf("%s\n", t->name);
  fflush(stdout);
}

/* The injected restart: the controller comes back at zero, as at power-on. */
static void restart(tmsim *t)
{
  double object = t->arm.object_in;
  tmsim_arm_init(&t->arm);
  t->arm.object_in = object;
  memset(&t->m, 0, sizeof t->m);
  t->npend = 0;
  write_state(t);
  logf_(t, "# fault: ", "controller restart");
}

/* One complete command line. */
static void handle_line(tmsim *t, const char *line)
{
  static char reply[TMSIM_REPLY_MAX];
  tmsim_fault f;
  logf_(t, "", line);
  if (t->silent > 0) {
    t->silent--;
    logf_(t, "# fault: ", "silent");
    return;
  }
  f = due_fault(t, line);
  switch (f.kind) {
  case F_SILENT: t->silent = (f.arg < 1 ? 1 : f.arg) - 1; write_state(t); return;
  case F_RESTART: restart(t); return;
  case F_HANGUP: write_state(t); hang_up(t); return;
  case F_STOP: case F_LIMIT: t->shaping.kind = F_NONE; break;
  default: t->shaping = f; break;
  }
  if (strncmp(line + 1, "CLOSE", 5) == 0) read_object_file(t);
  if (tmsim_arm_command(&t->arm, line, reply, sizeof reply, &t->m) == 0) {
    send_reply(t, reply);
    return;
  }
  if (f.kind == F_STOP) tmsim_arm_cut(&t->m, f.arg, 2);
  if (f.kind == F_LIMIT) tmsim_arm_cut(&t->m, f.arg, 0);
  if (f.kind == F_EARLY) send_bytes(t, "1\r", 2);
  stop_key = 0;                                  /* a STOP before the move is stale */
}

/* Feed received bytes; stops at the start of a move, keeping the rest. */
static void feed(tmsim *t, const char *buf, size_t n)
{
  size_t i = 0;
  while (i < n && !t->m.active) {
    char c = buf[i++];
    if (c == '\r' || c == '\n') {
      t->line[t->nline] = '\0';
      t->nline = 0;
      if (t->line[0]) handle_line(t, t->line);
    } else if (t->nline + 1 < sizeof t->line) {
      t->line[t->nline++] = c;
    }
  }
  if (i < n && t->npend + (n - i) <= sizeof t->pend) {
    memmove(t->pend + t->npend, buf + i, n - i);
    t->npend += n - i;
  }
}

static void finish_motion(tmsim *t)
{
  char reply[16];
  tmsim_arm_motion_reply(&t->m, reply, sizeof reply);
  if (t->m.result == 0) logf_(t, "# limit: ", t->m.why);
  send_reply(t, reply);
  if (t->npend) {                                /* commands that came meanwhile */
    char copy[sizeof t->pend];
    size_t n = t->npend;
    memcpy(copy, t->pend, n);
    t->npend = 0;
    feed(t, copy, n);
  }
}

static int run(tmsim *t)
{
  double last = now_ms();
  while (!quit) {
    int timeout = -1;
    if (t->m.active) {
      double ms = tmsim_arm_next_ms(&t->m) * t->factor;
      timeout = ms < 1 ? (ms > 0 ? 1 : 0) : (int)ms;
    }
    struct pollfd p = { t->master, POLLIN, 0 };
    int r = poll(&p, 1, timeout);
    if (r < 0 && errno != EINTR) { perror("tmsim: poll"); return 1; }
    double now = now_ms();
    if (t->m.active) {
      if (stop_key) {
        stop_key = 0;
        logf_(t, "# ", "STOP key");
        tmsim_arm_stop(&t->arm, &t->m);
      } else {
        tmsim_arm_advance(&t->arm, &t->m,
                          t->factor > 0 ? (now - last) / t->factor : 1e12);
      }
      if (!t->m.active) finish_motion(t);
    } else if (stop_key) {
      stop_key = 0;
      t->arm.last_key = 7;
      logf_(t, "# ", "STOP key (no move in flight)");
    }
    last = now;
    if (r > 0 && (p.revents & POLLIN)) {
      char buf[512];
      ssize_t n = read(t->master, buf, sizeof buf);
      if (n > 0) {
        if (t->m.active) {
          if (t->npend + (size_t)n <= sizeof t->pend) {
            memcpy(t->pend + t->npend, buf, (size_t)n);
            t->npend += (size_t)n;
          }
        } else {
          feed(t, buf, (size_t)n);
          last = now_ms();
        }
      }
    } else if (r > 0 && (p.revents & (POLLHUP | POLLERR))) {
      usleep(10000);                             /* no client; we hold the slave */
    }
  }
  return 0;
}

static int usage(void)
{
  fprintf(stderr, "usage: tmsim [--link PATH] [--speed-factor F | --instant] [--log FILE]\n"
                  "             [--object W | --object-file FILE] [--fault-file FILE]\n"
                  "             [--state FILE] [--quiet]\n"
                  "F: 0 < F <= 1000 (default 0.01); W: inches, 0..3\n");
  return 2;
}

static int bad_value(const char *opt, const char *v, const char *want)
{
  fprintf(stderr, "tmsim: %s \"%.40s\" is not %s\n", opt, v, want);
  return 2;
}

int main(int argc, char **argv)
{
  static tmsim t;
  struct sigaction sa;
  struct stat st;
  int quiet = 0, rc;

  tmsim_arm_init(&t.arm);
  t.factor = 0.01;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    int takes = strcmp(a, "--link") == 0 || strcmp(a, "--speed-factor") == 0 ||
                strcmp(a, "--object") == 0 || strcmp(a, "--object-file") == 0 ||
                strcmp(a, "--fault-file") == 0 || strcmp(a, "--state") == 0 ||
                strcmp(a, "--log") == 0;
    if (takes && v == NULL) return usage();
    if (takes) i++;
    if (strcmp(a, "--link") == 0) t.link = v;
    else if (strcmp(a, "--speed-factor") == 0) {
      if (tm_parse_double(v, 0, 1000, &t.factor) < 0 || !(t.factor > 0))
        return bad_value(a, v, "a number with 0 < F <= 1000 (--instant: no time)");
    } else if (strcmp(a, "--instant") == 0) t.factor = 0;
    else if (strcmp(a, "--object") == 0) {
      if (tm_parse_double(v, 0, 3, &t.arm.object_in) < 0)
        return bad_value(a, v, "a width in inches, 0..3");
    } else if (strcmp(a, "--object-file") == 0) t.object_file = v;
    else if (strcmp(a, "--fault-file") == 0) t.fault_file = v;
    else if (strcmp(a, "--state") == 0) t.state_file = v;
    else if (strcmp(a, "--log") == 0) {
      if (t.log) fclose(t.log);
      if ((t.log = fopen(v, "a")) == NULL) { perror(v); return 1; }
    } else if (strcmp(a, "--quiet") == 0) quiet = 1;
    else return usage();
  }
  if (t.link && lstat(t.link, &st) == 0) {
    fprintf(stderr, "tmsim: --link %s: it already exists; not replaced "
                    "(remove it yourself, or name another path)\n", t.link);
    return 1;
  }

  if (open_line(&t) < 0) return 1;
  if (t.link) {
    if (symlink(t.name, t.link) < 0) {
      fprintf(stderr, "tmsim: symlink %s: %s\n", t.link, strerror(errno));
      return 1;
    }
    t.own_link = 1;
  }

  memset(&sa, 0, sizeof sa);
  sigemptyset(&sa.sa_mask);
  sa.sa_handler = on_usr1;
  sigaction(SIGUSR1, &sa, NULL);
  sa.sa_handler = on_quit;
  sigaction(SIGTERM, &sa, NULL);
  sigaction(SIGINT, &sa, NULL);
  signal(SIGPIPE, SIG_IGN);

  printf("%s\n", t.name);
  fflush(stdout);
  if (!quiet) fprintf(stderr, "tmsim: TeachMover on %s (speed factor %g)\n", t.name, t.factor);
  logf_(&t, "# tmsim on ", t.name);
  write_state(&t);

  rc = run(&t);

  logf_(&t, "# ", "quit");
  if (link_is_ours(&t, t.name)) unlink(t.link);
  close(t.master);
  close(t.slave);
  if (t.log) fclose(t.log);
  return rc;
}
