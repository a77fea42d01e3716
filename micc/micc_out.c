/*
** micc_out.c: micc's output files (see micc_out.h).
**
** The target is only ever looked at (lstat, realpath, stat), never
** opened: opening a FIFO for writing would block, opening a device would
** touch it.  What is opened is the temporary, created by mkstemp beside
** the file it will replace; the rename that replaces the file is the
** only step that changes the target.  Temporaries are published to the
** signal handler, and withdrawn from it, with the handled signals
** blocked, so the handler never misses a temporary nor removes a name
** that has since become the real file.
*/
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "micc_out.h"

#define OUT_SLOTS 4          /* temporaries alive at once (micc has three) */
#define OUT_WHY   4352       /* room for a reason naming a path */

static const char *const progname = "micc";   /* in every message */

/* The temporaries to remove on a signal. */
static char *volatile out_live[OUT_SLOTS];
static const int out_signo[] = { SIGHUP, SIGINT, SIGTERM, SIGPIPE };
#define OUT_NSIG (sizeof out_signo / sizeof out_signo[0])

static void out_sigset(sigset_t *s)
{
  size_t i;
  sigemptyset(s);
  for (i = 0; i < OUT_NSIG; i++)
    sigaddset(s, out_signo[i]);
}

/* Block the handled signals, saving the mask in *old; out_restore undoes it. */
static void out_block(sigset_t *old)
{
  sigset_t s;
  out_sigset(&s);
  sigprocmask(SIG_BLOCK, &s, old);
}

static void out_restore(const sigset_t *old)
{
  sigprocmask(SIG_SETMASK, old, NULL);
}

/* Only async-signal-safe calls: unlink, signal, raise.  The handled
** signals are blocked while the handler runs, so the raised one (and any
** that came meanwhile) kills micc as soon as the handler returns.  The
** action is reset here, not on entry (SA_RESETHAND): a second signal sent
** just after the first (timeout(1) sends two) would find the default
** action before the handler ran and kill micc with its temporaries. */
static void out_on_signal(int sig)
{
  int i;
  for (i = 0; i < OUT_SLOTS; i++)
    if (out_live[i] != NULL)
      (void)unlink(out_live[i]);
  (void)signal(sig, SIG_DFL);
  (void)raise(sig);
}

void micc_out_signals(void)
{
  struct sigaction sa, old;
  size_t i;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = out_on_signal;
  sa.sa_flags = 0;
  out_sigset(&sa.sa_mask);
  for (i = 0; i < OUT_NSIG; i++)
    if (sigaction(out_signo[i], NULL, &old) == 0 && old.sa_handler != SIG_IGN)
      (void)sigaction(out_signo[i], &sa, NULL);
}

const char *micc_out_kind(mode_t mode)
{
  if (S_ISREG(mode))  return "a regular file";
  if (S_ISDIR(mode))  return "a directory";
  if (S_ISCHR(mode))  return "a character device";
  if (S_ISBLK(mode))  return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode))  return "a symbolic link";
  return "a special file";
}

/* The one message of this module: REFUSE says micc would not, rather
** than could not. */
static void out_say(const micc_out *o, int refuse, const char *why)
{
  fprintf(stderr, "%s: %s the %s to %s: %s\n", progname,
          refuse ? "refusing to write" : "cannot write", o->what, o->name, why);
}

/* Fill o->path, o->exists and o->st from o->name.  Returns 0; 1 to
** refuse, -1 on failure, with the reason in WHY. */
static int out_resolve(micc_out *o, char *why, size_t n)
{
  struct stat ls;
  const char *slash, *base;
  char *dir, *rdir;
  if (o->name[0] == '\0') {
    snprintf(why, n, "empty file name");
    return -1;
  }
  if (lstat(o->name, &ls) == 0) {
    /* it exists: follow every link to the file that would be replaced */
    if ((o->path = realpath(o->name, NULL)) == NULL) {
      if (S_ISLNK(ls.st_mode) && errno == ENOENT) {
        snprintf(why, n, "a symbolic link to a missing file");
        return 1;
      }
      snprintf(why, n, "%s", strerror(errno));
      return -1;
    }
    if (stat(o->path, &o->st) != 0) {
      snprintf(why, n, "%s", strerror(errno));
      return -1;
    }
    if (!S_ISREG(o->st.st_mode)) {
      snprintf(why, n, "%s%s, not a regular file",
               S_ISLNK(ls.st_mode) ? "a symbolic link to " : "", micc_out_kind(o->st.st_mode));
      return 1;
    }
    o->exists = 1;
    return 0;
  }
  if (errno != ENOENT) {
    snprintf(why, n, "%s", strerror(errno));
    return -1;
  }
  /* a new file: its directory resolved, then its own name */
  slash = strrchr(o->name, '/');
  base = slash ? slash + 1 : o->name;
  if (*base == '\0' || strcmp(base, ".") == 0 || strcmp(base, "..") == 0) {
    snprintf(why, n, "it names a directory, not a file");
    return 1;
  }
  if (slash == NULL)
    dir = strdup(".");
  else if (slash == o->name)
    dir = strdup("/");
  else
    dir = strndup(o->name, (size_t)(slash - o->name));
  if (dir == NULL) {
    snprintf(why, n, "out of memory");
    return -1;
  }
  if ((rdir = realpath(dir, NULL)) == NULL) {
    snprintf(why, n, "%s: %s", dir, strerror(errno));
    free(dir);
    return -1;
  }
  free(dir);
  if ((o->path = malloc(strlen(rdir) + strlen(base) + 2)) == NULL) {
    free(rdir);
    snprintf(why, n, "out of memory");
    return -1;
  }
  sprintf(o->path, "%s%s%s", rdir, strcmp(rdir, "/") == 0 ? "" : "/", base);
  free(rdir);
  return 0;
}

/* Do A and B name the same file?  Existing files by identity (which
** catches hard links), new ones by their resolved paths. */
static int out_same(const micc_out *a, const micc_out *b)
{
  if (a->path == NULL || b->path == NULL)
    return 0;
  if (a->exists && b->exists)
    return a->st.st_dev == b->st.st_dev && a->st.st_ino == b->st.st_ino;
  return !a->exists && !b->exists && strcmp(a->path, b->path) == 0;
}

/* Create the temporary beside o->path and publish it to the handler.
** Returns 0, or -1 with the reason in WHY. */
static int out_mktemp(micc_out *o, char *why, size_t n)
{
  sigset_t old;
  int i, e = 0;
  if ((o->tmp = malloc(strlen(o->path) + 8)) == NULL) {
    snprintf(why, n, "out of memory");
    return -1;
  }
  sprintf(o->tmp, "%s.XXXXXX", o->path);
  out_block(&old);
  for (i = 0; i < OUT_SLOTS && out_live[i] != NULL; i++)
    ;
  if (i < OUT_SLOTS && (o->fd = mkostemp(o->tmp, O_CLOEXEC)) >= 0) {
    out_live[i] = o->tmp;
    o->slot = i;
  }
  e = errno;
  out_restore(&old);
  if (o->fd < 0) {
    snprintf(why, n, "cannot create a temporary file beside it: %s",
             i < OUT_SLOTS ? strerror(e) : "too many outputs");
    free(o->tmp);
    o->tmp = NULL;
    return -1;
  }
  return 0;
}

int micc_out_open(micc_out *o, const char *what, const char *name,
                  const struct stat *input, const micc_out *const *others)
{
  char why[OUT_WHY];
  int rc;
  const micc_out *other = NULL;
  memset(o, 0, sizeof *o);
  o->what = what;
  o->name = name;
  o->fd = -1;
  o->slot = -1;
  if (strcmp(name, "-") == 0)
    return 0;
  rc = out_resolve(o, why, sizeof why);
  if (rc == 0 && input != NULL && o->exists && o->st.st_dev == input->st_dev &&
      o->st.st_ino == input->st_ino) {
    snprintf(why, sizeof why, "it is the input file");
    rc = 1;
  }
  for (; rc == 0 && others != NULL && *others != NULL; others++)
    if (out_same(o, *others))
      other = *others;
  if (rc == 0 && other != NULL) {
    snprintf(why, sizeof why, "it is the same file as the %s (%s)", other->what, other->name);
    rc = 1;
  }
  if (rc == 0)
    rc = out_mktemp(o, why, sizeof why);
  if (rc != 0) {
    out_say(o, rc > 0, why);
    micc_out_close(o);
    return -1;
  }
  return 0;
}

static int out_write_all(int fd, const char *p, size_t n)
{
  while (n > 0) {
    ssize_t k = write(fd, p, n);
    if (k < 0 && errno == EINTR)
      continue;
    if (k <= 0) {
      if (k == 0)
        errno = ENOSPC;
      return -1;
    }
    p += k;
    n -= (size_t)k;
  }
  return 0;
}

int micc_out_commit(micc_out *o, const char *data, size_t len)
{
  char why[OUT_WHY];
  struct stat now;
  sigset_t old;
  mode_t mode, um;
  int e;
  if (strcmp(o->name, "-") == 0) {
    if (fwrite(data, 1, len, stdout) != len || fflush(stdout) != 0) {
      fprintf(stderr, "%s: cannot write the %s to standard output: %s\n", progname,
              o->what, strerror(errno));
      return -1;
    }
    return 0;
  }
  if (o->exists) {
    /* the replaced file's owner where we may give it (as root), its mode always */
    if (fchown(o->fd, o->st.st_uid, o->st.st_gid) != 0) {
      /* not ours to give away: the new file stays ours */
    }
    mode = o->st.st_mode & 07777;
  } else {
    um = umask(0);
    umask(um);
    mode = 0666 & ~um;
  }
  if (out_write_all(o->fd, data, len) != 0 || fchmod(o->fd, mode) != 0 || fsync(o->fd) != 0)
    goto fail;
  e = close(o->fd);
  o->fd = -1;
  if (e != 0)
    goto fail;
  /* the target may have changed while we compiled: look once more */
  if (lstat(o->path, &now) == 0 && !S_ISREG(now.st_mode)) {
    snprintf(why, sizeof why, "it is now %s, not a regular file", micc_out_kind(now.st_mode));
    out_say(o, 1, why);
    micc_out_close(o);
    return -1;
  }
  out_block(&old);
  e = rename(o->tmp, o->path) == 0 ? 0 : errno;
  if (e == 0) {
    out_live[o->slot] = NULL;
    o->slot = -1;
  }
  out_restore(&old);
  if (e != 0) {
    errno = e;
    goto fail;
  }
  free(o->tmp);
  o->tmp = NULL;
  return 0;
fail:
  out_say(o, 0, strerror(errno));
  micc_out_close(o);
  return -1;
}

void micc_out_close(micc_out *o)
{
  sigset_t old;
  if (o->fd >= 0) {
    (void)close(o->fd);
    o->fd = -1;
  }
  if (o->tmp != NULL) {
    out_block(&old);
    (void)unlink(o->tmp);
    if (o->slot >= 0)
      out_live[o->slot] = NULL;
    o->slot = -1;
    out_restore(&old);
    free(o->tmp);
    o->tmp = NULL;
  }
  free(o->path);
  o->path = NULL;
}
