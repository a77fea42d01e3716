/*
** tm_link_fake.c: the in-memory tm_link implementation for unit tests.
**
** An event queue stands in for the arm (see tm_link_fake.h for the rules);
** the bytes written are appended to one growing buffer.  Nothing here
** sleeps or touches a file descriptor, so the protocol tests run in
** microseconds and cover timeouts, garbage, short reads and unplugging.
*/
#include "tm_link_fake.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { EV_DATA, EV_TIMEOUT, EV_UNPLUG };

typedef struct fake_event {
  int type;                    /* EV_DATA, EV_TIMEOUT or EV_UNPLUG */
  int after;                   /* readable once this many writes happened */
  char *bytes;                 /* EV_DATA: the bytes (NUL-terminated) */
  size_t pos;                  /* EV_DATA: how many were read already */
  struct fake_event *next;     /* queue link */
} fake_event;

typedef struct fake_impl {
  fake_event *head;            /* queue of events, oldest first */
  char *sent;                  /* everything written, NUL-terminated */
  size_t nsent;                /* its length */
  int writes;                  /* number of write calls that succeeded */
  int fail_write;              /* write number that fails, 0 = none */
  size_t max_read;             /* cap on bytes per read, 0 = none */
  int last_timeout;            /* timeout_ms of the last read */
  int max_timeout;             /* the longest timeout_ms asked for */
  tm_link_fake_responder respond; /* sees every write, or NULL */
  void *respond_ctx;           /* its context */
} fake_impl;

static fake_impl *impl_of(const tm_link *l)
{
  return (fake_impl *)l->impl;
}

static void push(tm_link *l, int type, int after, const char *bytes)
{
  fake_impl *f = impl_of(l);
  fake_event *e = calloc(1, sizeof *e), **p = &f->head;
  if (e == NULL) abort();
  e->type = type;
  e->after = after;
  if (bytes && (e->bytes = strdup(bytes)) == NULL) abort();
  while (*p) p = &(*p)->next;
  *p = e;
}

void tm_link_fake_reply(tm_link *l, int after_write, const char *bytes)
{
  push(l, EV_DATA, after_write, bytes);
}

void tm_link_fake_timeout(tm_link *l, int after_write)
{
  push(l, EV_TIMEOUT, after_write, NULL);
}

void tm_link_fake_unplug(tm_link *l, int after_write)
{
  push(l, EV_UNPLUG, after_write, NULL);
}

void tm_link_fake_fail_write(tm_link *l, int nth_write)
{
  impl_of(l)->fail_write = nth_write;
}

void tm_link_fake_max_read(tm_link *l, size_t n)
{
  impl_of(l)->max_read = n;
}

const char *tm_link_fake_sent(const tm_link *l)
{
  return impl_of(l)->sent ? impl_of(l)->sent : "";
}

int tm_link_fake_writes(const tm_link *l)
{
  return impl_of(l)->writes;
}

int tm_link_fake_last_timeout(const tm_link *l)
{
  return impl_of(l)->last_timeout;
}

int tm_link_fake_max_timeout(const tm_link *l)
{
  return impl_of(l)->max_timeout;
}

int tm_link_fake_pending(const tm_link *l)
{
  int n = 0;
  for (fake_event *e = impl_of(l)->head; e; e = e->next) n++;
  return n;
}

static void (*open_hook)(tm_link *l, void *ctx);  /* tm_link_fake_on_open */
static void *open_ctx;

void tm_link_fake_respond(tm_link *l, tm_link_fake_responder fn, void *ctx)
{
  impl_of(l)->respond = fn;
  impl_of(l)->respond_ctx = ctx;
}

void tm_link_fake_on_open(void (*hook)(tm_link *l, void *ctx), void *ctx)
{
  open_hook = hook;
  open_ctx = ctx;
}

static void pop(fake_impl *f)
{
  fake_event *e = f->head;
  f->head = e->next;
  free(e->bytes);
  free(e);
}

static int fake_write(tm_link *l, const char *buf, size_t n, int timeout_ms)
{
  fake_impl *f = impl_of(l);
  (void)timeout_ms;
  if (f->fail_write == f->writes + 1) {
    f->fail_write = 0;                           /* fails once */
    return tm_link_fail(l, "%s: write: Input/output error", l->name);
  }
  for (fake_event *e = f->head; e; e = e->next)
    if (e->type == EV_UNPLUG && e->after <= f->writes)
      return tm_link_hangup(l);
  char *s = realloc(f->sent, f->nsent + n + 1);
  if (s == NULL) abort();
  memcpy(s + f->nsent, buf, n);
  f->nsent += n;
  s[f->nsent] = '\0';
  f->sent = s;
  f->writes++;
  if (f->respond) f->respond(l, buf, n, f->respond_ctx);
  return (int)n;
}

static int fake_read(tm_link *l, char *buf, size_t n, int timeout_ms)
{
  fake_impl *f = impl_of(l);
  fake_event *e = f->head;
  f->last_timeout = timeout_ms;
  if (timeout_ms > f->max_timeout) f->max_timeout = timeout_ms;
  if (e == NULL || e->after > f->writes) return 0;
  if (e->type == EV_TIMEOUT) { pop(f); return 0; }
  if (e->type == EV_UNPLUG)
    return tm_link_hangup(l);
  size_t left = strlen(e->bytes) - e->pos;
  if (f->max_read && n > f->max_read) n = f->max_read;
  if (n > left) n = left;
  memcpy(buf, e->bytes + e->pos, n);
  e->pos += n;
  if (e->pos == strlen(e->bytes)) pop(f);
  return (int)n;
}

static int fake_flush_input(tm_link *l)
{
  fake_impl *f = impl_of(l);
  while (f->head && f->head->type == EV_DATA && f->head->after <= f->writes)
    pop(f);
  return 0;
}

static void fake_close(tm_link *l)
{
  fake_impl *f = impl_of(l);
  while (f->head) pop(f);
  free(f->sent);
  free(f);
}

static const tm_link_ops fake_ops = {
  "fake", fake_write, fake_read, fake_flush_input, fake_close
};

tm_link *tm_link_fake_open(const char *name, char *err, size_t errlen)
{
  fake_impl *f = calloc(1, sizeof *f);
  tm_link *l = f ? tm_link_new(&fake_ops, f, name) : NULL;
  if (l == NULL) {
    snprintf(err, errlen, "fake:%s: out of memory", name);
    free(f);
  } else if (open_hook) {
    open_hook(l, open_ctx);
  }
  return l;
}
