/*
** test_tmsim.c: cmocka tests of the simulated controller (tmsim_arm), no pty.
**
** Commands go in as lines and milliseconds of arm time; the tests check
** the replies, the registers part way through a move, the STOP key, the
** joint limits (stop at the limit, reply 0), @CLOSE meeting an object, and
** program memory round trips through @QWRITE, @QDUMP and @RUN.
*/
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "tm_kin.h"
#include "tmsim_arm.h"

static tmsim_arm arm;
static tmsim_motion m;
static char reply[TMSIM_REPLY_MAX];

static int setup(void **state)
{
  (void)state;
  tmsim_arm_init(&arm);
  memset(&m, 0, sizeof m);
  return 0;
}

/* Send LINE; if it moves, run it to the end.  Returns the reply. */
static const char *cmd(const char *line)
{
  if (tmsim_arm_command(&arm, line, reply, sizeof reply, &m) == 1) {
    while (tmsim_arm_advance(&arm, &m, 1000.0)) {}
    tmsim_arm_motion_reply(&m, reply, sizeof reply);
  }
  return reply;
}

static void read_at_home(void **state)
{
  (void)state;
  assert_string_equal(cmd("@READ"), "1\r0,0,0,0,0,0,0\r");
}

static void step_takes_arm_time(void **state)
{
  (void)state;
  /* Appendix E step 1 at speed 240: 1095 half-steps, 2 ms each */
  assert_int_equal(tmsim_arm_command(&arm, "@STEP 240,0,-1095,-524,0,0,-524", reply,
                                     sizeof reply, &m), 1);
  assert_true(tmsim_arm_advance(&arm, &m, 1095.0));        /* half way */
  assert_in_range(arm.reg[1], -549, -546);
  assert_in_range(arm.reg[2], -263, -261);
  assert_false(tmsim_arm_advance(&arm, &m, 1095.0));
  assert_int_equal(m.result, 1);
  assert_string_equal(cmd("@READ"), "1\r0,-1095,-524,0,0,-524,0\r");
}

static void stop_key_keeps_partial(void **state)
{
  (void)state;
  tmsim_arm_command(&arm, "@STEP 240,0,-1000,0,0,0,0", reply, sizeof reply, &m);
  tmsim_arm_advance(&arm, &m, 600.0);
  tmsim_arm_stop(&arm, &m);
  assert_false(m.active);
  tmsim_arm_motion_reply(&m, reply, sizeof reply);
  assert_string_equal(reply, "2\r");
  assert_int_equal(arm.reg[1], -300);
  assert_string_equal(cmd("@READ"), "1\r0,-300,0,0,0,0,1792\r");   /* key 7 = Stop */
}

static void limit_stops_at_the_limit(void **state)
{
  long open3 = (long)(3.0 * tm_default_consts()->c[5] + 0.5);
  (void)state;
  assert_string_equal(cmd("@STEP 240,0,0,0,0,0,2000"), "0\r");   /* grip beyond 3 in */
  assert_in_range(arm.reg[5], open3 - 1, open3 + 4);
  assert_non_null(strstr(m.why, "grip"));
  /* the base stops near 90 degrees: 1125 * pi/2 = 1767 */
  assert_string_equal(cmd("@STEP 240,-3000,0,0,0,0,0"), "0\r");
  assert_in_range(arm.reg[0], -1768, -1760);
  /* and can move back from there */
  assert_string_equal(cmd("@STEP 240,100,0,0,0,0,0"), "1\r");
}

static void injected_cut(void **state)
{
  (void)state;
  /* a joint limit half way: reply 0, half the move done */
  tmsim_arm_command(&arm, "@STEP 240,400,0,0,0,0,0", reply, sizeof reply, &m);
  tmsim_arm_cut(&m, -1, 0);
  while (tmsim_arm_advance(&arm, &m, 1000.0)) {}
  assert_int_equal(m.result, 0);
  assert_int_equal(arm.reg[0], 200);
  /* the STOP key after 100 half-steps: reply 2, key 7 */
  tmsim_arm_command(&arm, "@STEP 240,-400,0,0,0,0,0", reply, sizeof reply, &m);
  tmsim_arm_cut(&m, 100, 2);
  while (tmsim_arm_advance(&arm, &m, 1000.0)) {}
  assert_int_equal(m.result, 2);
  assert_int_equal(arm.reg[0], 100);
  assert_int_equal(arm.last_key, 7);
  /* refused outright: K = 0 */
  tmsim_arm_command(&arm, "@STEP 240,10,0,0,0,0,0", reply, sizeof reply, &m);
  tmsim_arm_cut(&m, 0, 0);
  while (tmsim_arm_advance(&arm, &m, 1000.0)) {}
  assert_int_equal(m.result, 0);
  assert_int_equal(arm.reg[0], 100);
}

/* A mark pauses the move once at an exact half-step, still moving; the
** next advance runs it to its end as if nothing happened. */
static void injected_mark(void **state)
{
  (void)state;
  tmsim_arm_command(&arm, "@STEP 240,400,0,0,0,0,0", reply, sizeof reply, &m);
  tmsim_arm_mark(&m, 150);
  assert_int_equal(tmsim_arm_advance(&arm, &m, 1e9), 1);
  assert_true(m.at_mark);
  assert_int_equal(arm.reg[0], 150);
  m.at_mark = 0;
  while (tmsim_arm_advance(&arm, &m, 1e9)) assert_false(m.at_mark);
  assert_int_equal(m.result, 1);
  assert_int_equal(arm.reg[0], 400);
  /* past the end: at the end, before the reply */
  tmsim_arm_command(&arm, "@STEP 240,-10,0,0,0,0,0", reply, sizeof reply, &m);
  tmsim_arm_mark(&m, 99);
  assert_int_equal(tmsim_arm_advance(&arm, &m, 1e9), 1);
  assert_true(m.at_mark);
  assert_int_equal(arm.reg[0], 390);
  m.at_mark = 0;
  assert_int_equal(tmsim_arm_advance(&arm, &m, 1e9), 0);
  assert_int_equal(m.result, 1);
}

static void close_meets_object(void **state)
{
  long open3 = (long)(3.0 * tm_default_consts()->c[5]);
  char line[64];
  (void)state;
  snprintf(line, sizeof line, "@STEP 240,0,0,0,0,0,%ld", open3);
  assert_string_equal(cmd(line), "1\r");
  arm.object_in = 1.5;
  assert_string_equal(cmd("@CLOSE"), "1\r");
  assert_int_equal(arm.reg[5] - arm.reg[2], 556);              /* 1.5 in * 370.9 */
  arm.object_in = -1;                                          /* taken away */
  assert_string_equal(cmd("@CLOSE"), "1\r");
  assert_int_equal(arm.reg[5] - arm.reg[2], 0);                /* fully closed */
  assert_string_equal(cmd("@CLOSE"), "1\r");                   /* nothing to do */
}

static void program_memory(void **state)
{
  (void)state;
  assert_string_equal(cmd("@QWRITE 0,8705,256,0,0,0,0,0"), "1\r");
  assert_string_equal(cmd("@QWRITE 1,8705,-18176,244,-3072,-1280,253,-768"), "1\r");
  assert_string_equal(cmd("@QWRITE 2,8705,47360,244,62464,64256,253,64768"), "1\r"); /* unsigned */
  assert_string_equal(cmd("@QWRITE 126,0,0,0,0,0,0,0"), "0\r");
  assert_string_equal(cmd("@QWRITE 3,1,2"), "0\r");
  cmd("@QDUMP");
  assert_non_null(strstr(reply, "\r1,8705,-18176,244,-3072,-1280,253,-768\r"));
  assert_non_null(strstr(reply, "\r2,8705,-18176,244,-3072,-1280,253,-768\r"));
  assert_non_null(strstr(reply, "\r125,0,0,0,0,0,0,0\r"));
  assert_int_equal(strncmp(reply, "1\r0,8705,256,0,0,0,0,0\r", 23), 0);
  /* @RUN: step 0 (J2 = +1), then steps 1 and 2, then the empty step 3 ends it */
  assert_string_equal(cmd("@RUN"), "1\r");
  assert_string_equal(cmd("@READ"), "1\r0,-1095,-524,0,0,-524,0\r");
  assert_string_equal(cmd("@RUN 0"), "1\r");
  assert_string_equal(cmd("@RUN 200"), "0\r");
}

static void run_can_be_stopped(void **state)
{
  (void)state;
  cmd("@QWRITE 0,8705,-18176,244,-3072,-1280,253,-768");
  assert_int_equal(tmsim_arm_command(&arm, "@RUN", reply, sizeof reply, &m), 1);
  tmsim_arm_advance(&arm, &m, 100.0);
  tmsim_arm_stop(&arm, &m);
  assert_int_equal(m.result, 2);
  assert_true(arm.reg[1] < 0 && arm.reg[1] > -1095);
}

static void commands_and_errors(void **state)
{
  (void)state;
  assert_string_equal(cmd("@STEP 1,2"), "0\r");
  assert_string_equal(cmd("@STEP 240,1,2,3,4,5,99999"), "0\r");
  assert_string_equal(cmd("@STEP 240,x,2,3,4,5,6"), "0\r");
  assert_string_equal(cmd("@STEP 241,0,0,0,0,0,0"), "0\r");          /* speed 0..240 */
  assert_string_equal(cmd("@STEP 4294967536,0,0,0,0,0,0"), "0\r");   /* not 240 mod 2^32 */
  assert_string_equal(cmd("@RUN 4294967296"), "0\r");                /* not step 0 */
  assert_string_equal(cmd("@RUN 1,2"), "0\r");
  assert_string_equal(cmd("@FOO"), "0\r");
  assert_string_equal(cmd("#READ"), "");                       /* another arm's */
  assert_string_equal(cmd(""), "");
  assert_string_equal(cmd("@STEP 240, 1, 2, 0, 0, 0, 2,"), "1\r");   /* lenient */
  assert_string_equal(cmd("@STEP 240,0,0,0,0,0,0,21"), "1\r");
  assert_int_equal(arm.out_bits, 21);
  assert_string_equal(cmd("@RESET, 0"), "1\r");
  assert_string_equal(cmd("@READ"), "1\r0,0,0,0,0,0,0\r");
  assert_false(arm.powered);
  assert_string_equal(cmd("@SET"), "1\r");
  assert_true(arm.pendant);
  assert_string_equal(cmd("@DELAY 5"), "1\r");
  assert_string_equal(cmd("@ARM #"), "1\r");
  assert_string_equal(cmd("@READ"), "");
  assert_string_equal(cmd("#READ"), "1\r0,0,0,0,0,0,0\r");
  assert_string_equal(cmd("#ARM"), "0\r");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test_setup(read_at_home, setup),
    cmocka_unit_test_setup(step_takes_arm_time, setup),
    cmocka_unit_test_setup(stop_key_keeps_partial, setup),
    cmocka_unit_test_setup(limit_stops_at_the_limit, setup),
    cmocka_unit_test_setup(injected_cut, setup),
    cmocka_unit_test_setup(injected_mark, setup),
    cmocka_unit_test_setup(close_meets_object, setup),
    cmocka_unit_test_setup(program_memory, setup),
    cmocka_unit_test_setup(run_can_be_stopped, setup),
    cmocka_unit_test_setup(commands_and_errors, setup),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
