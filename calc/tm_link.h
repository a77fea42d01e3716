/*
** tm_link.h: the byte link to a TeachMover (serial port, pty or fake).
**
** CALC talks to the arm through this one small interface and cannot tell
** which implementation is underneath.  The port name picks it:
**
**   fake:NAME        in-memory fake for unit tests (tm_link_fake.h)
**   tty:PATH         POSIX termios on any tty, pseudo-terminals included
**   sp:PATH          libserialport, forced
**   PATH             libserialport when PATH resolves to a tty with a
**                    /sys/class/tty/NAME/device entry (a real UART or USB
**                    adapter), otherwise termios (ptys, which libserialport
**                    refuses, and missing paths, for a plain error message)
**
** libserialport is the library for real hardware, but it cannot open a pty
** on Linux (it wants a sysfs device and TIOCMGET), so tmsim needs termios.
** Every implementation is opened at 9600 baud, 8N1, no flow control.
**
** Reads return as soon as any byte is there, so the protocol layer above can
** assemble CR-terminated lines across short reads; every read and write has
** a timeout.  Errors: each call returns -1 and leaves one message in the
** link (tm_link_error), which is the single error path of this layer; a
** hangup (the line closed: far end of a pty gone, adapter unplugged) is
** recorded with tm_link_hangup instead, so that tm_link_hung_up tells the
** protocol "line closed" from any other error.
*/
#ifndef tm_link_h
#define tm_link_h

#include <stddef.h>

#define TM_LINK_BAUD 9600      /* the TeachMover's default switch setting */
#define TM_LINK_ERRLEN 256     /* size of the message buffer */

typedef struct tm_link tm_link;

/* One implementation: each function returns -1 on error after setting the
** message with tm_link_fail().  read returns bytes read (>0), 0 on timeout. */
typedef struct tm_link_ops {
  const char *kind;                                          /* "sp", "tty", "fake" */
  int  (*write)(tm_link *l, const char *buf, size_t n, int timeout_ms);  /* all N or -1 */
  int  (*read)(tm_link *l, char *buf, size_t n, int timeout_ms);   /* >0, 0 timeout, -1 */
  int  (*flush_input)(tm_link *l);                           /* drop unread input */
  void (*close)(tm_link *l);                                 /* free everything */
} tm_link_ops;

struct tm_link {
  const tm_link_ops *ops;      /* the implementation */
  void *impl;                  /* its private state */
  char name[128];              /* the port name as given */
  char err[TM_LINK_ERRLEN];    /* last error message */
  int hangup;                  /* 1 if the last error was a hangup */
};

/* Open the port NAME; on failure NULL and a message in ERR. */
tm_link *tm_link_open(const char *name, char *err, size_t errlen);

/* Which implementation NAME would pick: "sp", "tty" or "fake". */
const char *tm_link_kind_for(const char *name);

int  tm_link_write(tm_link *l, const char *buf, size_t n, int timeout_ms);
int  tm_link_read(tm_link *l, char *buf, size_t n, int timeout_ms);
int  tm_link_flush_input(tm_link *l);
void tm_link_close(tm_link *l);
const char *tm_link_error(const tm_link *l);
/* 1 if the last error was a hangup (the line is closed). */
int tm_link_hung_up(const tm_link *l);

/* For implementations: record a printf-style message, return -1. */
int tm_link_fail(tm_link *l, const char *fmt, ...)
  __attribute__((format(printf, 2, 3)));
/* For implementations: the line closed ("NAME: port closed (hangup)"), -1. */
int tm_link_hangup(tm_link *l);

/* Constructors of the three implementations (used by tm_link_open). */
tm_link *tm_link_sp_open(const char *path, char *err, size_t errlen);
tm_link *tm_link_tty_open(const char *path, char *err, size_t errlen);
tm_link *tm_link_fake_open(const char *name, char *err, size_t errlen);

/* Helper for the implementations: allocate a link with OPS and IMPL. */
tm_link *tm_link_new(const tm_link_ops *ops, void *impl, const char *name);

#endif
