/*
** test_link_tty.c: cmocka tests of the termios link on an openpty pair.
**
** The test holds the master side and plays the arm by hand: bytes both
** ways, a read timeout that really waits (and no longer), and the hangup a
** client sees when the far side of the pty closes, which must be an error
** and not an endless run of timeouts.
*/
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <pty.h>
#include <cmocka.h>

#include "tm_link.h"

typedef struct pair {
  int master, slave;           /* openpty pair; the link opens the slave's name */
  char name[64];               /* slave path */
  tm_link *l;                  /* the link under test */
} pair;

static double now_ms(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static int setup(void **state)
{
  static pair p;
  char err[256];
  assert_int_equal(openpty(&p.master, &p.slave, p.name, NULL, NULL), 0);
  assert_string_equal(tm_link_kind_for(p.name), "tty");
  p.l = tm_link_open(p.name, err, sizeof err);
  assert_non_null(p.l);
  close(p.slave);                              /* the link holds its own fd */
  *state = &p;
  return 0;
}

static int teardown(void **state)
{
  pair *p = *state;
  tm_link_close(p->l);
  if (p->master >= 0) close(p->master);
  return 0;
}

static void bytes_both_ways(void **state)
{
  pair *p = *state;
  char buf[32];
  assert_int_equal(tm_link_write(p->l, "@READ\r", 6, 1000), 6);
  assert_int_equal(read(p->master, buf, sizeof buf), 6);
  assert_memory_equal(buf, "@READ\r", 6);      /* raw: CR not turned into LF */
  assert_int_equal(write(p->master, "1\r", 2), 2);
  assert_int_equal(tm_link_read(p->l, buf, sizeof buf, 1000), 2);
  assert_memory_equal(buf, "1\r", 2);
}

static void timeout_waits(void **state)
{
  pair *p = *state;
  char buf[8];
  double t0 = now_ms();
  assert_int_equal(tm_link_read(p->l, buf, sizeof buf, 150), 0);
  double dt = now_ms() - t0;
  assert_true(dt >= 140 && dt < 1000);
}

static void flush_drops_input(void **state)
{
  pair *p = *state;
  char buf[8];
  assert_int_equal(write(p->master, "stale\r", 6), 6);
  usleep(20000);
  assert_int_equal(tm_link_flush_input(p->l), 0);
  assert_int_equal(tm_link_read(p->l, buf, sizeof buf, 50), 0);
}

static void hangup_is_an_error(void **state)
{
  pair *p = *state;
  char buf[8];
  double t0 = now_ms();
  close(p->master);
  p->master = -1;
  assert_int_equal(tm_link_read(p->l, buf, sizeof buf, 5000), -1);
  assert_true(now_ms() - t0 < 1000);           /* at once, not after 5 s */
  assert_non_null(strstr(tm_link_error(p->l), "hangup"));
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test_setup_teardown(bytes_both_ways, setup, teardown),
    cmocka_unit_test_setup_teardown(timeout_waits, setup, teardown),
    cmocka_unit_test_setup_teardown(flush_drops_input, setup, teardown),
    cmocka_unit_test_setup_teardown(hangup_is_an_error, setup, teardown),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
