/*
** test_calc.c: cmocka tests of CALC (calc_core) against a simulated arm.
**
** The fake link's responder runs tmsim_arm, the same controller tmsim
** uses, in zero time; a test can make it press STOP part way through a
** move, fall silent, answer twice, restart, or lose the cable.  Checked:
** the speed mapping, range checks that send nothing, one @STEP per move
** with targets that do not drift, and each failure ending as stopped
** (actual pose from @READ, the fault named, how far the arm got) or lost
** (and then no motion until a reconnect).
*/
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "calc_core.h"
#include "tm_link_fake.h"
#include "tmsim_arm.h"

typedef struct sim {
  tmsim_arm arm;               /* the simulated controller */
  tmsim_motion m;              /* its move */
  char line[256];              /* command being received */
  size_t n;                    /* its length */
  double stop_after_ms;        /* >0: press STOP this far into the next move */
  int silent;                  /* 1: swallow the next move's reply */
  int twice;                   /* 1: answer the next move twice */
  int restart;                 /* 1: the controller restarts at the next move */
  int unplug;                  /* 1: cable out at the next move */
  int steps;                   /* @STEP commands seen */
} sim;

static sim S;

static void respond(tm_link *l, const char *buf, size_t n, void *ctx)
{
  static char reply[TMSIM_REPLY_MAX];
  sim *s = ctx;
  for (size_t i = 0; i < n; i++) {
    if (buf[i] != '\r') {
      if (s->n + 1 < sizeof s->line) s->line[s->n++] = buf[i];
      continue;
    }
    s->line[s->n] = '\0';
    s->n = 0;
    if (strncmp(s->line, "@STEP", 5) == 0) s->steps++;
    if (s->restart && strncmp(s->line, "@STEP", 5) == 0) {
      s->restart = 0;                          /* registers zero, no reply */
      memset(s->arm.reg, 0, sizeof s->arm.reg);
      continue;
    }
    if (tmsim_arm_command(&s->arm, s->line, reply, sizeof reply, &s->m) == 1) {
      if (s->unplug) { s->unplug = 0; tm_link_fake_unplug(l, 0); return; }
      if (s->stop_after_ms > 0) {
        tmsim_arm_advance(&s->arm, &s->m, s->stop_after_ms);
        tmsim_arm_stop(&s->arm, &s->m);
        s->stop_after_ms = 0;
      } else {
        while (tmsim_arm_advance(&s->arm, &s->m, 1e6)) {}
      }
      tmsim_arm_motion_reply(&s->m, reply, sizeof reply);
      if (s->silent) { s->silent = 0; continue; }
      if (s->twice) { s->twice = 0; tm_link_fake_reply(l, tm_link_fake_writes(l), reply); }
    }
    tm_link_fake_reply(l, tm_link_fake_writes(l), reply);
  }
}

static void hook(tm_link *l, void *ctx)
{
  tm_link_fake_respond(l, respond, ctx);
}

static int setup(void **state)
{
  char err[256];
  memset(&S, 0, sizeof S);
  tmsim_arm_init(&S.arm);
  tm_link_fake_on_open(hook, &S);
  *state = calc_connect("fake:arm", err, sizeof err);
  assert_non_null(*state);
  return 0;
}

static int teardown(void **state)
{
  calc_disconnect(*state);
  return 0;
}

static const tm_pose HOME = { 5, 0, 0, -90, 0, 0 };
static const tm_pose UP = { 5, 0, 5, -90, 0, 0 };
static const tm_pose FAR = { 30, 0, 0, -90, 0, 0 };

static void speed_mapping(void **state)
{
  (void)state;
  assert_int_equal(calc_speed_byte(0), 0);
  assert_int_equal(calc_speed_byte(1), 16);
  assert_int_equal(calc_speed_byte(14), 224);
  assert_int_equal(calc_speed_byte(15), 240);
  assert_int_equal(calc_speed_byte(99), 240);
  assert_int_equal(calc_speed_byte(-3), 0);
}

static void pure_kinematics(void **state)
{
  int32_t k[TM_NMOTORS];
  const char *why;
  tm_pose p;
  (void)state;
  assert_null(calc_check(&UP));
  assert_string_equal(calc_check(&FAR), "beyond reach");
  assert_int_equal(calc_ik(&UP, k, &why), 0);
  assert_int_equal(k[1], -1095);               /* Appendix E step 1 */
  assert_int_equal(k[2], -524);
  calc_fk(k, &p);
  assert_true(p.z > 4.99 && p.z < 5.01);
  assert_int_equal(calc_ik(&FAR, k, &why), -1);
}

static void rejected_sends_nothing(void **state)
{
  calc *c = *state;
  calc_result r;
  int before = tm_link_fake_writes(tm_proto_link(calc_proto(c)));
  assert_int_equal(calc_move(c, &FAR, 14, &r), CALC_REJECTED);
  assert_string_equal(r.reason, "beyond reach");
  assert_int_equal(tm_link_fake_writes(tm_proto_link(calc_proto(c))), before);
}

static void one_step_per_move_no_drift(void **state)
{
  calc *c = *state;
  calc_result r;
  int32_t k[TM_NMOTORS];
  const tm_pose path[] = {
    { 5, 0, 5, -90, 0, 0 }, { 5, 5, 5, -90, 0, 0 }, { 5, 5, 0, -90, 0, 1 },
    { 8, 0, 5, -90, 0, 1 }, { 2, -5, 5, -90, 0, 1 }, { 8, 0, 1, -90, 90, 1.5 },
    { 8, 0, 5, -90, 90, 3 },
  };
  for (size_t i = 0; i < sizeof path / sizeof path[0]; i++) {
    assert_int_equal(calc_move(c, &path[i], 13, &r), CALC_OK);
    calc_ik(&path[i], k, NULL);
    assert_memory_equal(S.arm.reg, k, sizeof k);   /* exactly the IK counts */
  }
  assert_int_equal(S.steps, 7);
  assert_int_equal(calc_move(c, &path[6], 13, &r), CALC_OK);   /* zero move: still one */
  assert_int_equal(S.steps, 8);
  assert_non_null(strstr(tm_link_fake_sent(tm_proto_link(calc_proto(c))), "@STEP 208,"));
}

static void stop_key_reports_actual(void **state)
{
  calc *c = *state;
  calc_result r;
  int32_t k[TM_NMOTORS];
  S.stop_after_ms = 500;
  assert_int_equal(calc_move(c, &UP, 15, &r), CALC_STOPPED);
  assert_true(r.known);
  assert_memory_equal(r.reg, S.arm.reg, sizeof r.reg);
  assert_true(r.actual.z > 0.1 && r.actual.z < 4.9);
  assert_int_equal(calc_ik(&r.actual, k, NULL), 0);   /* the point is where the arm is */
  for (int i = 0; i < TM_NMOTORS; i++) assert_in_range(k[i] - r.reg[i] + 1, 0, 2);
  assert_non_null(strstr(r.reason, "STOP"));
  assert_int_equal(r.fault, TM_FAULT_STOP_KEY);
  assert_int_equal(r.moved, TM_MOVED_PART);
  assert_int_equal(S.steps, 1);
  /* not lost: the next move continues from the real registers */
  assert_int_equal(calc_move(c, &UP, 15, &r), CALC_OK);
  assert_int_equal(S.steps, 2);
}

static int shoulder_fence(const int32_t reg[TM_NMOTORS], char *why, size_t n)
{
  if (reg[1] >= -500) return 0;
  snprintf(why, n, "test fence");
  return 1;
}

static void limit_reports_actual(void **state)
{
  calc *c = *state;
  calc_result r;
  S.arm.limit = shoulder_fence;             /* the arm stops at -500 */
  assert_int_equal(calc_move(c, &UP, 15, &r), CALC_STOPPED);
  assert_int_equal(r.fault, TM_FAULT_LIMIT);
  assert_int_equal(r.moved, TM_MOVED_PART);
  assert_string_equal(r.reason, "joint limit (the controller cut the move short)");
  assert_int_equal(r.reg[1], -500);
  assert_int_equal(S.steps, 1);
  /* from the fence, the same move is refused outright: not "stopped at X before X" */
  assert_int_equal(calc_move(c, &UP, 15, &r), CALC_STOPPED);
  assert_int_equal(r.moved, TM_MOVED_NONE);
  assert_string_equal(r.reason, "joint limit (the controller refused the move)");
}

static void silence_then_reread(void **state)
{
  calc *c = *state;
  calc_result r;
  S.silent = 1;
  assert_int_equal(calc_move(c, &UP, 15, &r), CALC_STOPPED);  /* moved, no reply */
  assert_non_null(strstr(r.reason, "timeout (no reply"));
  assert_int_equal(r.fault, TM_FAULT_TIMEOUT);
  assert_int_equal(r.moved, TM_MOVED_ALL);
  assert_true(r.known);
  assert_true(r.actual.z > 4.99);
  assert_int_equal(S.steps, 1);
}

/* A duplicated "done" is not taken for the next move's: the model never
** runs ahead of the arm. */
static void duplicate_is_a_fault(void **state)
{
  calc *c = *state;
  calc_result r;
  int32_t k[TM_NMOTORS];
  S.twice = 1;
  assert_int_equal(calc_move(c, &UP, 15, &r), CALC_STOPPED);
  assert_int_equal(r.fault, TM_FAULT_DUPLICATE);
  assert_int_equal(r.moved, TM_MOVED_ALL);
  assert_memory_equal(r.reg, S.arm.reg, sizeof r.reg);
  assert_int_equal(calc_move(c, &HOME, 15, &r), CALC_OK);     /* its own reply */
  calc_ik(&HOME, k, NULL);
  assert_memory_equal(S.arm.reg, k, sizeof k);
  assert_memory_equal(r.reg, S.arm.reg, sizeof r.reg);
  assert_int_equal(S.steps, 2);
}

static void restart_is_named(void **state)
{
  calc *c = *state;
  calc_result r;
  const tm_pose ahead = { 8, 0, 5, -90, 0, 0 };
  assert_int_equal(calc_move(c, &UP, 15, &r), CALC_OK);
  S.restart = 1;
  /* the registers were reset: they no longer say where a real arm is */
  assert_int_equal(calc_move(c, &ahead, 15, &r), CALC_LOST);
  assert_int_equal(r.fault, TM_FAULT_RESTART);
  assert_non_null(strstr(r.reason, "controller restart (the registers read back as zero"));
  assert_true(calc_is_lost(c));
  assert_int_equal(calc_move(c, &UP, 15, &r), CALC_LOST);      /* refused, and named */
  assert_int_equal(r.fault, TM_FAULT_RESTART);
  assert_int_equal(S.steps, 2);
  assert_int_equal(calc_read(c, &r), 0);                       /* zero, as the arm says */
  assert_memory_equal(r.reg, S.arm.reg, sizeof r.reg);
  assert_true(r.actual.x == 5 && r.actual.z == 0 && r.actual.grip == 0);
}

static void unplug_is_lost_until_reconnect(void **state)
{
  calc *c = *state;
  calc_result r;
  char err[256];
  S.unplug = 1;
  assert_int_equal(calc_move(c, &UP, 15, &r), CALC_LOST);
  assert_int_equal(r.fault, TM_FAULT_HANGUP);
  assert_false(r.known);
  assert_true(calc_is_lost(c));
  assert_int_equal(calc_move(c, &HOME, 15, &r), CALC_LOST);      /* refused */
  assert_non_null(strstr(r.reason, "reconnect"));
  assert_non_null(strstr(r.reason, "line closed"));
  assert_int_equal(r.fault, TM_FAULT_HANGUP);
  assert_int_equal(S.steps, 1);
  assert_int_equal(calc_move(c, &FAR, 15, &r), CALC_REJECTED);   /* still checked */
  calc_disconnect(c);
  *state = c = calc_connect("fake:again", err, sizeof err);     /* a new cable */
  assert_non_null(c);
  assert_false(calc_is_lost(c));
  assert_int_equal(calc_move(c, &HOME, 15, &r), CALC_OK);
}

static void read_reset_close(void **state)
{
  calc *c = *state;
  calc_result r;
  tm_pose open = { 5, 0, 0, -90, 0, 3 };
  assert_int_equal(calc_move(c, &open, 15, &r), CALC_OK);
  S.arm.object_in = 1.5;
  assert_int_equal(calc_close_grip(c, &r), CALC_OK);
  assert_true(r.actual.grip > 1.49 && r.actual.grip < 1.51);
  assert_int_equal(calc_read(c, &r), 0);
  assert_true(r.actual.grip > 1.49 && r.actual.grip < 1.51);
  assert_int_equal(calc_reset(c, &r), 0);
  assert_int_equal(S.arm.reg[5], 0);
}

static void connect_failures(void **state)
{
  char err[256];
  (void)state;
  tm_link_fake_on_open(NULL, NULL);          /* a fake nobody answers on */
  assert_null(calc_connect("fake:mute", err, sizeof err));
  assert_non_null(strstr(err, "no TeachMover answers"));
  assert_null(calc_connect("tty:/nonexistent", err, sizeof err));
  assert_non_null(strstr(err, "cannot open"));
  /* bad timeouts in the environment are refused at the door */
  tm_link_fake_on_open(hook, &S);
  setenv("TEACHMOVER_TIMEOUT_SCALE", "abc", 1);
  assert_null(calc_connect("fake:env", err, sizeof err));
  assert_non_null(strstr(err, "TEACHMOVER_TIMEOUT_SCALE=\"abc\" is not a number"));
  setenv("TEACHMOVER_TIMEOUT_SCALE", "0.5", 1);
  setenv("TEACHMOVER_REPLY_MS", "1e20", 1);
  assert_null(calc_connect("fake:env", err, sizeof err));
  assert_non_null(strstr(err, "TEACHMOVER_REPLY_MS"));
  setenv("TEACHMOVER_REPLY_MS", "250", 1);
  calc *c = calc_connect("fake:env", err, sizeof err);
  assert_non_null(c);
  assert_in_range(tm_link_fake_last_timeout(tm_proto_link(calc_proto(c))), 200, 250);
  calc_disconnect(c);
  unsetenv("TEACHMOVER_TIMEOUT_SCALE");
  unsetenv("TEACHMOVER_REPLY_MS");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(speed_mapping),
    cmocka_unit_test(pure_kinematics),
    cmocka_unit_test_setup_teardown(rejected_sends_nothing, setup, teardown),
    cmocka_unit_test_setup_teardown(one_step_per_move_no_drift, setup, teardown),
    cmocka_unit_test_setup_teardown(stop_key_reports_actual, setup, teardown),
    cmocka_unit_test_setup_teardown(limit_reports_actual, setup, teardown),
    cmocka_unit_test_setup_teardown(silence_then_reread, setup, teardown),
    cmocka_unit_test_setup_teardown(duplicate_is_a_fault, setup, teardown),
    cmocka_unit_test_setup_teardown(restart_is_named, setup, teardown),
    cmocka_unit_test_setup_teardown(unplug_is_lost_until_reconnect, setup, teardown),
    cmocka_unit_test_setup_teardown(read_reset_close, setup, teardown),
    cmocka_unit_test(connect_failures),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
