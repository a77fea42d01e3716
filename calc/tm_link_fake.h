/*
** tm_link_fake.h: the in-memory tm_link the unit tests script.
**
** A test opens "fake:NAME", queues what the "arm" will say and when, runs
** the protocol, and then inspects exactly which bytes were sent.  Each queued
** event becomes readable after the Nth write (1-based; 0 = at once), which is
** how a request/response exchange is scripted without threads or sleeps:
** a reply queued for write 2 cannot be read before the second command went
** out, and tm_link_flush_input drops only what was already readable.
** Timeouts cost no time: a read with nothing readable returns 0 at once, and
** the timeout it was given is kept for the test to check.
*/
#ifndef tm_link_fake_h
#define tm_link_fake_h

#include "tm_link.h"

/* Reply BYTES after write N. */
void tm_link_fake_reply(tm_link *l, int after_write, const char *bytes);
/* One read returns "timed out" after write N (even if data follows). */
void tm_link_fake_timeout(tm_link *l, int after_write);
/* From write N on, reads fail as an unplugged cable does. */
void tm_link_fake_unplug(tm_link *l, int after_write);
/* Write number N fails, once (0 = never). */
void tm_link_fake_fail_write(tm_link *l, int nth_write);
/* At most N bytes per read (short reads); 0 = no limit. */
void tm_link_fake_max_read(tm_link *l, size_t n);

/* A responder sees every write and may queue replies (after write N =
** tm_link_fake_writes(l): readable at once).  tm_link_fake_on_open makes
** every fake opened from now on call HOOK, so a test can give a responder
** to links that code under test opens itself (calc_connect). */
typedef void (*tm_link_fake_responder)(tm_link *l, const char *buf, size_t n, void *ctx);
void tm_link_fake_respond(tm_link *l, tm_link_fake_responder fn, void *ctx);
void tm_link_fake_on_open(void (*hook)(tm_link *l, void *ctx), void *ctx);

const char *tm_link_fake_sent(const tm_link *l);   /* everything written */
int tm_link_fake_writes(const tm_link *l);         /* number of writes */
int tm_link_fake_last_timeout(const tm_link *l);   /* ms of the last read */
int tm_link_fake_max_timeout(const tm_link *l);    /* longest read timeout */
int tm_link_fake_pending(const tm_link *l);        /* events never read */

#endif
