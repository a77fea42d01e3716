/*
** tm_link.c: picks a link implementation from the port name and dispatches.
**
** This file holds no I/O of its own: it decides, from the name alone, which
** of the three implementations (libserialport, termios, fake) opens a port,
** and forwards every call through the ops table.  The decision is made here,
** once, so that the protocol layer never knows what is underneath.
*/
#include "tm_link.h"

#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static int has_prefix(const char *s, const char *p)
{
  return strncmp(s, p, strlen(p)) == 0;
}

/* A tty libserialport can open has /sys/class/tty/NAME/device (linux.c). */
static int is_sysfs_serial(const char *path)
{
  char real[PATH_MAX], sys[PATH_MAX + 64];
  const char *base;
  if (has_prefix(path, "/dev/pts/")) return 0;
  if (realpath(path, real) == NULL) return 0;   /* termios says "No such file" */
  if (has_prefix(real, "/dev/pts/") || strcmp(real, "/dev/ptmx") == 0) return 0;
  base = strrchr(real, '/');
  base = base ? base + 1 : real;
  snprintf(sys, sizeof sys, "/sys/class/tty/%s/device", base);
  return access(sys, F_OK) == 0;
}

const char *tm_link_kind_for(const char *name)
{
  if (has_prefix(name, "fake:")) return "fake";
  if (has_prefix(name, "tty:")) return "tty";
  if (has_prefix(name, "sp:")) return "sp";
  return is_sysfs_serial(name) ? "sp" : "tty";
}

tm_link *tm_link_open(const char *name, char *err, size_t errlen)
{
  const char *kind;
  if (name == NULL || *name == '\0') {
    snprintf(err, errlen, "no port name given");
    return NULL;
  }
  kind = tm_link_kind_for(name);
  if (strcmp(kind, "fake") == 0) return tm_link_fake_open(name + 5, err, errlen);
  if (has_prefix(name, "tty:")) name += 4;
  if (has_prefix(name, "sp:")) name += 3;
  if (strcmp(kind, "tty") == 0) return tm_link_tty_open(name, err, errlen);
  return tm_link_sp_open(name, err, errlen);
}

tm_link *tm_link_new(const tm_link_ops *ops, void *impl, const char *name)
{
  tm_link *l = calloc(1, sizeof *l);
  if (l == NULL) return NULL;
  l->ops = ops;
  l->impl = impl;
  snprintf(l->name, sizeof l->name, "%s", name);
  return l;
}

int tm_link_fail(tm_link *l, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(l->err, sizeof l->err, fmt, ap);
  va_end(ap);
  l->hangup = 0;
  return -1;
}

int tm_link_hangup(tm_link *l)
{
  tm_link_fail(l, "%s: port closed (hangup)", l->name);
  l->hangup = 1;
  return -1;
}

int tm_link_write(tm_link *l, const char *buf, size_t n, int timeout_ms)
{
  return l->ops->write(l, buf, n, timeout_ms);
}

int tm_link_read(tm_link *l, char *buf, size_t n, int timeout_ms)
{
  return l->ops->read(l, buf, n, timeout_ms);
}

int tm_link_flush_input(tm_link *l)
{
  return l->ops->flush_input(l);
}

void tm_link_close(tm_link *l)
{
  if (l == NULL) return;
  l->ops->close(l);
  free(l);
}

const char *tm_link_error(const tm_link *l)
{
  return l->err[0] ? l->err : "no error";
}

int tm_link_hung_up(const tm_link *l)
{
  return l->hangup;
}
