/*
** test_link_sp.c: cmocka tests of the libserialport glue, sp_* wrapped.
**
** Linked with -Wl,--wrap=sp_<name> for every libserialport call that
** tm_link_sp.c makes, so each __wrap_ below replaces the library: the test
** queues return values with will_return() and checks the arguments that
** matter (9600 8N1, no flow control, a timeout never 0 = forever).  This
** reaches the error paths a real port cannot be made to take on demand.
*/
#include <errno.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include <libserialport.h>

#include "tm_link.h"

/* ---- the wrapped library -------------------------------------------- */

static struct sp_port *fake_port = (struct sp_port *)0x5e71a1;

enum sp_return __wrap_sp_get_port_by_name(const char *name, struct sp_port **p);
enum sp_return __wrap_sp_open(struct sp_port *p, enum sp_mode mode);
enum sp_return __wrap_sp_close(struct sp_port *p);
void __wrap_sp_free_port(struct sp_port *p);
enum sp_return __wrap_sp_set_baudrate(struct sp_port *p, int baud);
enum sp_return __wrap_sp_set_bits(struct sp_port *p, int bits);
enum sp_return __wrap_sp_set_parity(struct sp_port *p, enum sp_parity parity);
enum sp_return __wrap_sp_set_stopbits(struct sp_port *p, int stopbits);
enum sp_return __wrap_sp_set_flowcontrol(struct sp_port *p, enum sp_flowcontrol fc);
enum sp_return __wrap_sp_blocking_write(struct sp_port *p, const void *buf, size_t n,
                                        unsigned int timeout_ms);
enum sp_return __wrap_sp_blocking_read_next(struct sp_port *p, void *buf, size_t n,
                                            unsigned int timeout_ms);
enum sp_return __wrap_sp_flush(struct sp_port *p, enum sp_buffer b);
int __wrap_sp_last_error_code(void);
char *__wrap_sp_last_error_message(void);
void __wrap_sp_free_error_message(char *m);

enum sp_return __wrap_sp_get_port_by_name(const char *name, struct sp_port **p)
{
  check_expected_ptr(name);
  *p = fake_port;
  return mock_type(enum sp_return);
}

enum sp_return __wrap_sp_open(struct sp_port *p, enum sp_mode mode)
{
  assert_ptr_equal(p, fake_port);
  assert_int_equal(mode, SP_MODE_READ_WRITE);
  return mock_type(enum sp_return);
}

enum sp_return __wrap_sp_close(struct sp_port *p)
{
  assert_ptr_equal(p, fake_port);
  function_called();
  return SP_OK;
}

void __wrap_sp_free_port(struct sp_port *p)
{
  assert_ptr_equal(p, fake_port);
  function_called();
}

enum sp_return __wrap_sp_set_baudrate(struct sp_port *p, int baud)
{
  (void)p;
  assert_int_equal(baud, 9600);
  return mock_type(enum sp_return);
}

enum sp_return __wrap_sp_set_bits(struct sp_port *p, int bits)
{
  (void)p;
  assert_int_equal(bits, 8);
  return mock_type(enum sp_return);
}

enum sp_return __wrap_sp_set_parity(struct sp_port *p, enum sp_parity parity)
{
  (void)p;
  assert_int_equal(parity, SP_PARITY_NONE);
  return mock_type(enum sp_return);
}

enum sp_return __wrap_sp_set_stopbits(struct sp_port *p, int stopbits)
{
  (void)p;
  assert_int_equal(stopbits, 1);
  return mock_type(enum sp_return);
}

enum sp_return __wrap_sp_set_flowcontrol(struct sp_port *p, enum sp_flowcontrol fc)
{
  (void)p;
  assert_int_equal(fc, SP_FLOWCONTROL_NONE);
  return mock_type(enum sp_return);
}

enum sp_return __wrap_sp_blocking_write(struct sp_port *p, const void *buf, size_t n,
                                        unsigned int timeout_ms)
{
  (void)p; (void)n;
  check_expected_ptr(buf);
  assert_true(timeout_ms > 0);
  return mock_type(enum sp_return);
}

enum sp_return __wrap_sp_blocking_read_next(struct sp_port *p, void *buf, size_t n,
                                            unsigned int timeout_ms)
{
  const char *data;
  int r;
  (void)p;
  check_expected(timeout_ms);
  r = mock_type(int);
  data = mock_ptr_type(const char *);
  if (r > 0) {
    assert_true((size_t)r <= n);
    memcpy(buf, data, (size_t)r);
  }
  return (enum sp_return)r;
}

enum sp_return __wrap_sp_flush(struct sp_port *p, enum sp_buffer b)
{
  (void)p;
  assert_int_equal(b, SP_BUF_INPUT);
  return mock_type(enum sp_return);
}

/* The errno behind an SP_ERR_FAIL: busy unless a test says otherwise. */
static int last_code = EBUSY;

int __wrap_sp_last_error_code(void)
{
  return last_code;
}

char *__wrap_sp_last_error_message(void)
{
  return strdup("Device or resource busy");
}

void __wrap_sp_free_error_message(char *m)
{
  free(m);
}

/* ---- helpers -------------------------------------------------------- */

static void expect_config_ok(void)
{
  will_return(__wrap_sp_set_baudrate, SP_OK);
  will_return(__wrap_sp_set_bits, SP_OK);
  will_return(__wrap_sp_set_parity, SP_OK);
  will_return(__wrap_sp_set_stopbits, SP_OK);
  will_return(__wrap_sp_set_flowcontrol, SP_OK);
}

static tm_link *open_ok(void)
{
  char err[256];
  tm_link *l;
  expect_string(__wrap_sp_get_port_by_name, name, "/dev/ttyUSB0");
  will_return(__wrap_sp_get_port_by_name, SP_OK);
  will_return(__wrap_sp_open, SP_OK);
  expect_config_ok();
  l = tm_link_open("sp:/dev/ttyUSB0", err, sizeof err);
  assert_non_null(l);
  assert_string_equal(l->ops->kind, "sp");
  return l;
}

static void close_it(tm_link *l)
{
  expect_function_call(__wrap_sp_close);
  expect_function_call(__wrap_sp_free_port);
  tm_link_close(l);
}

/* ---- tests ---------------------------------------------------------- */

static void open_configures_9600_8n1(void **state)
{
  (void)state;
  close_it(open_ok());
}

static void lookup_fails(void **state)
{
  char err[256];
  (void)state;
  expect_string(__wrap_sp_get_port_by_name, name, "/dev/pts/3");
  will_return(__wrap_sp_get_port_by_name, SP_ERR_ARG);
  assert_null(tm_link_open("sp:/dev/pts/3", err, sizeof err));
  assert_string_equal(err, "/dev/pts/3: lookup: not a serial device");
}

static void open_fails_with_os_message(void **state)
{
  char err[256];
  (void)state;
  expect_string(__wrap_sp_get_port_by_name, name, "/dev/ttyUSB0");
  will_return(__wrap_sp_get_port_by_name, SP_OK);
  will_return(__wrap_sp_open, SP_ERR_FAIL);
  expect_function_call(__wrap_sp_free_port);
  assert_null(tm_link_open("sp:/dev/ttyUSB0", err, sizeof err));
  assert_string_equal(err, "/dev/ttyUSB0: open: Device or resource busy");
}

static void config_fails_closes(void **state)
{
  char err[256];
  (void)state;
  expect_string(__wrap_sp_get_port_by_name, name, "/dev/ttyUSB0");
  will_return(__wrap_sp_get_port_by_name, SP_OK);
  will_return(__wrap_sp_open, SP_OK);
  will_return(__wrap_sp_set_baudrate, SP_OK);
  will_return(__wrap_sp_set_bits, SP_OK);
  will_return(__wrap_sp_set_parity, SP_ERR_SUPP);
  expect_function_call(__wrap_sp_close);
  expect_function_call(__wrap_sp_free_port);
  assert_null(tm_link_open("sp:/dev/ttyUSB0", err, sizeof err));
  assert_string_equal(err, "/dev/ttyUSB0: set parity: not supported");
}

static void write_paths(void **state)
{
  tm_link *l = open_ok();
  (void)state;
  expect_string(__wrap_sp_blocking_write, buf, "@READ\r");
  will_return(__wrap_sp_blocking_write, 6);
  assert_int_equal(tm_link_write(l, "@READ\r", 6, 2000), 6);
  expect_string(__wrap_sp_blocking_write, buf, "@READ\r");
  will_return(__wrap_sp_blocking_write, 2);                   /* short: timed out */
  assert_int_equal(tm_link_write(l, "@READ\r", 6, 2000), -1);
  assert_string_equal(tm_link_error(l), "/dev/ttyUSB0: write timed out");
  expect_string(__wrap_sp_blocking_write, buf, "@READ\r");
  will_return(__wrap_sp_blocking_write, SP_ERR_FAIL);
  assert_int_equal(tm_link_write(l, "@READ\r", 6, 2000), -1);
  assert_string_equal(tm_link_error(l), "/dev/ttyUSB0: write: Device or resource busy");
  close_it(l);
}

static void read_paths(void **state)
{
  tm_link *l = open_ok();
  char buf[16];
  (void)state;
  expect_value(__wrap_sp_blocking_read_next, timeout_ms, 500);
  will_return(__wrap_sp_blocking_read_next, 2);
  will_return(__wrap_sp_blocking_read_next, "1\r");
  assert_int_equal(tm_link_read(l, buf, sizeof buf, 500), 2);
  assert_memory_equal(buf, "1\r", 2);
  expect_value(__wrap_sp_blocking_read_next, timeout_ms, 1);    /* never 0 = forever */
  will_return(__wrap_sp_blocking_read_next, 0);
  will_return(__wrap_sp_blocking_read_next, "");
  assert_int_equal(tm_link_read(l, buf, sizeof buf, 0), 0);
  expect_value(__wrap_sp_blocking_read_next, timeout_ms, 100);
  will_return(__wrap_sp_blocking_read_next, SP_ERR_FAIL);
  will_return(__wrap_sp_blocking_read_next, "");
  assert_int_equal(tm_link_read(l, buf, sizeof buf, 100), -1);
  assert_string_equal(tm_link_error(l), "/dev/ttyUSB0: read: Device or resource busy");
  assert_false(tm_link_hung_up(l));
  /* an unplugged adapter: the OS says EIO (or ENXIO, ENODEV) */
  for (int i = 0; i < 3; i++) {
    last_code = i == 0 ? EIO : i == 1 ? ENXIO : ENODEV;
    expect_value(__wrap_sp_blocking_read_next, timeout_ms, 100);
    will_return(__wrap_sp_blocking_read_next, SP_ERR_FAIL);
    will_return(__wrap_sp_blocking_read_next, "");
    assert_int_equal(tm_link_read(l, buf, sizeof buf, 100), -1);
    assert_string_equal(tm_link_error(l), "/dev/ttyUSB0: port closed (hangup)");
    assert_true(tm_link_hung_up(l));
    expect_string(__wrap_sp_blocking_write, buf, "@READ\r");
    will_return(__wrap_sp_blocking_write, SP_ERR_FAIL);
    assert_int_equal(tm_link_write(l, "@READ\r", 6, 2000), -1);
    assert_true(tm_link_hung_up(l));
  }
  last_code = EBUSY;
  will_return(__wrap_sp_flush, SP_OK);
  assert_int_equal(tm_link_flush_input(l), 0);
  will_return(__wrap_sp_flush, SP_ERR_ARG);
  assert_int_equal(tm_link_flush_input(l), -1);
  assert_string_equal(tm_link_error(l), "/dev/ttyUSB0: flush: not a serial device");
  close_it(l);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(open_configures_9600_8n1),
    cmocka_unit_test(lookup_fails),
    cmocka_unit_test(open_fails_with_os_message),
    cmocka_unit_test(config_fails_closes),
    cmocka_unit_test(write_paths),
    cmocka_unit_test(read_paths),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
