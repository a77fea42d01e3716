/*
** test_proto.c: cmocka tests of the TeachMover protocol against the fake link.
**
** Every reply code, timeouts, garbage, partial and split replies, short
** reads, duplicated replies, line noise, a controller restart, an
** unplugged cable and a late reply, plus the pure formatting, parsing,
** packing and number-parsing functions.  The rules under test above all: a
** move is sent exactly once, a "done" is checked by @READ, and whatever
** goes wrong the caller learns which fault it was and the registers from
** @READ, or that they are unknown.
*/
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "tm_link_fake.h"
#include "tm_proto.h"

static const int32_t MOVE[TM_NMOTORS] = { 0, -1095, -524, 0, 0, -524 };
/* The setup's registers plus MOVE: the @READ that confirms a "done". */
#define AT_TARGET "1\r10,-1075,-494,40,50,-464,0\r"
/* Where the setup's arm is after about 320 half-steps of MOVE. */
#define PART_WAY "1\r10,-300,-123,40,50,-93,1792\r"
/* tmsim's line noise, however it reached the host after the move's reply. */
#define NOISE_AFTER "line noise (3 stray bytes \"\\x15\\xfe\\x80\" after the reply to @STEP)"

static int count(const char *hay, const char *needle)
{
  int n = 0;
  for (const char *s = hay; (s = strstr(s, needle)) != NULL; s++) n++;
  return n;
}

/* A session on a fake link whose registers are known: (10,20,30,40,50,60). */
static int setup(void **state)
{
  char err[256];
  tm_proto *p = tm_proto_open("fake:arm", err, sizeof err);
  assert_non_null(p);
  tm_link_fake_reply(tm_proto_link(p), 1, "1\r10,20,30,40,50,60,0\r");
  assert_int_equal(tm_proto_read(p, NULL, NULL), 0);
  *state = p;
  return 0;
}

static int teardown(void **state)
{
  tm_proto_close(*state);
  return 0;
}

/* ---- pure functions -------------------------------------------------- */

static void format_step(void **state)
{
  char buf[128];
  int32_t j[TM_NMOTORS] = { 1, -2, 3, -4, 5, -6 };
  (void)state;
  tm_proto_format_step(buf, sizeof buf, '@', 221, j, -1);
  assert_string_equal(buf, "@STEP 221,1,-2,3,-4,5,-6\r");
  tm_proto_format_step(buf, sizeof buf, '#', 300, j, 5);
  assert_string_equal(buf, "#STEP 240,1,-2,3,-4,5,-6,5\r");
}

static void parse_ints(void **state)
{
  long v[8];
  (void)state;
  assert_int_equal(tm_proto_parse_ints("240, 100, 0,-5", v, 8), 4);
  assert_int_equal(v[3], -5);
  assert_int_equal(tm_proto_parse_ints("", v, 8), 0);
  assert_int_equal(tm_proto_parse_ints("1,2,x", v, 8), -1);
  assert_int_equal(tm_proto_parse_ints("1,2,3", v, 2), -1);
  assert_int_equal(tm_proto_parse_ints("- 1", v, 8), -1);
  assert_int_equal(tm_proto_parse_ints("99999999999999999999999", v, 8), -1);
  assert_int_equal(tm_proto_parse_status("1"), 1);
  assert_int_equal(tm_proto_parse_status(" 2 "), 2);
  assert_int_equal(tm_proto_parse_status("0"), 0);
  assert_int_equal(tm_proto_parse_status("3"), -1);
  assert_int_equal(tm_proto_parse_status("1,2"), -1);
  assert_int_equal(tm_proto_parse_status("OK"), -1);
}

static void strict_numbers(void **state)
{
  double d = 7;
  long v = 7;
  (void)state;
  assert_int_equal(tm_parse_double("1.5", 0, 3, &d), 0);
  assert_true(d == 1.5);
  assert_int_equal(tm_parse_double("-0.25e1", -3, 3, &d), 0);
  assert_true(d == -2.5);
  const char *bad_d[] = { "", " 1", "1 ", "1x", "abc", "nan", "inf", "-inf", "1e400", "4", "0x", NULL };
  for (int i = 0; bad_d[i]; i++) assert_int_equal(tm_parse_double(bad_d[i], 0, 3, &d), -1);
  assert_true(d == -2.5);                        /* untouched */
  assert_int_equal(tm_parse_long("15", 0, 15, &v), 0);
  assert_int_equal(v, 15);
  assert_int_equal(tm_parse_long("-32768", INT16_MIN, INT16_MAX, &v), 0);
  const char *bad_l[] = { "", "16", "-1", "1.0", "1e20", "abc", " 3", "3 ", "0x3",
                          "99999999999999999999", NULL };
  for (int i = 0; bad_l[i]; i++) assert_int_equal(tm_parse_long(bad_l[i], 0, 15, &v), -1);
  assert_int_equal(tm_parse_long(NULL, 0, 15, &v), -1);
  assert_int_equal(v, -32768);
}

static void fault_names(void **state)
{
  (void)state;
  assert_string_equal(tm_fault_name(TM_FAULT_LIMIT), "joint_limit");
  assert_string_equal(tm_fault_str(TM_FAULT_LIMIT), "joint limit");
  assert_string_equal(tm_fault_name(TM_FAULT_STOP_KEY), "stop_key");
  assert_string_equal(tm_fault_str(TM_FAULT_HANGUP), "line closed");
  assert_string_equal(tm_fault_name(TM_FAULT_RESTART), "restart");
  assert_string_equal(tm_fault_name((tm_fault)99), "unknown");
  assert_string_equal(tm_moved_name(TM_MOVED_NONE), "none");
  assert_string_equal(tm_moved_name(TM_MOVED_OFF), "off");
}

static void pack_words(void **state)
{
  /* Appendix E step 1 and docs/teachmover.md §5's example. */
  int32_t s1[TM_NMOTORS] = { 0, -1095, -524, 0, 0, -524 }, ex[TM_NMOTORS] = { 100, -200, 0, 0, 0, 0 };
  int16_t w[TM_PROG_WORDS], e1[TM_PROG_WORDS] = { 8705, -18176, 244, -3072, -1280, 253, -768 };
  int32_t back[TM_NMOTORS];
  int speed;
  (void)state;
  tm_proto_pack(221, s1, w);
  assert_memory_equal(w, e1, sizeof w);
  assert_int_equal(tm_proto_unpack(w, &speed, back), 1);
  assert_int_equal(speed, 221);
  assert_memory_equal(back, s1, sizeof back);
  tm_proto_pack(240, ex, w);
  assert_int_equal((uint16_t)w[0], 3841);
  assert_int_equal((uint16_t)w[1], 14436);
  assert_int_equal((uint16_t)w[4], 65280);
}

static void timing_model(void **state)
{
  int32_t j[TM_NMOTORS] = { 0, 1000, -500, 0, 0, 0 }, none[TM_NMOTORS] = { 0 };
  (void)state;
  assert_true(tm_proto_halfstep_ms(240) == 2.0);
  assert_true(tm_proto_halfstep_ms(0) == 32.0);
  assert_true(tm_proto_halfstep_ms(999) == 2.0);
  assert_true(tm_proto_move_ms(240, j) == 2000.0);
  assert_int_equal(tm_proto_step_timeout_ms(240, j, 1.0), 3000 + TM_REPLY_MS);
  assert_int_equal(tm_proto_step_timeout_ms(240, j, 2.0), 6000 + TM_REPLY_MS);
  assert_int_equal(tm_proto_step_timeout_ms(0, none, 1.0), TM_REPLY_MS);
  /* slower speed, longer wait */
  assert_true(tm_proto_step_timeout_ms(100, j, 1.0) > tm_proto_step_timeout_ms(200, j, 1.0));
  assert_int_equal(tm_proto_motion_timeout_ms(240, j, 0.1, 150), 300 + 150);
  assert_int_equal(tm_proto_motion_timeout_ms(240, j, 1e300, 150), 3600000);
}

static void short_reply_timeout(void **state)
{
  char err[256];
  tm_proto *p = tm_proto_open("fake:quick", err, sizeof err);
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  (void)state;
  tm_proto_set_reply_ms(p, 150);
  tm_proto_set_reply_ms(p, 0);                   /* ignored */
  tm_proto_set_timeout_scale(p, 0.1);
  tm_link_fake_reply(l, 1, "1\r10,20,30,40,50,60,0\r");
  assert_int_equal(tm_proto_read(p, NULL, NULL), 0);
  assert_in_range(tm_link_fake_max_timeout(l), 100, 150);
  tm_link_fake_timeout(l, 2);
  assert_int_equal(tm_proto_step(p, 240, MOVE, -1, &r), TM_PROTO_LOST);
  /* 1095 half-steps at 2 ms x 1.5 x 0.1 + 150 ms, then @READ: 150 ms */
  assert_in_range(tm_link_fake_max_timeout(l), 450, 479);
  assert_in_range(tm_link_fake_last_timeout(l), 100, 150);
  assert_non_null(strstr(r.why, "; position unknown: timeout (no reply to @READ within 150 ms)"));
  tm_proto_close(p);
}

/* ---- @STEP replies ----------------------------------------------------- */

static void step_reply_1(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  int32_t reg[TM_NMOTORS];
  tm_link_fake_reply(l, 2, "1\r");
  tm_link_fake_reply(l, 3, AT_TARGET);
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_OK);
  assert_int_equal(r.reply, 1);
  assert_int_equal(r.fault, TM_FAULT_NONE);
  assert_int_equal(r.moved, TM_MOVED_ALL);
  assert_true(r.reg_known);
  assert_int_equal(r.reg[1], 20 - 1095);
  assert_int_equal(r.reg[5], 60 - 524);
  assert_true(tm_proto_registers(p, reg));
  assert_int_equal(reg[2], 30 - 524);
  /* the "done" is checked with a @READ */
  assert_string_equal(tm_link_fake_sent(l), "@READ\r@STEP 221,0,-1095,-524,0,0,-524\r@READ\r");
  /* the wait scaled with the move: 1095 half-steps at 221 */
  assert_in_range(tm_link_fake_max_timeout(l), tm_proto_step_timeout_ms(221, MOVE, 1.0) - 50,
                  tm_proto_step_timeout_ms(221, MOVE, 1.0));
}

static void step_reply_2_stop_key(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_reply(l, 2, "2\r");
  tm_link_fake_reply(l, 3, PART_WAY);
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_STOPPED);
  assert_int_equal(r.reply, 2);
  assert_int_equal(r.fault, TM_FAULT_STOP_KEY);
  assert_int_equal(r.moved, TM_MOVED_PART);
  assert_true(r.reg_known);
  assert_int_equal(r.reg[1], -300);
  assert_non_null(strstr(r.why, "STOP key"));
  assert_int_equal(count(tm_link_fake_sent(l), "@STEP"), 1);   /* never resent */
  assert_int_equal(count(tm_link_fake_sent(l), "@READ"), 2);
}

static void step_reply_0_refused(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_reply(l, 2, "0\r");
  tm_link_fake_reply(l, 3, "1\r10,-500,-219,40,50,-189,0\r");
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_REFUSED);
  assert_int_equal(r.reply, 0);
  assert_int_equal(r.fault, TM_FAULT_LIMIT);
  assert_int_equal(r.moved, TM_MOVED_PART);
  assert_string_equal(r.why, "joint limit (the controller cut the move short)");
  assert_int_equal(r.reg[1], -500);
  assert_int_equal(count(tm_link_fake_sent(l), "@STEP"), 1);
  /* refused outright: the registers did not change */
  tm_link_fake_reply(l, 4, "0\r");
  tm_link_fake_reply(l, 5, "1\r10,-500,-219,40,50,-189,0\r");
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_REFUSED);
  assert_int_equal(r.moved, TM_MOVED_NONE);
  assert_string_equal(r.why, "joint limit (the controller refused the move)");
}

static void step_timeout_reread(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_timeout(l, 2);
  tm_link_fake_reply(l, 3, "1\r11,21,31,41,51,61,0\r");
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.reply, -1);
  assert_int_equal(r.fault, TM_FAULT_TIMEOUT);
  assert_true(r.reg_known);
  assert_int_equal(r.reg[0], 11);
  assert_non_null(strstr(r.why, "timeout (no reply to @STEP within"));
  assert_int_equal(count(tm_link_fake_sent(l), "@STEP"), 1);
}

static void step_timeout_then_lost(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  int32_t reg[TM_NMOTORS];
  tm_link_fake_timeout(l, 2);                  /* no reply to @STEP, none to @READ */
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_LOST);
  assert_false(r.reg_known);
  assert_false(tm_proto_registers(p, reg));
  assert_non_null(strstr(r.why, "position unknown"));
  assert_int_equal(r.fault, TM_FAULT_TIMEOUT);
  assert_int_equal(count(tm_link_fake_sent(l), "@STEP"), 1);
}

static void step_garbage(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_reply(l, 2, "\x7f?E\r");
  tm_link_fake_reply(l, 3, "1\r10,20,30,40,50,60,0\r");
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_GARBLED);
  assert_int_equal(r.moved, TM_MOVED_NONE);
  assert_string_equal(r.why, "garbled reply (\"\\x7f?E\" in reply to @STEP)");
  assert_int_equal(r.reg[5], 60);
}

static void step_control_bytes_are_garbage(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_reply(l, 2, "1\x01\r");           /* not a "1" */
  tm_link_fake_reply(l, 3, AT_TARGET);
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_GARBLED);
  assert_int_equal(r.moved, TM_MOVED_ALL);
}

static void step_partial_reply(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_reply(l, 2, "1");                  /* and then nothing: no CR */
  tm_link_fake_reply(l, 3, AT_TARGET);
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_GARBLED);
  assert_non_null(strstr(r.why, "partial reply \"1\" to @STEP, no CR within"));
  assert_int_equal(r.moved, TM_MOVED_ALL);
  assert_int_equal(count(tm_link_fake_sent(l), "@STEP"), 1);
}

/* Two replies to one @STEP, in one piece: the model must not take the
** second for the next move's "done". */
static void step_duplicated_reply(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_reply(l, 2, "1\r1\r");
  tm_link_fake_reply(l, 3, AT_TARGET);
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_DUPLICATE);
  assert_int_equal(r.moved, TM_MOVED_ALL);
  assert_true(r.reg_known);
  assert_int_equal(r.reg[1], 20 - 1095);
  /* worded as when the second reply comes late (step_late_duplicate) */
  assert_string_equal(r.why, "duplicated reply (2 replies to one @STEP)");
  /* the next move starts from a quiet line and is answered on its own */
  tm_link_fake_reply(l, 4, "1\r");
  tm_link_fake_reply(l, 5, "1\r10,-2170,-1018,40,50,-988,0\r");
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_OK);
  assert_int_equal(count(tm_link_fake_sent(l), "@STEP"), 2);
}

/* The second reply comes late, behind the @READ that checks the first. */
static void step_late_duplicate(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_reply(l, 2, "1\r");
  tm_link_fake_reply(l, 3, "1\r" AT_TARGET);
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_DUPLICATE);
  assert_non_null(strstr(r.why, "2 replies to one @STEP"));
  assert_int_equal(r.reg[1], 20 - 1095);
}

/* A "done" before the arm got there: the registers say it is part way. */
static void step_early_done(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  int32_t reg[TM_NMOTORS];
  tm_link_fake_reply(l, 2, "1\r");
  tm_link_fake_reply(l, 3, PART_WAY);
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_DUPLICATE);
  assert_int_equal(r.moved, TM_MOVED_PART);
  assert_non_null(strstr(r.why, "before the arm had finished"));
  /* the check may wait out the move: an arm that said "done" early answers late */
  assert_true(tm_link_fake_last_timeout(l) > TM_REPLY_MS);
  assert_true(tm_proto_registers(p, reg));
  assert_int_equal(reg[1], -300);               /* where it is, not the target */
}

static void step_noise_after_reply(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_reply(l, 2, "1\r\x15\xfe\x80");
  tm_link_fake_reply(l, 3, AT_TARGET);
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_NOISE);
  assert_string_equal(r.why, NOISE_AFTER);
  assert_int_equal(r.reg[1], 20 - 1095);
}

/* The same noise, read late: after the @READ that checks the "done" went
** out, glued in front of its status line.  The same fault, the same words,
** the registers of that @READ, and no second @READ needed. */
static void step_noise_in_front_of_read(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_reply(l, 2, "1\r");
  tm_link_fake_reply(l, 3, "\x15\xfe\x80" AT_TARGET);
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_NOISE);
  assert_string_equal(r.why, NOISE_AFTER);
  assert_int_equal(r.moved, TM_MOVED_ALL);
  assert_true(r.reg_known);
  assert_int_equal(r.reg[1], 20 - 1095);
  assert_int_equal(count(tm_link_fake_sent(l), "@READ"), 2);
  assert_int_equal(count(tm_link_fake_sent(l), "@STEP"), 1);
}

/* Split: one byte with the reply, two in front of the @READ's reply; or
** in front of the register line.  Counted together, worded the same. */
static void step_noise_split(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_reply(l, 2, "1\r\x15");
  tm_link_fake_reply(l, 3, "\xfe\x80" AT_TARGET);
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_NOISE);
  assert_string_equal(r.why, NOISE_AFTER);
  tm_link_fake_reply(l, 4, "1\r");
  tm_link_fake_reply(l, 5, "1\r\n\x15\xfe\x80" "10,-2170,-1018,40,50,-988,0\r");
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_NOISE);
  assert_string_equal(r.why, NOISE_AFTER);
  assert_int_equal(r.reg[1], 20 - 2 * 1095);
}

/* Noise in front of the move's own reply: named, worded "before". */
static void step_noise_before_reply(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_reply(l, 2, "\x15\xfe\x80" "1\r");
  tm_link_fake_reply(l, 3, AT_TARGET);
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_NOISE);
  assert_string_equal(r.why,
      "line noise (3 stray bytes \"\\x15\\xfe\\x80\" before the reply to @STEP)");
  assert_int_equal(r.moved, TM_MOVED_ALL);
  /* on both sides of it */
  tm_link_fake_reply(l, 4, "\xff" "1\r");
  tm_link_fake_reply(l, 5, "\x01" "1\r10,-2170,-1018,40,50,-988,0\r");
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_NOISE);
  assert_string_equal(r.why,
      "line noise (2 stray bytes \"\\xff\\x01\" around the reply to @STEP)");
}

/* Noise inside a line, or a line of nothing the arm would say, is not
** dropped: the reply is garbled (what was lost cannot be told). */
static void step_noise_inside_a_line_is_garbage(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_reply(l, 2, "1\r");
  tm_link_fake_reply(l, 3, "1\r10,-10\x15" "75,-494,40,50,-464,0\r");
  tm_link_fake_reply(l, 4, AT_TARGET);
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_GARBLED);
  assert_string_equal(r.why,
      "garbled reply (\"10,-10\\x1575,-494,40,50,-464,0\" in reply to @READ)");
  assert_int_equal(r.reg[1], -1075);            /* from the second, lenient, @READ */
  /* printable junk in front of a reply is no reply either */
  tm_link_fake_reply(l, 5, "xyz1\r");
  tm_link_fake_reply(l, 6, "1\r10,-2170,-1018,40,50,-988,0\r");
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_GARBLED);
  assert_string_equal(r.why, "garbled reply (\"xyz1\" in reply to @STEP)");
}

/* Commands without motion: noise in front of the reply fails them too;
** the lenient @READ drops it. */
static void noise_in_front_of_other_replies(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  int32_t reg[TM_NMOTORS];
  int16_t w[TM_PROG_WORDS] = { 0 };
  static int16_t prog[TM_PROG_STEPS][TM_PROG_WORDS];
  tm_link_fake_reply(l, 2, "\x15" "1\r");
  assert_int_equal(tm_proto_reset(p), -1);
  assert_int_equal(tm_proto_fault(p), TM_FAULT_NOISE);
  assert_string_equal(tm_proto_error(p),
                      "line noise (1 stray byte \"\\x15\" before the reply to @RESET)");
  assert_false(tm_proto_registers(p, reg));
  tm_link_fake_reply(l, 3, "1\r\x80\x80");
  assert_int_equal(tm_proto_qwrite(p, 0, w), 1);  /* its reply is clean... */
  assert_int_equal(tm_proto_qwrite(p, 1, w), -1); /* ...the next is not sent over the noise */
  assert_int_equal(tm_proto_fault(p), TM_FAULT_NOISE);
  tm_link_fake_reply(l, 4, "\x15\xfe" "1\r1,2,3,4,5,6,0\r");
  assert_int_equal(tm_proto_read(p, reg, NULL), 0);
  assert_int_equal(reg[5], 6);
  char dump[8192], *d = dump;
  d += sprintf(d, "1\r");
  for (int s = 0; s < TM_PROG_STEPS; s++)
    d += sprintf(d, s == 7 ? "\xfe%d,0,0,0,0,0,0,0\r" : "%d,0,0,0,0,0,0,0\r", s);
  tm_link_fake_reply(l, 5, dump);
  assert_int_equal(tm_proto_qdump(p, prog), -1);
  assert_int_equal(tm_proto_fault(p), TM_FAULT_NOISE);
  assert_string_equal(tm_proto_error(p),
                      "line noise (1 stray byte \"\\xfe\" in the reply to @QDUMP)");
}

/* Bytes waiting while no command is outstanding: the move is not sent. */
static void step_not_sent_over_noise(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_reply(l, 1, "\x15\xfe");         /* readable now */
  tm_link_fake_reply(l, 2, "1\r10,20,30,40,50,60,0\r");
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_NOISE);
  assert_int_equal(r.moved, TM_MOVED_NONE);
  assert_non_null(strstr(r.why, "with no command outstanding; @STEP not sent"));
  assert_int_equal(count(tm_link_fake_sent(l), "@STEP"), 0);
  /* a stray status line is a duplicated reply, and stops the move too */
  tm_link_fake_reply(l, 2, "1\r");
  tm_link_fake_reply(l, 3, "1\r10,20,30,40,50,60,0\r");
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_DUPLICATE);
  assert_int_equal(count(tm_link_fake_sent(l), "@STEP"), 0);
  /* and so does any other command */
  tm_link_fake_reply(l, 3, "2\r");
  assert_int_equal(tm_proto_reset(p), -1);
  assert_int_equal(tm_proto_fault(p), TM_FAULT_DUPLICATE);
}

/* A full line's worth of stray bytes with no CR (fuzz_link found the
** piece of 160 written one past its end): refused, named, no overflow. */
static void step_not_sent_over_a_long_noise(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  char junk[2 * TM_LINE_MAX + 1];
  memset(junk, ')', sizeof junk - 1);
  junk[sizeof junk - 1] = '\0';
  tm_link_fake_reply(l, 1, junk);               /* readable now */
  tm_link_fake_reply(l, 2, "1\r10,20,30,40,50,60,0\r");
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_NOISE);
  assert_non_null(strstr(r.why, "320 stray bytes"));
  assert_int_equal(count(tm_link_fake_sent(l), "@STEP"), 0);
}

/* No reply, and the registers read back as zero: the controller restarted. */
static void step_controller_restart(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_timeout(l, 2);
  tm_link_fake_reply(l, 3, "1\r0,0,0,0,0,0,0\r");
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_RESTART);
  assert_int_equal(r.moved, TM_MOVED_OFF);
  assert_non_null(strstr(r.why, "controller restart (the registers read back as zero"));
  assert_int_equal(r.reg[1], 0);
  /* restarted while idle: the "done" is honest, the registers are not */
  tm_link_fake_reply(l, 4, "1\r");
  tm_link_fake_reply(l, 5, "1\r0,-1095,-524,0,0,-524,0\r");
  int32_t back[TM_NMOTORS] = { 0, 1095, 524, 0, 0, 524 };
  assert_int_equal(tm_proto_step(p, 221, back, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_RESTART);
  assert_non_null(strstr(r.why, "off the path of @STEP"));
}

static void step_overlong_garbage(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  char junk[400];
  memset(junk, 'x', sizeof junk - 1);
  junk[sizeof junk - 1] = '\0';
  tm_link_fake_reply(l, 2, junk);               /* no CR at all */
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_LOST);
  assert_non_null(strstr(r.why, "garbled"));
}

static void step_short_reads(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_max_read(l, 1);
  tm_link_fake_reply(l, 2, "2\r");
  tm_link_fake_reply(l, 3, PART_WAY);
  assert_int_equal(tm_proto_step(p, 100, MOVE, 3, &r), TM_PROTO_STOPPED);
  assert_int_equal(r.reg[2], -123);
  assert_non_null(strstr(tm_link_fake_sent(l), "@STEP 100,0,-1095,-524,0,0,-524,3\r"));
}

static void step_split_reply_lf(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_reply(l, 2, "\r\n");
  tm_link_fake_reply(l, 2, "1");
  tm_link_fake_reply(l, 2, "\r");
  tm_link_fake_reply(l, 3, "1\r");
  tm_link_fake_reply(l, 3, "10,-1075,-494,");
  tm_link_fake_reply(l, 3, "40,50,-464,0\r\n");
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_OK);
}

static void step_unplugged(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_unplug(l, 2);
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_LOST);
  assert_int_equal(r.fault, TM_FAULT_HANGUP);
  assert_string_equal(r.why, "line closed (arm: port closed (hangup)); position unknown");
  assert_int_equal(count(tm_link_fake_sent(l), "@STEP"), 1);
}

static void step_write_fails(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_fail_write(l, 2);
  tm_link_fake_reply(l, 2, "1\r10,20,30,40,50,60,0\r");
  /* the @STEP never left; @READ (write 2 again) is tried and answers */
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_LINE);
  assert_int_equal(r.moved, TM_MOVED_NONE);
  assert_true(r.reg_known);
  assert_int_equal(count(tm_link_fake_sent(l), "@STEP"), 0);
}

static void step_late_reply_before_read(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_timeout(l, 2);
  /* the arm answers the move late, then the @READ */
  tm_link_fake_reply(l, 3, "1\r" AT_TARGET);
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_FAULT);
  assert_int_equal(r.fault, TM_FAULT_TIMEOUT);
  assert_int_equal(r.moved, TM_MOVED_ALL);
  assert_int_equal(r.reg[1], -1075);
}

static void step_unknown_registers(void **state)
{
  char err[256];
  tm_proto *p = tm_proto_open("fake:cold", err, sizeof err);
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  (void)state;
  tm_link_fake_reply(l, 1, "1\r");
  tm_link_fake_reply(l, 2, "1\r0,-1095,-524,0,0,-524,0\r");
  assert_int_equal(tm_proto_step(p, 221, MOVE, -1, &r), TM_PROTO_OK);
  assert_int_equal(r.reg[1], -1095);              /* learnt from @READ */
  tm_proto_close(p);
}

/* ---- other commands ------------------------------------------------------ */

static void read_replies(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  int32_t reg[TM_NMOTORS];
  int in = -1;
  tm_link_fake_reply(l, 2, "1\r1,2,3,4,5,6,1794\r");
  assert_int_equal(tm_proto_read(p, reg, &in), 0);
  assert_int_equal(in, 1794);
  tm_link_fake_reply(l, 3, "1\r1,2,three\r");
  assert_int_equal(tm_proto_read(p, reg, &in), -1);
  assert_non_null(strstr(tm_proto_error(p), "garbled"));
  tm_link_fake_reply(l, 4, "1,2,3,4,5,6,0\r");    /* no status line */
  assert_int_equal(tm_proto_read(p, reg, &in), -1);
  tm_link_fake_reply(l, 5, "1\r1,2,3,4,5,99999,0\r");
  assert_int_equal(tm_proto_read(p, reg, &in), -1);
  assert_int_equal(tm_proto_read(p, reg, &in), -1);  /* silence */
  assert_non_null(strstr(tm_proto_error(p), "no reply"));
  assert_false(tm_proto_registers(p, reg));
}

static void reset_set_arm(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  int32_t reg[TM_NMOTORS];
  tm_link_fake_reply(l, 2, "1\r");
  assert_int_equal(tm_proto_reset(p), 1);
  assert_true(tm_proto_registers(p, reg));
  assert_int_equal(reg[1], 0);
  tm_link_fake_reply(l, 3, "1\r");
  assert_int_equal(tm_proto_arm(p, '#'), 1);
  tm_link_fake_reply(l, 4, "1\r");
  assert_int_equal(tm_proto_set(p), 1);
  assert_false(tm_proto_registers(p, reg));       /* the pendant has it now */
  assert_int_equal(tm_proto_reset(p), -1);        /* silence */
  assert_string_equal(tm_link_fake_sent(l), "@READ\r@RESET\r@ARM #\r#SET\r#RESET\r");
}

static void close_grip(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_reply(l, 2, "1\r");
  tm_link_fake_reply(l, 3, "1\r10,20,30,40,50,400,0\r");
  assert_int_equal(tm_proto_close_grip(p, &r), TM_PROTO_OK);
  assert_int_equal(r.reg[5], 400);
  assert_string_equal(tm_link_fake_sent(l), "@READ\r@CLOSE\r@READ\r");
}

static void run_program(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  tm_proto_result r;
  tm_link_fake_reply(l, 2, "2\r");
  tm_link_fake_reply(l, 3, "1\r0,1,0,0,0,0,1792\r");
  assert_int_equal(tm_proto_run(p, 0, 1000, &r), TM_PROTO_STOPPED);
  assert_int_equal(r.reg[1], 1);
}

static void qwrite_qdump(void **state)
{
  tm_proto *p = *state;
  tm_link *l = tm_proto_link(p);
  int16_t w[TM_PROG_WORDS] = { 8705, -18176, 244, -3072, -1280, 253, -768 };
  static int16_t prog[TM_PROG_STEPS][TM_PROG_WORDS];
  char dump[8192], *d = dump;
  tm_link_fake_reply(l, 2, "1\r");
  assert_int_equal(tm_proto_qwrite(p, 1, w), 1);
  assert_non_null(strstr(tm_link_fake_sent(l), "@QWRITE 1,8705,-18176,244,-3072,-1280,253,-768\r"));
  tm_link_fake_reply(l, 3, "0\r");
  assert_int_equal(tm_proto_qwrite(p, 200, w), 0);
  d += sprintf(d, "1\r");
  for (int s = 0; s < TM_PROG_STEPS; s++)
    d += sprintf(d, s == 1 ? "%d,8705,-18176,244,-3072,-1280,253,-768\r" : "%d,0,0,0,0,0,0,0\r", s);
  tm_link_fake_reply(l, 4, dump);
  assert_int_equal(tm_proto_qdump(p, prog), TM_PROG_STEPS);
  assert_memory_equal(prog[1], w, sizeof w);
  tm_link_fake_reply(l, 5, "1\r0,0,0,0,0,0,0,0\r1,0,0,0,0,0,0\r");   /* short step */
  assert_int_equal(tm_proto_qdump(p, prog), -1);
  assert_non_null(strstr(tm_proto_error(p), "garbled reply (step 1 of @QDUMP"));
  tm_link_fake_reply(l, 6, "1\r0,0,0,0,0,0,0,0\r");                  /* stops early */
  assert_int_equal(tm_proto_qdump(p, prog), -1);
  assert_non_null(strstr(tm_proto_error(p), "no step 1"));
}

static void open_errors(void **state)
{
  char err[256];
  (void)state;
  assert_null(tm_proto_open("", err, sizeof err));
  assert_null(tm_proto_open("tty:/nonexistent/tty", err, sizeof err));
  assert_non_null(strstr(err, "cannot open"));
  assert_null(tm_proto_open("tty:/dev/null", err, sizeof err));
  assert_non_null(strstr(err, "not a terminal"));
  assert_string_equal(tm_link_kind_for("fake:x"), "fake");
  assert_string_equal(tm_link_kind_for("sp:/dev/ttyS0"), "sp");
  assert_string_equal(tm_link_kind_for("tty:/dev/ttyS0"), "tty");
  assert_string_equal(tm_link_kind_for("/dev/pts/0"), "tty");
  assert_string_equal(tm_link_kind_for("/dev/ttyUSB77"), "tty");  /* missing: "No such file" */
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(format_step),
    cmocka_unit_test(parse_ints),
    cmocka_unit_test(strict_numbers),
    cmocka_unit_test(fault_names),
    cmocka_unit_test(pack_words),
    cmocka_unit_test(timing_model),
    cmocka_unit_test_setup_teardown(step_reply_1, setup, teardown),
    cmocka_unit_test_setup_teardown(step_reply_2_stop_key, setup, teardown),
    cmocka_unit_test_setup_teardown(step_reply_0_refused, setup, teardown),
    cmocka_unit_test_setup_teardown(step_timeout_reread, setup, teardown),
    cmocka_unit_test_setup_teardown(step_timeout_then_lost, setup, teardown),
    cmocka_unit_test_setup_teardown(step_garbage, setup, teardown),
    cmocka_unit_test_setup_teardown(step_control_bytes_are_garbage, setup, teardown),
    cmocka_unit_test_setup_teardown(step_partial_reply, setup, teardown),
    cmocka_unit_test_setup_teardown(step_duplicated_reply, setup, teardown),
    cmocka_unit_test_setup_teardown(step_late_duplicate, setup, teardown),
    cmocka_unit_test_setup_teardown(step_early_done, setup, teardown),
    cmocka_unit_test_setup_teardown(step_noise_after_reply, setup, teardown),
    cmocka_unit_test_setup_teardown(step_noise_in_front_of_read, setup, teardown),
    cmocka_unit_test_setup_teardown(step_noise_split, setup, teardown),
    cmocka_unit_test_setup_teardown(step_noise_before_reply, setup, teardown),
    cmocka_unit_test_setup_teardown(step_noise_inside_a_line_is_garbage, setup, teardown),
    cmocka_unit_test_setup_teardown(noise_in_front_of_other_replies, setup, teardown),
    cmocka_unit_test_setup_teardown(step_not_sent_over_noise, setup, teardown),
    cmocka_unit_test_setup_teardown(step_not_sent_over_a_long_noise, setup, teardown),
    cmocka_unit_test_setup_teardown(step_controller_restart, setup, teardown),
    cmocka_unit_test(short_reply_timeout),
    cmocka_unit_test_setup_teardown(step_overlong_garbage, setup, teardown),
    cmocka_unit_test_setup_teardown(step_short_reads, setup, teardown),
    cmocka_unit_test_setup_teardown(step_split_reply_lf, setup, teardown),
    cmocka_unit_test_setup_teardown(step_unplugged, setup, teardown),
    cmocka_unit_test_setup_teardown(step_write_fails, setup, teardown),
    cmocka_unit_test_setup_teardown(step_late_reply_before_read, setup, teardown),
    cmocka_unit_test(step_unknown_registers),
    cmocka_unit_test_setup_teardown(read_replies, setup, teardown),
    cmocka_unit_test_setup_teardown(reset_set_arm, setup, teardown),
    cmocka_unit_test_setup_teardown(close_grip, setup, teardown),
    cmocka_unit_test_setup_teardown(run_program, setup, teardown),
    cmocka_unit_test_setup_teardown(qwrite_qdump, setup, teardown),
    cmocka_unit_test(open_errors),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
