/*
** bench_seam.c -- English line to first @STEP byte, and start-up: rvg against the planner toplevel.
**
** What a user waits for: from the moment an English command line reaches
** rvg's stdin to the first byte of its @STEP on the serial line, and from
** starting rvg to its answer.  The fair baseline is what the user would
** otherwise use, the MIC Planner's own Prolog toplevel (`swipl
** prolog/planner.pl`) given the same motion as a goal (moveArm([X,Y,Z])),
** and for start-up swipl loading the planner and answering the same
** question.  Each client gets a pseudo-terminal pair of the bench's own as
** its port; the bench proxies every byte between that master and a tmsim
** (--speed-factor 0.001) behind it, so it sees the first byte of each
** command itself and stamps it with CLOCK_MONOTONIC; nothing inside rvg or
** the planner is instrumented or changed.  The clients run side by side
** and their trials alternate (rvg, toplevel, rvg, ...), so a machine that
** is busy with something else slows both alike.  A third client, rvg given
** the same goal as a `?-` line, splits rvg's time into the English part
** (parse, Pragma's interpretation and rehearsal) and the planner's.  Each
** request is waited for (rvg's "OK.", the toplevel's "true.") before the
** next; every wait is bounded (10 s), every child is killed and every
** temporary file removed on every way out.
*/
/* _GNU_SOURCE comes from ../config.mk (CSTD). */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#define WAIT_MS   10000              /* limit on any one wait */
#define MAXKIDS   16                 /* children alive at once, at most */
#define MAXFILES  32                 /* temporary files, at most */
#define LINEMAX   4096               /* longest stdout line kept */

static pid_t kids[MAXKIDS];          /* children to kill on the way out; 0 = free */
static char tmpdir[PATH_MAX];        /* our mktemp directory, "" before it exists */
static char files[MAXFILES][PATH_MAX]; /* paths under tmpdir to remove */
static int nfiles;                   /* how many */

/* ---------------------------------------------------------- clean-up */

/* Kill every child still alive (SIGTERM, then SIGKILL after 2 s), remove
** the temporary files and the directory.  Async-signal-safe: it runs from
** atexit and from the signal handlers alike. */
static void cleanup(void)
{
  struct timespec tick = { 0, 20 * 1000 * 1000 };
  for (int i = 0; i < MAXKIDS; i++)
    if (kids[i] > 0) kill(kids[i], SIGTERM);
  for (int round = 0; round < 100; round++) {
    int alive = 0;
    for (int i = 0; i < MAXKIDS; i++)
      if (kids[i] > 0) {
        if (waitpid(kids[i], NULL, WNOHANG) == 0) alive = 1;
        else kids[i] = 0;
      }
    if (!alive) break;
    if (round == 99)
      for (int i = 0; i < MAXKIDS; i++)
        if (kids[i] > 0) { kill(kids[i], SIGKILL); waitpid(kids[i], NULL, 0); kids[i] = 0; }
    nanosleep(&tick, NULL);
  }
  for (int i = 0; i < nfiles; i++) unlink(files[i]);
  nfiles = 0;
  if (tmpdir[0]) rmdir(tmpdir);
  tmpdir[0] = '\0';
}

static void on_signal(int sig)
{
  static const char msg[] = "bench_seam: interrupted or out of time; cleaning up\n";
  ssize_t w = write(2, msg, sizeof msg - 1);
  (void)w;
  cleanup();
  _exit(128 + sig);
}

/* Report a failure and leave (atexit cleans up). */
static void die(const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  fputs("bench_seam: ", stderr);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
  exit(1);
}

/* dir/name into buf (PATH_MAX bytes); dies if it does not fit. */
static char *join(char *buf, const char *dir, const char *name)
{
  if (snprintf(buf, PATH_MAX, "%s/%s", dir, name) >= PATH_MAX) die("path too long: %s/%s", dir, name);
  return buf;
}

/* A path under tmpdir, registered for removal. */
static const char *tmpfile_path(const char *name)
{
  if (nfiles == MAXFILES) die("too many temporary files");
  return join(files[nfiles++], tmpdir, name);
}

static void kid_add(pid_t p)
{
  for (int i = 0; i < MAXKIDS; i++)
    if (kids[i] == 0) { kids[i] = p; return; }
  kill(p, SIGKILL);
  die("too many children");
}

/* Wait up to ms for child p to exit; its status, or -1 (killed) on time-out. */
static int kid_wait(pid_t p, int ms)
{
  struct timespec tick = { 0, 1000 * 1000 };
  int st = 0;
  for (int t = 0; ; t++) {
    pid_t r = waitpid(p, &st, WNOHANG);
    if (r == p || (r < 0 && errno == ECHILD)) break;
    if (t >= ms) { kill(p, SIGKILL); waitpid(p, &st, 0); st = -1; break; }
    nanosleep(&tick, NULL);
  }
  for (int i = 0; i < MAXKIDS; i++)
    if (kids[i] == p) kids[i] = 0;
  return st;
}

/* ----------------------------------------------------------- helpers */

static double now_ms(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static void raw_mode(int fd, const char *what)
{
  struct termios t;
  if (tcgetattr(fd, &t) < 0) die("%s: tcgetattr: %s", what, strerror(errno));
  cfmakeraw(&t);
  if (tcsetattr(fd, TCSANOW, &t) < 0) die("%s: tcsetattr: %s", what, strerror(errno));
}

static void write_all(int fd, const void *buf, size_t n, const char *what)
{
  const char *p = buf;
  while (n > 0) {
    ssize_t w = write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) die("writing to %s: %s", what, strerror(errno));
    p += w;
    n -= (size_t)w;
  }
}

/* Start argv[0] in directory cwd with stdin/stdout/stderr on in/out/err
** (-1: keep ours); every other descriptor of ours is close-on-exec. */
static pid_t spawn(char *const argv[], const char *cwd, int in, int out, int err)
{
  sigset_t all, old;
  sigfillset(&all);
  sigprocmask(SIG_BLOCK, &all, &old);          /* no child is born unrecorded */
  pid_t p = fork();
  if (p < 0) die("fork: %s", strerror(errno));
  if (p == 0) {
    signal(SIGPIPE, SIG_DFL);
    sigprocmask(SIG_SETMASK, &old, NULL);
    if (cwd && chdir(cwd) < 0) _exit(126);
    if ((in >= 0 && dup2(in, 0) < 0) || (out >= 0 && dup2(out, 1) < 0) || (err >= 0 && dup2(err, 2) < 0))
      _exit(126);
    execv(argv[0], argv);
    _exit(127);
  }
  kid_add(p);
  sigprocmask(SIG_SETMASK, &old, NULL);
  return p;
}

static int open_out(const char *path)
{
  int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) die("%s: %s", path, strerror(errno));
  return fd;
}

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

/* Median and 90th percentile (nearest rank) of v[0..n), sorted in place. */
static void stats(double *v, int n, double *med, double *p90)
{
  qsort(v, (size_t)n, sizeof *v, cmp_double);
  *med = n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
  int k = (int)ceil(0.9 * n) - 1;
  *p90 = v[k < 0 ? 0 : k];
}

/* ------------------------------------------------ a client on a line */

typedef struct client {
  const char *name;                  /* for messages */
  const char *done;                  /* stdout line that ends a request */
  const char *bad;                   /* stdout line that fails one, or NULL */
  pid_t tm_pid;                      /* its tmsim */
  pid_t pid;                         /* rvg or swipl */
  int master;                        /* our pty master: the client's serial line */
  int slave;                         /* the slave, held open so the line outlives a close */
  int tm;                            /* tmsim's pty, through its --link */
  int in;                            /* the client's stdin, our end */
  int out;                           /* the client's stdout, our end */
  const char *err;                   /* file of its stderr */
  char port[64];                     /* the slave's path: its --port */
  char line[LINEMAX];                /* stdout line being read */
  size_t len;                        /* its length */
  char last[LINEMAX];                /* last complete stdout line, for messages */
  unsigned char head[8];             /* first bytes to the arm in this request */
  int nhead;                         /* how many */
  double t_first;                    /* when the first came, ms; 0 = not yet */
  int moved;                         /* pump read some bytes */
} client;

/* Print the tail of c's stderr file (for a failure message). */
static void show_err(const client *c)
{
  FILE *f = fopen(c->err, "r");
  if (!f) return;
  char buf[512];
  while (fgets(buf, sizeof buf, f)) fprintf(stderr, "  %s: %s", c->name, buf);
  fclose(f);
}

/* One round of the proxy: poll up to ms; move bytes between the line and
** tmsim (stamping the first byte to the arm), read stdout lines.  Returns
** 1 when a line starting with want came (NULL: the done line), -1 on the
** bad line, 0 otherwise. */
static int pump(client *c, int ms, const char *want)
{
  struct pollfd pf[3] = { { c->master, POLLIN, 0 }, { c->tm, POLLIN, 0 }, { c->out, POLLIN, 0 } };
  int n = poll(pf, 3, ms);
  double t = now_ms();
  unsigned char buf[4096];
  int result = 0;
  if (n < 0 && errno == EINTR) return 0;
  if (n < 0) die("poll: %s", strerror(errno));
  if (pf[0].revents & POLLIN) {                /* client -> arm */
    ssize_t r = read(c->master, buf, sizeof buf);
    if (r > 0) {
      c->moved = 1;
      if (c->t_first == 0) c->t_first = t;
      for (ssize_t i = 0; i < r && c->nhead < (int)sizeof c->head; i++) c->head[c->nhead++] = buf[i];
      write_all(c->tm, buf, (size_t)r, "tmsim");
    }
  }
  if (pf[1].revents & POLLIN) {                /* arm -> client */
    ssize_t r = read(c->tm, buf, sizeof buf);
    if (r > 0) { c->moved = 1; write_all(c->master, buf, (size_t)r, c->name); }
  }
  if (pf[1].revents & (POLLHUP | POLLERR) && !(pf[1].revents & POLLIN))
    die("%s: tmsim closed its line", c->name);
  if (pf[2].revents & (POLLIN | POLLHUP)) {   /* the client's answers */
    ssize_t r = read(c->out, buf, sizeof buf);
    if (r == 0) { show_err(c); die("%s ended (last line: \"%s\")", c->name, c->last); }
    if (r > 0) c->moved = 1;
    for (ssize_t i = 0; i < r; i++) {
      if (buf[i] != '\n') {
        if (c->len < LINEMAX - 1) c->line[c->len++] = (char)buf[i];
        continue;
      }
      if (c->len && c->line[c->len - 1] == '\r') c->len--;
      c->line[c->len] = '\0';
      memcpy(c->last, c->line, c->len + 1);
      c->len = 0;
      if (want ? !strncmp(c->last, want, strlen(want)) : !strcmp(c->last, c->done)) result = 1;
      else if (c->bad && !strcmp(c->last, c->bad) && result == 0) result = -1;
    }
  }
  return result;
}

/* Wait (bounded) until c prints its done line (or a line starting with
** want); die on the bad one. */
static void wait_done(client *c, const char *what, const char *want)
{
  double end = now_ms() + WAIT_MS;
  for (;;) {
    double left = end - now_ms();
    if (left <= 0) { show_err(c); die("%s: no \"%s\" within %d s after %s (last line: \"%s\")",
                                     c->name, want ? want : c->done, WAIT_MS / 1000, what, c->last); }
    int r = pump(c, (int)left + 1, want);
    if (r > 0) return;
    if (r < 0) { show_err(c); die("%s: %s failed: \"%s\"", c->name, what, c->last); }
  }
}

/* Send one request line; return ms from the write to the first byte on the
** line, after the request has finished. */
static double request(client *c, const char *text)
{
  double end = now_ms() + WAIT_MS;             /* nothing stale is stamped */
  do {
    if (now_ms() > end) die("%s: the line does not go quiet between requests", c->name);
    c->moved = 0;
    pump(c, 0, NULL);
  } while (c->moved);
  c->t_first = 0;
  c->nhead = 0;
  char buf[256];
  int n = snprintf(buf, sizeof buf, "%s\n", text);
  double t0 = now_ms();
  write_all(c->in, buf, (size_t)n, c->name);
  wait_done(c, text, NULL);
  if (c->t_first == 0) die("%s: \"%s\" finished without a byte on the line", c->name, text);
  if (c->nhead < 5 || memcmp(c->head, "@STEP", 5))
    die("%s: \"%s\": the first bytes on the line are \"%.*s\", not @STEP", c->name, text, c->nhead, c->head);
  return c->t_first - t0;
}

/* A pty pair of our own, a tmsim behind it, and the client on the slave:
** argv has the slave's path put in at index port_at (-1: nowhere). */
static void client_start(client *c, const char *tag, const char *root, const char *tmsim,
                         char **argv, int port_at)
{
  char name[64], link[64];
  snprintf(link, sizeof link, "tm-%s.tty", tag);
  const char *lpath = tmpfile_path(link);
  snprintf(name, sizeof name, "tm-%s.out", tag);
  int tmout = open_out(tmpfile_path(name));
  char *targv[] = { (char *)tmsim, "--link", (char *)lpath, "--speed-factor", "0.001", "--quiet", NULL };
  c->tm_pid = spawn(targv, NULL, -1, tmout, tmout);
  close(tmout);

  c->master = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (c->master < 0 || grantpt(c->master) < 0 || unlockpt(c->master) < 0)
    die("posix_openpt: %s", strerror(errno));
  const char *sname = ptsname(c->master);
  if (!sname) die("ptsname: %s", strerror(errno));
  char *spath = c->port;
  snprintf(spath, sizeof c->port, "%s", sname);
  c->slave = open(spath, O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (c->slave < 0) die("%s: %s", spath, strerror(errno));
  raw_mode(c->slave, spath);

  double end = now_ms() + WAIT_MS;
  while (access(lpath, F_OK) != 0) {
    if (now_ms() > end) die("tmsim did not make %s within %d s", lpath, WAIT_MS / 1000);
    if (waitpid(c->tm_pid, NULL, WNOHANG) == c->tm_pid) die("tmsim ended at start (see its output)");
    struct timespec tick = { 0, 5 * 1000 * 1000 };
    nanosleep(&tick, NULL);
  }
  c->tm = open(lpath, O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (c->tm < 0) die("%s: %s", lpath, strerror(errno));
  raw_mode(c->tm, lpath);

  int pin[2], pout[2];
  if (pipe2(pin, O_CLOEXEC) < 0 || pipe2(pout, O_CLOEXEC) < 0) die("pipe: %s", strerror(errno));
  snprintf(name, sizeof name, "%s.err", tag);
  c->err = tmpfile_path(name);
  int efd = open_out(c->err);
  if (port_at >= 0) argv[port_at] = spath;
  c->pid = spawn(argv, root, pin[0], pout[1], efd);
  close(pin[0]);
  close(pout[1]);
  close(efd);
  c->in = pin[1];
  c->out = pout[0];
}

/* End c: close its stdin (rvg and the toplevel end at end of file), wait,
** then kill; tmsim last. */
static void client_stop(client *c)
{
  if (c->in >= 0) close(c->in);
  c->in = -1;
  if (c->pid > 0 && kid_wait(c->pid, 5000) == -1) fprintf(stderr, "bench_seam: %s had to be killed\n", c->name);
  c->pid = 0;
  if (c->tm_pid > 0) { kill(c->tm_pid, SIGTERM); kid_wait(c->tm_pid, 5000); }
  c->tm_pid = 0;
  close(c->out);
  close(c->tm);
  close(c->master);
  close(c->slave);
}

/* ---------------------------------------------------------- start-up */

/* Run argv in cwd to its exit (bounded); its wall time in ms.  Its stdout
** must hold want. */
static double run_once(char **argv, const char *cwd, const char *want, const char *errfile)
{
  int p[2];
  if (pipe2(p, O_CLOEXEC) < 0) die("pipe: %s", strerror(errno));
  int efd = open_out(errfile);
  double t0 = now_ms();
  pid_t pid = spawn(argv, cwd, -1, p[1], efd);
  close(p[1]);
  close(efd);
  char out[LINEMAX];
  size_t len = 0;
  double end = t0 + WAIT_MS;
  for (;;) {
    int left = (int)(end - now_ms());
    struct pollfd pf = { p[0], POLLIN, 0 };
    if (left <= 0 || poll(&pf, 1, left) == 0) {
      close(p[0]);
      kid_wait(pid, 0);
      die("%s did not finish within %d s", argv[0], WAIT_MS / 1000);
    }
    ssize_t r = read(p[0], out + len, sizeof out - 1 - len);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    len += (size_t)r;
    if (len == sizeof out - 1) len = 0;     /* keep reading; only the tail matters */
  }
  int st = kid_wait(pid, (int)(end - now_ms()) > 0 ? (int)(end - now_ms()) : 1);
  double t = now_ms() - t0;
  close(p[0]);
  out[len] = '\0';
  if (st == -1 || !WIFEXITED(st) || WEXITSTATUS(st) != 0 || !strstr(out, want))
    die("%s: exit status %d, output \"%s\" (wanted \"%s\"); stderr in %s", argv[0],
        st == -1 ? -1 : WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st), out, want, errfile);
  return t;
}

/* -------------------------------------------------------------- main */

static void usage(void)
{
  fprintf(stderr, "usage: bench_seam [-n TRIALS] [-w WARMUP] [-s STARTUP_RUNS] [ROOT]\n"
                  "  ROOT is the source tree (default ..); uses ROOT/rvg-c/rvg, ROOT/calc/tmsim,\n"
                  "  ROOT/prolog/planner.pl and swipl from PATH\n");
  exit(2);
}

/* swipl's path, from PATH (we exec by path, not by name). */
static const char *find_swipl(void)
{
  static char buf[PATH_MAX];
  const char *path = getenv("PATH");
  if (!path) path = "/usr/bin:/bin";
  while (*path) {
    size_t n = strcspn(path, ":");
    snprintf(buf, sizeof buf, "%.*s/swipl", (int)n, path);
    if (n && access(buf, X_OK) == 0) return buf;
    path += n + (path[n] == ':');
  }
  die("swipl not found on PATH");
  return NULL;
}

int main(int argc, char **argv)
{
  int ntrials = 50, nwarm = 5, nstart = 20, opt;
  while ((opt = getopt(argc, argv, "n:w:s:")) != -1) {
    if (opt == 'n') ntrials = atoi(optarg);
    else if (opt == 'w') nwarm = atoi(optarg);
    else if (opt == 's') nstart = atoi(optarg);
    else usage();
  }
  if (ntrials < 1 || nwarm < 0 || nstart < 1 || argc - optind > 1) usage();
  char root[PATH_MAX];
  const char *rootarg = optind < argc ? argv[optind] : "..";
  if (!realpath(rootarg, root)) die("%s: %s", rootarg, strerror(errno));

  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  sigaction(SIGHUP, &sa, NULL);
  sigaction(SIGALRM, &sa, NULL);
  signal(SIGPIPE, SIG_IGN);
  alarm(600);                                  /* the whole run, whatever happens */
  atexit(cleanup);
  unsetenv("TEACHMOVER_PORT");                 /* no client connects anywhere else */

  const char *td = getenv("TMPDIR");
  snprintf(tmpdir, sizeof tmpdir, "%s/bench-seam.XXXXXX", td && *td ? td : "/tmp");
  if (!mkdtemp(tmpdir)) { tmpdir[0] = '\0'; die("mkdtemp: %s", strerror(errno)); }

  char rvg[PATH_MAX], tmsim[PATH_MAX], planner[PATH_MAX];
  join(rvg, root, "rvg-c/rvg");
  join(tmsim, root, "calc/tmsim");
  join(planner, root, "prolog/planner.pl");
  const char *swipl = find_swipl();
  if (access(rvg, X_OK) || access(tmsim, X_OK) || access(planner, R_OK))
    die("need %s, %s and %s (make -C calc; make -C rvg-c)", rvg, tmsim, planner);

  /* 1. sentence -> first byte: rvg (English), the toplevel (goal), rvg (?- goal) */
  static const char *sent[2] = { "move the arm to 5 5 5", "move the arm to 6 0 4" };
  static const char *goal[2] = { "moveArm([5,5,5]).", "moveArm([6,0,4])." };
  static const char *rgoal[2] = { "?- moveArm([5,5,5])", "?- moveArm([6,0,4])" };
  client e = { .name = "rvg", .done = "OK.", .bad = NULL, .in = -1 };
  client t = { .name = "planner toplevel", .done = "true.", .bad = "false.", .in = -1 };
  client g = { .name = "rvg ?-", .done = "yes", .bad = "no", .in = -1 };
  char *eargv[] = { rvg, "--port", NULL, NULL };
  char *gargv[] = { rvg, "--prolog", "--port", NULL, NULL };   /* ?- lines need --prolog */
  char *targv[] = { (char *)swipl, planner, NULL };
  client_start(&e, "rvg", root, tmsim, eargv, 2);
  client_start(&t, "top", root, tmsim, targv, -1);
  client_start(&g, "goal", root, tmsim, gargv, 3);
  /* rvg connects at start ("Connected to the TeachMover on ..."); the
  ** toplevel is told to */
  char connect[PATH_MAX + 64];
  snprintf(connect, sizeof connect, "robotPort('%s'), connected(yes).", t.port);
  write_all(t.in, connect, strlen(connect), t.name);
  write_all(t.in, "\n", 1, t.name);
  wait_done(&t, "connected(yes)", NULL);
  wait_done(&e, "start-up", "Connected to the TeachMover");
  wait_done(&g, "start-up", "Connected to the TeachMover");

  double *te = calloc((size_t)ntrials, sizeof *te), *tt = calloc((size_t)ntrials, sizeof *tt),
         *tg = calloc((size_t)ntrials, sizeof *tg);
  if (!te || !tt || !tg) die("out of memory");
  for (int i = 0; i < nwarm + ntrials; i++) {
    double a = request(&e, sent[i % 2]);
    double b = request(&t, goal[i % 2]);
    double c = request(&g, rgoal[i % 2]);
    if (i >= nwarm) { te[i - nwarm] = a; tt[i - nwarm] = b; tg[i - nwarm] = c; }
  }
  client_stop(&e);
  client_stop(&t);
  client_stop(&g);
  double em, e9, tm, t9, gm, g9;
  stats(te, ntrials, &em, &e9);
  stats(tt, ntrials, &tm, &t9);
  stats(tg, ntrials, &gm, &g9);
  printf("seam   first byte: rvg median %.2f ms p90 %.2f ms | planner toplevel median %.2f ms p90 %.2f ms"
         " | ratio %.2fx (N=%d)\n", em, e9, tm, t9, em / tm, ntrials);
  printf("seam   first byte, rvg '?- moveArm(...)' line: median %.2f ms p90 %.2f ms"
         " (so English and Pragma take ~%.2f ms of rvg's median)\n", gm, g9, em - gm);
  printf("seam   target rvg median <= 1 ms: %s (%.2f ms)\n", em <= 1.0 ? "met" : "NOT met", em);
  printf("goal | sentence to first byte on the line, median | %.2f ms | planner toplevel, the goal typed %.2f ms | %.2fx | <= 1 ms | %s\n",
         em, tm, em / tm, em <= 1.0 ? "met" : "NOT met");
  fflush(stdout);

  /* 2. start-up: rvg -c against swipl loading the planner, and against
  ** SWI-Prolog's own boot (the floor under both), in turn */
  char *rargv[] = { rvg, "--quiet", "-c", "where is part1?", NULL };
  char *sargv[] = { (char *)swipl, "-q", "-g",
                    "create_prolog_flag(rvg_embedded,true,[]), use_module('prolog/planner'), "
                    "planner:loc(part1,L,_), print(L), nl", "-t", "halt", NULL };
  char *bargv[] = { (char *)swipl, "-f", "none", "-q", "-g", "print(booted), nl", "-t", "halt", NULL };
  const char *rerr = tmpfile_path("startup-rvg.err"), *serr = tmpfile_path("startup-swipl.err");
  double *sr = calloc((size_t)nstart, sizeof *sr), *ss = calloc((size_t)nstart, sizeof *ss),
         *sb = calloc((size_t)nstart, sizeof *sb);
  if (!sr || !ss || !sb) die("out of memory");
  for (int i = 0; i < 2 + nstart; i++) {       /* two warm-ups: the page cache */
    double a = run_once(rargv, root, "[5,5,0]", rerr);
    double b = run_once(sargv, root, "[5,5,0]", serr);
    double c = run_once(bargv, root, "booted", serr);
    if (i >= 2) { sr[i - 2] = a; ss[i - 2] = b; sb[i - 2] = c; }
  }
  double rm, r9, sm, s9, bm, b9;
  stats(sr, nstart, &rm, &r9);
  stats(ss, nstart, &sm, &s9);
  stats(sb, nstart, &bm, &b9);
  printf("seam   start-up:   rvg median %.0f ms | swipl planner %.0f ms | ratio %.2fx"
         " | swipl's own boot %.0f ms (N=%d)\n", rm, sm, rm / sm, bm, nstart);
  printf("goal | rvg start-up, median | %.0f ms | swipl loading the planner %.0f ms; swipl's bare boot %.0f ms"
         " | %.2fx; %.2fx | <= 40 ms | %s\n", rm, sm, bm, rm / sm, rm / bm, rm <= 40.0 ? "met" : "NOT met");
  free(te); free(tt); free(tg); free(sr); free(ss); free(sb);
  return 0;
}
