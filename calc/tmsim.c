/*
** tmsim.c: a TeachMover on a pseudo-terminal, for tests and for running
** the RVG system without an arm.
**
**   tmsim [--link PATH] [--speed-factor F] [--log FILE]
**         [--object W | --object-file FILE] [--quiet]
**
** tmsim opens a pty, prints the slave's name on stdout (and makes PATH a
** symlink to it), and answers the TeachMover command set on it; the
** controller itself is tmsim_arm.c.  This file is only the I/O around it:
** the pty, the clock (a move takes as long as the real arm would at that
** speed, times F; default F = 0.01 so tests run fast), the log (--log FILE:
** one time-stamped line per command received), and the signals:
**
**   SIGUSR1          the STOP key: the move in flight ends where it is, reply 2
**   SIGTERM, SIGINT  quit (the pty closes: a client sees a hangup)
**
** Object widths: @CLOSE closes until the fingers meet an object as wide as
** the one between them.  --object W says an object W inches wide is there;
** --object-file FILE is read at every @CLOSE (a number in inches; missing
** or empty file: nothing there), so a test can change it while tmsim runs.
** With neither, @CLOSE closes fully.
**
** tmsim keeps the slave side open itself, so a client may close the port
** and open it again (robot_connect after a failure) without losing the arm.
*/
#include "tmsim_arm.h"

#include <errno.h>
#include <fcntl.h>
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

typedef struct tmsim {
  tmsim_arm arm;               /* the simulated controller */
  tmsim_motion m;              /* the move in flight, if any */
  int master;                  /* pty master: our side of the wire */
  int slave;                   /* pty slave, held open across clients */
  char name[128];              /* slave path, e.g. /dev/pts/3 */
  const char *link;            /* --link symlink, or NULL */
  double factor;               /* --speed-factor */
  FILE *log;                   /* --log, or NULL */
  const char *object_file;     /* --object-file, or NULL */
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

static void send_reply(tmsim *t, const char *s)
{
  size_t n = strlen(s), done = 0;
  while (done < n) {
    ssize_t w = write(t->master, s + done, n - done);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && errno == EAGAIN) { poll(&(struct pollfd){ t->master, POLLOUT, 0 }, 1, 100); continue; }
    if (w < 0) return;                           /* nobody listening */
    done += (size_t)w;
  }
}

static void read_object_file(tmsim *t)
{
  FILE *f;
  double w;
  if (t->object_file == NULL) return;
  t->arm.object_in = -1;
  if ((f = fopen(t->object_file, "r")) == NULL) return;
  if (fscanf(f, "%lf", &w) == 1 && w >= 0) t->arm.object_in = w;
  fclose(f);
}

/* One complete command line. */
static void handle_line(tmsim *t, const char *line)
{
  static char reply[TMSIM_REPLY_MAX];
  logf_(t, "", line);
  if (strncmp(line + 1, "CLOSE", 5) == 0) read_object_file(t);
  if (tmsim_arm_command(&t->arm, line, reply, sizeof reply, &t->m) == 0) {
    send_reply(t, reply);
    return;
  }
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
  fprintf(stderr, "usage: tmsim [--link PATH] [--speed-factor F] [--log FILE]\n"
                  "             [--object W | --object-file FILE] [--quiet]\n");
  return 2;
}

int main(int argc, char **argv)
{
  static tmsim t;
  struct termios tio;
  struct sigaction sa;
  int quiet = 0, rc;

  tmsim_arm_init(&t.arm);
  t.factor = 0.01;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    if (strcmp(a, "--link") == 0 && v) { t.link = v; i++; }
    else if (strcmp(a, "--speed-factor") == 0 && v) { t.factor = atof(v); i++; }
    else if (strcmp(a, "--object") == 0 && v) { t.arm.object_in = atof(v); i++; }
    else if (strcmp(a, "--object-file") == 0 && v) { t.object_file = v; i++; }
    else if (strcmp(a, "--log") == 0 && v) {
      if ((t.log = fopen(v, "a")) == NULL) { perror(v); return 1; }
      i++;
    } else if (strcmp(a, "--quiet") == 0) quiet = 1;
    else return usage();
  }
  if (t.factor < 0) return usage();

  if (openpty(&t.master, &t.slave, t.name, NULL, NULL) < 0) {
    perror("tmsim: openpty");
    return 1;
  }
  if (tcgetattr(t.slave, &tio) == 0) {
    cfmakeraw(&tio);
    cfsetispeed(&tio, B9600);
    cfsetospeed(&tio, B9600);
    tcsetattr(t.slave, TCSANOW, &tio);
  }
  fcntl(t.master, F_SETFL, fcntl(t.master, F_GETFL) | O_NONBLOCK);
  chmod(t.name, 0666);
  if (t.link) {
    struct stat st;
    if (lstat(t.link, &st) == 0 && S_ISLNK(st.st_mode)) unlink(t.link);
    if (symlink(t.name, t.link) < 0) {
      fprintf(stderr, "tmsim: symlink %s: %s\n", t.link, strerror(errno));
      return 1;
    }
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

  rc = run(&t);

  logf_(&t, "# ", "quit");
  if (t.link) unlink(t.link);
  close(t.master);
  close(t.slave);
  if (t.log) fclose(t.log);
  return rc;
}
