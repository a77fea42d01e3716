/*
** tm_link_sp.c: the libserialport implementation of tm_link (real hardware).
**
** A TeachMover is wired to a USB-serial adapter or a real UART; libserialport
** opens those portably and sets 9600 8N1 with no flow control (the arm has
** no handshake lines, §3 of docs/teachmover.md).  Every libserialport call is
** checked, and an SP_ERR_FAIL turns into the OS message; the unit test
** test_link_sp.c reaches each of those paths with -Wl,--wrap=sp_...
*/
#include "tm_link.h"

#include <errno.h>
#include <libserialport.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct sp_impl {
  struct sp_port *port;        /* the open port */
} sp_impl;

/* One message for every failing libserialport call. */
static void sp_message(char *err, size_t errlen, const char *path,
                       const char *what, enum sp_return r)
{
  if (r == SP_ERR_FAIL) {
    char *m = sp_last_error_message();
    snprintf(err, errlen, "%s: %s: %s", path, what, m ? m : "failed");
    if (m) sp_free_error_message(m);
  } else {
    snprintf(err, errlen, "%s: %s: %s", path, what,
             r == SP_ERR_ARG ? "not a serial device" :
             r == SP_ERR_MEM ? "out of memory" :
             r == SP_ERR_SUPP ? "not supported" : "error");
  }
}

/* A failed read or write: a line that went away (a USB adapter unplugged,
** the far end of a pty closed: EIO, ENXIO or ENODEV from the OS) is a
** hangup, which the protocol reports as "line closed"; any other failure
** is a line error with the OS's message. */
static int sp_fail(tm_link *l, const char *what, enum sp_return r)
{
  if (r == SP_ERR_FAIL) {
    int code = sp_last_error_code();
    if (code == EIO || code == ENXIO || code == ENODEV) return tm_link_hangup(l);
  }
  sp_message(l->err, sizeof l->err, l->name, what, r);
  return -1;
}

static struct sp_port *port_of(tm_link *l)
{
  return ((sp_impl *)l->impl)->port;
}

static int lsp_write(tm_link *l, const char *buf, size_t n, int timeout_ms)
{
  int r = sp_blocking_write(port_of(l), buf, n, (unsigned)timeout_ms);
  if (r < 0) return sp_fail(l, "write", (enum sp_return)r);
  if ((size_t)r < n) return tm_link_fail(l, "%s: write timed out", l->name);
  return r;
}

static int lsp_read(tm_link *l, char *buf, size_t n, int timeout_ms)
{
  /* libserialport treats 0 as "wait forever": never pass it. */
  int r = sp_blocking_read_next(port_of(l), buf, n,
                                timeout_ms > 0 ? (unsigned)timeout_ms : 1u);
  if (r < 0) return sp_fail(l, "read", (enum sp_return)r);
  return r;
}

static int lsp_flush_input(tm_link *l)
{
  enum sp_return r = sp_flush(port_of(l), SP_BUF_INPUT);
  return r == SP_OK ? 0 : sp_fail(l, "flush", r);
}

static void lsp_close(tm_link *l)
{
  sp_impl *s = l->impl;
  sp_close(s->port);
  sp_free_port(s->port);
  free(s);
}

static const tm_link_ops sp_ops = {
  "sp", lsp_write, lsp_read, lsp_flush_input, lsp_close
};

tm_link *tm_link_sp_open(const char *path, char *err, size_t errlen)
{
  struct sp_port *port = NULL;
  enum sp_return r;
  const char *what = "open";
  sp_impl *s;
  tm_link *l;

  r = sp_get_port_by_name(path, &port);
  if (r != SP_OK) {
    sp_message(err, errlen, path, "lookup", r);
    return NULL;
  }
  if ((r = sp_open(port, SP_MODE_READ_WRITE)) != SP_OK) {
    sp_message(err, errlen, path, what, r);
    sp_free_port(port);
    return NULL;
  }
  if ((r = sp_set_baudrate(port, TM_LINK_BAUD)) != SP_OK) what = "set baud rate";
  else if ((r = sp_set_bits(port, 8)) != SP_OK) what = "set data bits";
  else if ((r = sp_set_parity(port, SP_PARITY_NONE)) != SP_OK) what = "set parity";
  else if ((r = sp_set_stopbits(port, 1)) != SP_OK) what = "set stop bits";
  else if ((r = sp_set_flowcontrol(port, SP_FLOWCONTROL_NONE)) != SP_OK)
    what = "set flow control";
  if (r != SP_OK) {
    sp_message(err, errlen, path, what, r);
    sp_close(port);
    sp_free_port(port);
    return NULL;
  }
  s = malloc(sizeof *s);
  l = s ? tm_link_new(&sp_ops, s, path) : NULL;
  if (l == NULL) {
    snprintf(err, errlen, "%s: out of memory", path);
    free(s);
    sp_close(port);
    sp_free_port(port);
    return NULL;
  }
  s->port = port;
  return l;
}
