/*
** tm_link_tty.c: the termios implementation of tm_link (ptys and plain ttys).
**
** libserialport cannot open a pseudo-terminal on Linux, and tmsim lives on
** one, so this implementation talks to any tty with open/termios/poll.  The
** port is put in raw mode, 9600 8N1, CLOCAL, no RTS/CTS, no XON/XOFF.  Reads
** use poll() so that a timeout never blocks longer than asked; a hangup
** (the far side of a pty closed, a USB adapter unplugged) is an error, not a
** timeout, so that CALC can tell "arm silent" from "cable gone".
*/
#include "tm_link.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

/* Milliseconds left until DEADLINE (monotonic), so that a signal
** interrupting poll() does not restart the whole timeout. */
static int left_ms(const struct timespec *deadline)
{
  struct timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  long ms = (deadline->tv_sec - now.tv_sec) * 1000L + (deadline->tv_nsec - now.tv_nsec) / 1000000L;
  return ms < 0 ? 0 : (int)ms;
}

static void deadline_in(struct timespec *d, int ms)
{
  clock_gettime(CLOCK_MONOTONIC, d);
  d->tv_sec += ms / 1000;
  d->tv_nsec += (long)(ms % 1000) * 1000000L;
  if (d->tv_nsec >= 1000000000L) { d->tv_sec++; d->tv_nsec -= 1000000000L; }
}

typedef struct tty_impl {
  int fd;                      /* the open tty, non-blocking */
} tty_impl;

static int tty_fd(tm_link *l)
{
  return ((tty_impl *)l->impl)->fd;
}

static int tty_write(tm_link *l, const char *buf, size_t n, int timeout_ms)
{
  size_t done = 0;
  int fd = tty_fd(l);
  struct timespec dl;
  deadline_in(&dl, timeout_ms);
  while (done < n) {
    struct pollfd p = { fd, POLLOUT, 0 };
    int r = poll(&p, 1, left_ms(&dl));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return tm_link_fail(l, "%s: poll: %s", l->name, strerror(errno));
    if (r == 0) return tm_link_fail(l, "%s: write timed out", l->name);
    if (p.revents & (POLLHUP | POLLERR | POLLNVAL))
      return tm_link_hangup(l);
    ssize_t w = write(fd, buf + done, n - done);
    if (w < 0 && (errno == EAGAIN || errno == EINTR)) continue;
    if (w < 0) return tm_link_fail(l, "%s: write: %s", l->name, strerror(errno));
    done += (size_t)w;
  }
  return (int)done;
}

static int tty_read(tm_link *l, char *buf, size_t n, int timeout_ms)
{
  int fd = tty_fd(l);
  struct timespec dl;
  deadline_in(&dl, timeout_ms);
  for (;;) {
    struct pollfd p = { fd, POLLIN, 0 };
    int r = poll(&p, 1, left_ms(&dl));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return tm_link_fail(l, "%s: poll: %s", l->name, strerror(errno));
    if (r == 0) return 0;
    ssize_t got = read(fd, buf, n);
    if (got > 0) return (int)got;
    if (got < 0 && (errno == EAGAIN || errno == EINTR)) continue;
    if (got == 0 || errno == EIO || (p.revents & POLLHUP))
      return tm_link_hangup(l);
    return tm_link_fail(l, "%s: read: %s", l->name, strerror(errno));
  }
}

static int tty_flush_input(tm_link *l)
{
  if (tcflush(tty_fd(l), TCIFLUSH) < 0)
    return tm_link_fail(l, "%s: tcflush: %s", l->name, strerror(errno));
  return 0;
}

static void tty_close(tm_link *l)
{
  tty_impl *t = l->impl;
  close(t->fd);
  free(t);
}

static const tm_link_ops tty_ops = {
  "tty", tty_write, tty_read, tty_flush_input, tty_close
};

tm_link *tm_link_tty_open(const char *path, char *err, size_t errlen)
{
  struct termios tio;
  tty_impl *t;
  tm_link *l;
  int fd = open(path, O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) {
    snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return NULL;
  }
  if (!isatty(fd) || tcgetattr(fd, &tio) < 0) {
    snprintf(err, errlen, "%s: not a terminal", path);
    close(fd);
    return NULL;
  }
  cfmakeraw(&tio);
  tio.c_cflag &= ~(tcflag_t)(CSTOPB | PARENB | CSIZE | CRTSCTS);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;
  tio.c_iflag &= ~(tcflag_t)(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  cfsetispeed(&tio, B9600);
  cfsetospeed(&tio, B9600);
  if (tcsetattr(fd, TCSANOW, &tio) < 0) {
    snprintf(err, errlen, "%s: tcsetattr: %s", path, strerror(errno));
    close(fd);
    return NULL;
  }
  t = malloc(sizeof *t);
  l = t ? tm_link_new(&tty_ops, t, path) : NULL;
  if (l == NULL) {
    snprintf(err, errlen, "%s: out of memory", path);
    free(t);
    close(fd);
    return NULL;
  }
  t->fd = fd;
  tcflush(fd, TCIOFLUSH);
  return l;
}
