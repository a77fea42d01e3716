/*
** tmsim.c: a TeachMover on a pseudo-terminal, for tests and for running
** the RVG system without an arm.
**
**   tmsim [--link PATH] [--speed-factor F | --instant] [--log FILE]
**         [--object W | --object-file FILE] [--state FILE]
**         [--fault SPEC]... [--fault-file FILE] [--quiet]
**   tmsim --help | --version
**
** tmsim opens a pty, prints the slave's name on stdout (and makes PATH a
** symlink to it), and answers the TeachMover command set on it; the
** controller itself is tmsim_arm.c.  This file is only the I/O around it:
** the pty, the clock (a move takes as long as the real arm would at that
** speed, times F, 0 < F <= 1000; default F = 0.01 so tests run fast;
** --instant: no time at all), the log (--log FILE: one time-stamped line
** per command received, "# ..." lines for events), and the signals:
**
**   SIGUSR1          the STOP key: the move in flight ends where it is, reply 2
**   SIGTERM, SIGINT  quit (the pty closes: a client sees a hangup)
**
** The signals are blocked except while tmsim waits in ppoll(), so one that
** comes just before the wait is not left pending until the next half-step.
** Once a move has started, tmsim logs "# move: N half-steps"; a SIGUSR1
** sent after that line appeared is sure to find the move in flight (until
** it ends), which is how a test presses the key without a race.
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
** Fault injection, for tests (docs/calc.md, the fault table), two ways:
**
**   --fault KIND[=ARG]@N    (repeatable) a script fixed at start: fault KIND
**                           at command N, counting every command line tmsim
**                           receives from 1 (at most one fault per command)
**   --fault-file FILE       read at every motion command (@STEP, @CLOSE,
**                           @RUN); one line, "ID KIND [ARG] [after N]", arms
**                           KIND for the motion command after the next N
**                           (default 0); a new ID arms a new fault, the same
**                           ID is not fired twice
**
** KIND is one of (ARG and its default in brackets)
**
**   silent [C]    that command and the C-1 after it get no reply and do
**                 nothing (--fault: default every one from N on; file: 1)
**   mute          it is carried out, its reply withheld
**   garbage       its reply replaced by bytes that are no status line
**   garble [B]    byte B (1 = the first) of its reply replaced by '?'
**   partial       only the first byte of its reply, no CR
**   split [MS]    its reply a byte at a time, MS ms apart (default 20): no fault
**   duplicate     its reply twice, in one write
**   early         a "1" when the move starts, and its real reply at the end
**   noise [WHERE] three noise bytes, in one write with its reply: after it
**                 (after, the default) or in front of it (before); or in
**                 front of the next reply tmsim sends (next)
**   stop [K]      the STOP key K half-steps into the move (default half
**                 way); at a command that is no motion, the key alone
**   limit [K]     the move ends K half-steps in with reply 0, as at a joint limit
**   restart       the controller restarts as the command arrives: registers
**                 and memory zero, no reply
**   hangup [K]    the line closes as the command arrives (not carried out);
**                 with K, K half-steps into its move, which runs on to its
**                 end (its reply lost with the line).  tmsim opens a new pty
**                 and points its --link at it (a cable pulled and put back)
**
** Every fault is tied to a command, never to a time, and each reply a fault
** shapes leaves in one write, so what the host receives does not depend on
** how the two processes are scheduled.
**
** --state FILE is rewritten (atomically) with the six registers,
** "J1 J2 J3 J4 J5 J6", before every reply and after every fault: what the
** arm really holds, for a test to compare with what the host believes.
**
** tmsim keeps the slave side open itself, so a client may close the port
** and open it again (robot_connect after a failure) without losing the arm.
**
** Exit status: 0 quit on a signal; 1 a failure (no pty, --link exists, a
** file that cannot be opened); 2 bad usage.
*/
#include "tmsim_arm.h"
#include "rvg_cli.h"

#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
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

#ifndef RVG_VERSION
#error "RVG_VERSION is not defined: build with calc/Makefile, which passes it"
#endif

#define SCRIPT_MAX 64           /* --fault options at most */
#define SPEC_MAX   1000000L     /* largest command number, ARG or half-step count */

/* Injectable faults, in the order of the usage text. */
typedef enum fault_kind {
  F_NONE = 0, F_SILENT, F_MUTE, F_GARBAGE, F_GARBLE, F_PARTIAL, F_SPLIT, F_DUPLICATE,
  F_EARLY, F_NOISE, F_STOP, F_LIMIT, F_RESTART, F_HANGUP
} fault_kind;

/* Where F_NOISE puts its bytes (its ARG). */
enum { NOISE_AFTER = 0, NOISE_BEFORE = 1, NOISE_NEXT = 2 };

static const struct fault_word {
  const char *name;             /* the word in a SPEC or a fault file */
  long lo, hi;                  /* range of its ARG; lo > hi: it takes none */
  const char *what;             /* what ARG is, for a message */
} fault_words[] = {
  [F_NONE]      = { "none", 1, 0, NULL },
  [F_SILENT]    = { "silent", 1, SPEC_MAX, "a number of commands" },
  [F_MUTE]      = { "mute", 1, 0, NULL },
  [F_GARBAGE]   = { "garbage", 1, 0, NULL },
  [F_GARBLE]    = { "garble", 1, SPEC_MAX, "a byte number (1 = the first)" },
  [F_PARTIAL]   = { "partial", 1, 0, NULL },
  [F_SPLIT]     = { "split", 0, 10000, "milliseconds" },
  [F_DUPLICATE] = { "duplicate", 1, 0, NULL },
  [F_EARLY]     = { "early", 1, 0, NULL },
  [F_NOISE]     = { "noise", NOISE_AFTER, NOISE_NEXT, "after, before or next" },
  [F_STOP]      = { "stop", 0, SPEC_MAX, "a number of half-steps" },
  [F_LIMIT]     = { "limit", 0, SPEC_MAX, "a number of half-steps" },
  [F_RESTART]   = { "restart", 1, 0, NULL },
  [F_HANGUP]    = { "hangup", 0, SPEC_MAX, "a number of half-steps" },
};

static const char noise_bytes[] = "\x15\xfe\x80";   /* what F_NOISE sends */

typedef struct tmsim_fault {
  fault_kind kind;             /* what, F_NONE if nothing is armed */
  long arg;                    /* its ARG, -1 for the default */
  long skip;                   /* fault file: motion commands to let pass first */
  long at;                     /* --fault: the command it fires at; 0 from the file */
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
  tmsim_fault armed;           /* the file's fault waiting for its command */
  tmsim_fault script[SCRIPT_MAX]; /* --fault: the faults fixed at start */
  int nscript;                 /* how many */
  long ncmd;                   /* command lines received so far */
  tmsim_fault shaping;         /* the fault shaping the reply in hand */
  long silent;                 /* commands still to ignore */
  int noise_owed;              /* noise to send in front of the next reply */
  int reply_lost;              /* the move's reply went with a closed line */
  char line[256];              /* command being received */
  size_t nline;                /* its length so far */
  char pend[4096];             /* bytes received while a move is in flight */
  size_t npend;                /* how many */
} tmsim;

static const char *prog = "tmsim";    /* the name we were invoked by */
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

/* A reply of N bytes leaves in one write, behind the noise owed, if any. */
static void emit(tmsim *t, const char *s, size_t n)
{
  static char buf[2 * TMSIM_REPLY_MAX + sizeof noise_bytes];
  size_t k = 0;
  if (t->noise_owed) {
    memcpy(buf, noise_bytes, sizeof noise_bytes - 1);
    k = sizeof noise_bytes - 1;
    t->noise_owed = 0;
  }
  if (n > sizeof buf - k) n = sizeof buf - k;
  memcpy(buf + k, s, n);
  send_bytes(t, buf, k + n);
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
  static char buf[2 * TMSIM_REPLY_MAX];
  size_t n = strlen(s);
  tmsim_fault f = t->shaping;
  t->shaping.kind = F_NONE;
  write_state(t);
  if (t->reply_lost) {
    t->reply_lost = 0;
    logf_(t, "# ", "move done; its reply was lost with the line");
    return;
  }
  switch (f.kind) {
  case F_MUTE: logf_(t, "# fault: ", "reply withheld"); return;
  case F_GARBAGE: emit(t, "\x7f?E\r", 4); return;
  case F_GARBLE:
    memcpy(buf, s, n);
    if (f.arg <= (long)n) buf[(f.arg < 1 ? 1 : f.arg) - 1] = '?';
    else logf_(t, "# fault: garble: ", "the reply is shorter; sent as it is");
    emit(t, buf, n);
    return;
  case F_PARTIAL: emit(t, s, n ? 1 : 0); return;
  case F_DUPLICATE:
    memcpy(buf, s, n);
    memcpy(buf + n, s, n);
    emit(t, buf, 2 * n);
    return;
  case F_NOISE:
    if (f.arg == NOISE_BEFORE) {
      t->noise_owed = 1;
      emit(t, s, n);
    } else if (f.arg == NOISE_NEXT) {
      emit(t, s, n);
      t->noise_owed = 1;
    } else {
      memcpy(buf, s, n);
      memcpy(buf + n, noise_bytes, sizeof noise_bytes - 1);
      emit(t, buf, n + sizeof noise_bytes - 1);
    }
    return;
  case F_SPLIT:
    if (t->noise_owed) emit(t, "", 0);
    for (size_t i = 0; i < n; i++) {
      send_bytes(t, s + i, 1);
      if (i + 1 < n) usleep((useconds_t)(f.arg < 0 ? 20 : f.arg) * 1000);
    }
    return;
  default: emit(t, s, n); return;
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

/* KIND with its ARG (NULL: none, the default) into F.  0, or -1 and a
** message in WHY.  SILENT_ALL: "silent" without ARG means every command. */
static int parse_fault(const char *kind, const char *arg, int silent_all, tmsim_fault *f,
                       char *why, size_t n)
{
  int k;
  for (k = F_SILENT; k <= F_HANGUP; k++)
    if (strcmp(kind, fault_words[k].name) == 0) break;
  if (k > F_HANGUP) {
    snprintf(why, n, "unknown fault \"%.20s\" (silent, mute, garbage, garble, partial, split, "
             "duplicate, early, noise, stop, limit, restart or hangup)", kind);
    return -1;
  }
  const struct fault_word *w = &fault_words[k];
  *f = (tmsim_fault){ (fault_kind)k, -1, 0, 0 };
  if (arg == NULL) {
    if (k == F_SILENT && silent_all) f->arg = SPEC_MAX * 1000;
    return 0;
  }
  if (w->lo > w->hi) {
    snprintf(why, n, "%s takes no argument", w->name);
    return -1;
  }
  if (k == F_NOISE) {
    static const char *const where[] = { "after", "before", "next" };
    for (int i = 0; i < 3; i++)
      if (strcmp(arg, where[i]) == 0) { f->arg = i; return 0; }
  } else if (tm_parse_long(arg, w->lo, w->hi, &f->arg) == 0) {
    return 0;
  }
  if (k == F_NOISE) snprintf(why, n, "noise's argument \"%.20s\" is not %s", arg, w->what);
  else snprintf(why, n, "%s's argument \"%.20s\" is not %s in %ld..%ld", w->name, arg, w->what,
                w->lo, w->hi);
  return -1;
}

/* --fault SPEC: KIND[=ARG]@N.  0, or -1 and a message in WHY. */
static int parse_spec(const char *spec, tmsim_fault *f, char *why, size_t n)
{
  char kind[24], arg[24];
  const char *at = strrchr(spec, '@'), *eq;
  long cmd;
  if (at == NULL) {
    snprintf(why, n, "no command number (SPEC is KIND[=ARG]@N, e.g. stop=300@2)");
    return -1;
  }
  if (tm_parse_long(at + 1, 1, SPEC_MAX, &cmd) < 0) {
    snprintf(why, n, "command number \"%.20s\" is not an integer in 1..%ld", at + 1, SPEC_MAX);
    return -1;
  }
  eq = memchr(spec, '=', (size_t)(at - spec));
  size_t kl = (size_t)((eq ? eq : at) - spec), al = eq ? (size_t)(at - eq - 1) : 0;
  if (kl >= sizeof kind || al >= sizeof arg) {
    snprintf(why, n, "too long (SPEC is KIND[=ARG]@N)");
    return -1;
  }
  memcpy(kind, spec, kl);
  kind[kl] = '\0';
  if (eq) {
    memcpy(arg, eq + 1, al);
    arg[al] = '\0';
  }
  if (parse_fault(kind, eq ? arg : NULL, 1, f, why, n) < 0) return -1;
  f->at = cmd;
  return 0;
}

/* --fault-file: arm the fault it names if its ID is new. */
static void read_fault_file(tmsim *t)
{
  char buf[160], *tok[8], *save = NULL, why[160];
  long skip = 0;
  int n = 0, i = 2, ok = 1;
  tmsim_fault f;
  FILE *fp;
  if (t->fault_file == NULL || (fp = fopen(t->fault_file, "r")) == NULL) return;
  if (fgets(buf, sizeof buf, fp) == NULL) buf[0] = '\0';
  fclose(fp);
  buf[strcspn(buf, "\n")] = '\0';
  for (char *w = strtok_r(buf, " \t", &save); w && n < 8; w = strtok_r(NULL, " \t", &save))
    tok[n++] = w;
  if (n < 2 || strcmp(tok[0], t->fault_id) == 0) return;
  snprintf(t->fault_id, sizeof t->fault_id, "%s", tok[0]);
  const char *arg = i < n && strcmp(tok[i], "after") != 0 ? tok[i++] : NULL;
  if (i < n)
    ok = strcmp(tok[i], "after") == 0 && i + 2 == n &&
         tm_parse_long(tok[i + 1], 0, SPEC_MAX, &skip) == 0;
  if (!ok || parse_fault(tok[1], arg, 0, &f, why, sizeof why) < 0) {
    logf_(t, "# fault file: not understood: ", tok[1]);
    return;
  }
  f.skip = skip;
  t->armed = f;
  logf_(t, "# fault armed: ", tok[1]);
}

/* Is LINE a motion command (@STEP, @CLOSE, @RUN) for this arm? */
static int is_motion(const tmsim *t, const char *line)
{
  char word[8];
  size_t k = 0;
  if (line[0] != t->arm.ch) return 0;
  for (const char *s = line + 1; isalpha((unsigned char)*s) && k + 1 < sizeof word; s++)
    word[k++] = (char)toupper((unsigned char)*s);
  word[k] = '\0';
  return !strcmp(word, "STEP") || !strcmp(word, "CLOSE") || !strcmp(word, "RUN");
}

/* The fault for this command: the script's for its number, else, for a
** motion command, the fault file's if one is due. */
static tmsim_fault due_fault(tmsim *t, const char *line)
{
  tmsim_fault none = { F_NONE, -1, 0, 0 }, f;
  char what[64];
  for (int i = 0; i < t->nscript; i++)
    if (t->script[i].at == t->ncmd) {
      f = t->script[i];
      snprintf(what, sizeof what, "%s at command %ld", fault_words[f.kind].name, t->ncmd);
      logf_(t, "# fault: ", what);
      return f;
    }
  if (!is_motion(t, line)) return none;
  read_fault_file(t);
  if (t->armed.kind == F_NONE) return none;
  if (t->armed.skip > 0) { t->armed.skip--; return none; }
  f = t->armed;
  t->armed.kind = F_NONE;
  logf_(t, "# fault: ", fault_words[f.kind].name);
  return f;
}

/* The pty, raw at 9600 baud, and the link to it. */
static int open_line(tmsim *t)
{
  struct termios tio;
  if (openpty(&t->master, &t->slave, t->name, NULL, NULL) < 0) {
    fprintf(stderr, "%s: openpty: %s\n", prog, strerror(errno));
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
** the link finds the new line.  MID_MOVE: the move in flight runs on, and
** its reply goes with the old line; else any move is dropped. */
static void hang_up(tmsim *t, int mid_move)
{
  char old[sizeof t->name], tmp[PATH_MAX];
  int master = t->master, slave = t->slave;
  snprintf(old, sizeof old, "%s", t->name);
  t->nline = t->npend = 0;
  t->noise_owed = 0;
  if (mid_move) t->reply_lost = 1;
  else memset(&t->m, 0, sizeof t->m);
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
  char what[64];
  tmsim_fault f;
  int motion = is_motion(t, line);
  t->ncmd++;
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
  case F_HANGUP:
    if (f.arg < 0 || !motion) { write_state(t); hang_up(t, 0); return; }
    t->shaping.kind = F_NONE;
    break;
  case F_STOP:
    t->shaping.kind = F_NONE;
    if (!motion) {                               /* the key alone, as with no move */
      t->arm.last_key = 7;
      logf_(t, "# ", "STOP key (no move in flight)");
    }
    break;
  case F_LIMIT: t->shaping.kind = F_NONE; break;
  default: t->shaping = f; break;
  }
  if (strncmp(line + 1, "CLOSE", 5) == 0) read_object_file(t);
  if (tmsim_arm_command(&t->arm, line, reply, sizeof reply, &t->m) == 0) {
    if (f.kind == F_LIMIT || f.kind == F_EARLY || (motion && (f.kind == F_STOP || f.kind == F_HANGUP)))
      logf_(t, "# fault: ", "no move to act on");
    send_reply(t, reply);
    return;
  }
  if (f.kind == F_STOP) tmsim_arm_cut(&t->m, f.arg, 2);
  if (f.kind == F_LIMIT) tmsim_arm_cut(&t->m, f.arg, 0);
  if (f.kind == F_HANGUP) tmsim_arm_mark(&t->m, f.arg);
  if (f.kind == F_EARLY) emit(t, "1\r", 2);
  stop_key = 0;                                  /* a STOP before the move is stale */
  snprintf(what, sizeof what, "%ld half-steps", t->m.n);
  logf_(t, "# move: ", what);                    /* a SIGUSR1 from now on finds it */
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

/* The main loop.  The signals are blocked outside ppoll (main), which
** unblocks them (UNBLOCKED) only while it waits: a signal that arrives
** between the check of the flags and the wait ends the wait at once. */
static int run(tmsim *t, const sigset_t *unblocked)
{
  double last = now_ms();
  while (!quit) {
    struct timespec ts, *tsp = NULL;
    if (t->m.active) {
      double ms = tmsim_arm_next_ms(&t->m) * t->factor;
      if (ms < 0) ms = 0;
      if (ms > 0 && ms < 1) ms = 1;
      ts.tv_sec = (time_t)(ms / 1000);
      ts.tv_nsec = (long)((ms - (double)ts.tv_sec * 1000) * 1e6);
      if (ts.tv_nsec < 0 || ts.tv_nsec > 999999999) ts.tv_nsec = 0;
      tsp = &ts;
    }
    struct pollfd p = { t->master, POLLIN, 0 };
    int r = ppoll(&p, 1, tsp, unblocked);
    if (r < 0 && errno != EINTR) { fprintf(stderr, "%s: poll: %s\n", prog, strerror(errno)); return 1; }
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
      if (t->m.at_mark) {                        /* hangup=K: K half-steps in */
        t->m.at_mark = 0;
        write_state(t);
        hang_up(t, 1);
        r = 0;                                   /* P was the old line's */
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

/* ---- the command line ------------------------------------------------- */

static const char synopsis[] =
  "usage: %s [--link PATH] [--speed-factor F | --instant] [--log FILE]\n"
  "       %*s [--object W | --object-file FILE] [--state FILE]\n"
  "       %*s [--fault SPEC]... [--fault-file FILE] [--quiet]\n"
  "       %s --help | --version\n";

static void help(void)
{
  int w = (int)strlen(prog);
  printf(synopsis, prog, w, "", w, "", prog);
  printf(
    "A Microbot TeachMover on a pseudo-terminal: prints the pty's name on stdout\n"
    "and answers the TeachMover command set on it until SIGTERM or SIGINT.\n"
    "\n"
    "Options:\n"
    "      --link PATH         make PATH a symlink to the pty (refused if PATH exists)\n"
    "      --speed-factor F    a move takes the real arm's time times F, 0 < F <= 1000\n"
    "                          (default 0.01)\n"
    "      --instant           a move takes no time at all\n"
    "      --log FILE          append every command received to FILE, time-stamped\n"
    "      --object W          an object W inches wide (0..3) is between the fingers\n"
    "      --object-file FILE  read the object's width (inches) from FILE at every @CLOSE\n"
    "      --state FILE        keep the six registers in FILE, rewritten before every reply\n"
    "      --fault SPEC        a fault at a given command (repeatable): see below\n"
    "      --fault-file FILE   read one fault from FILE at every motion command:\n"
    "                          \"ID KIND [ARG] [after N]\"\n"
    "  -q, --quiet             no start-up line on stderr\n"
    "  -h, --help              print this help and exit\n"
    "  -V, --version           print the version and exit\n"
    "\n"
    "SPEC is KIND[=ARG]@N: fault KIND at command N, counting every command line\n"
    "received from 1 (e.g. stop=300@2, mute@3, silent@5).  KIND:\n"
    "  silent[=C]     no reply and nothing done for C commands (default: all from N on)\n"
    "  mute           carried out, its reply dropped\n"
    "  garbage        its reply replaced by \"\\x7f?E\\r\"\n"
    "  garble[=B]     byte B of its reply (default 1, the first) replaced by '?'\n"
    "  partial        only the first byte of its reply, no CR\n"
    "  split[=MS]     its reply a byte at a time, MS ms apart (default 20)\n"
    "  duplicate      its reply twice\n"
    "  early          \"1\" as its move starts, the real reply at the end\n"
    "  noise[=WHERE]  the bytes \\x15\\xfe\\x80 after its reply (after, the default),\n"
    "                 in front of it (before), or in front of the next reply (next)\n"
    "  stop[=K]       the STOP key K half-steps into its move (default half way);\n"
    "                 at a command that is no motion, the key alone\n"
    "  limit[=K]      its move ends K half-steps in with reply 0, as at a joint limit\n"
    "  restart        the controller restarts as it arrives: registers zero, no reply\n"
    "  hangup[=K]     the line closes as it arrives (with K: K half-steps into its\n"
    "                 move, which runs on); a new pty takes its place at --link\n"
    "\n"
    "Signals: SIGUSR1 is the STOP key; SIGTERM and SIGINT quit.\n"
    "Exit status: 0 quit on a signal; 1 a failure (no pty, --link exists, a file\n"
    "that cannot be opened); 2 bad usage.\n");
}

/* Bad usage: PROG: MESSAGE and the --help hint (rvg_cli.h), exit status 2. */
static int usage_error(const char *fmt, const char *a, const char *b)
{
  char msg[512];
  snprintf(msg, sizeof msg, fmt, a, b);
  return rvg_cli_usage_error(prog, "%s", msg);
}

static int bad_value(const char *opt, const char *v, const char *want)
{
  fprintf(stderr, "%s: %s \"%.40s\" is not %s\n", prog, opt, v, want);
  return 2;
}

enum {                          /* long options without a short one */
  O_LINK = 256, O_SPEED, O_INSTANT, O_LOG, O_OBJECT, O_OBJECT_FILE, O_STATE, O_FAULT,
  O_FAULT_FILE
};

static const struct option options[] = {
  { "link", required_argument, NULL, O_LINK },
  { "speed-factor", required_argument, NULL, O_SPEED },
  { "instant", no_argument, NULL, O_INSTANT },
  { "log", required_argument, NULL, O_LOG },
  { "object", required_argument, NULL, O_OBJECT },
  { "object-file", required_argument, NULL, O_OBJECT_FILE },
  { "state", required_argument, NULL, O_STATE },
  { "fault", required_argument, NULL, O_FAULT },
  { "fault-file", required_argument, NULL, O_FAULT_FILE },
  { "quiet", no_argument, NULL, 'q' },
  { "help", no_argument, NULL, 'h' },
  { "version", no_argument, NULL, 'V' },
  { NULL, 0, NULL, 0 }
};

/* The options into T.  -1 to go on, else the exit status. */
static int parse_args(tmsim *t, int argc, char **argv, int *quiet)
{
  const char *log = NULL;
  char why[200];
  int c;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":qhV", options, NULL)) != -1) {
    const char *v = optarg;
    switch (c) {
    case O_LINK: t->link = v; break;
    case O_SPEED:
      if (tm_parse_double(v, 0, 1000, &t->factor) < 0 || !(t->factor > 0))
        return bad_value("--speed-factor", v, "a number with 0 < F <= 1000 (--instant: no time)");
      break;
    case O_INSTANT: t->factor = 0; break;
    case O_LOG: log = v; break;
    case O_OBJECT:
      if (tm_parse_double(v, 0, 3, &t->arm.object_in) < 0)
        return bad_value("--object", v, "a width in inches, 0..3");
      break;
    case O_OBJECT_FILE: t->object_file = v; break;
    case O_STATE: t->state_file = v; break;
    case O_FAULT_FILE: t->fault_file = v; break;
    case O_FAULT: {
      tmsim_fault f;
      if (parse_spec(v, &f, why, sizeof why) < 0)
        return usage_error("--fault \"%.40s\": %s", v, why);
      if (t->nscript == SCRIPT_MAX) return usage_error("--fault \"%.40s\": more than 64 faults%s", v, "");
      for (int i = 0; i < t->nscript; i++)
        if (t->script[i].at == f.at)
          return usage_error("--fault \"%.40s\": that command already has a fault (%s)", v,
                             fault_words[t->script[i].kind].name);
      t->script[t->nscript++] = f;
      break;
    }
    case 'q': *quiet = 1; break;
    case 'h': help(); return fflush(stdout) == 0 ? 0 : 1;
    case 'V': printf("%s (RVG System) %s\n", prog, RVG_VERSION); return fflush(stdout) == 0 ? 0 : 1;
    default: return rvg_cli_bad_option(prog, c, argv, options);
    }
  }
  if (optind < argc) return usage_error("unexpected argument '%.40s'%s", argv[optind], "");
  if (log && (t->log = fopen(log, "a")) == NULL) {
    fprintf(stderr, "%s: --log %s: %s\n", prog, log, strerror(errno));
    return 1;
  }
  return -1;
}

int main(int argc, char **argv)
{
  static tmsim t;
  struct sigaction sa;
  struct stat st;
  sigset_t block, unblocked;
  int quiet = 0, rc;

  prog = rvg_cli_progname(argc > 0 ? argv[0] : NULL, "tmsim");
  tmsim_arm_init(&t.arm);
  t.factor = 0.01;
  if ((rc = parse_args(&t, argc, argv, &quiet)) >= 0) return rc;
  if (t.link && lstat(t.link, &st) == 0) {
    fprintf(stderr, "%s: --link %s: it already exists; not replaced "
                    "(remove it yourself, or name another path)\n", prog, t.link);
    return 1;
  }

  if (open_line(&t) < 0) return 1;
  if (t.link) {
    if (symlink(t.name, t.link) < 0) {
      fprintf(stderr, "%s: symlink %s: %s\n", prog, t.link, strerror(errno));
      return 1;
    }
    t.own_link = 1;
  }

  sigemptyset(&block);
  sigaddset(&block, SIGUSR1);
  sigaddset(&block, SIGTERM);
  sigaddset(&block, SIGINT);
  sigprocmask(SIG_BLOCK, &block, &unblocked);
  sigdelset(&unblocked, SIGUSR1);
  sigdelset(&unblocked, SIGTERM);
  sigdelset(&unblocked, SIGINT);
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
  if (!quiet) fprintf(stderr, "%s: TeachMover on %s (speed factor %g)\n", prog, t.name, t.factor);
  logf_(&t, "# tmsim on ", t.name);
  write_state(&t);

  rc = run(&t, &unblocked);

  logf_(&t, "# ", "quit");
  if (link_is_ours(&t, t.name)) unlink(t.link);
  close(t.master);
  close(t.slave);
  if (t.log) fclose(t.log);
  return rc;
}
