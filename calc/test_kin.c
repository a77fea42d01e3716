/*
** test_kin.c: Check unit tests for the TeachMover kinematics (tm_kin).
**
** The tests pin the library to the thesis: every one of the 42 steps of
** Appendix E, word for word, for both constant sets; the home pose and
** its odd +1 on the shoulder; the two rounding rules; a round trip
** IK -> FK over a grid of the whole workspace; one point beyond each
** limit; and the @QWRITE word encoding both ways.  The Appendix C poses
** and Appendix E words are compiled in, so the test needs no files.
*/
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "tm_kin.h"

static const tm_pose appendix_c[42] = {
  { 5, 0, 0, -90, 0, 0 },
  { 5, 0, 5, -90, 0, 0 },
  { 5, 5, 5, -90, 0, 0 },
  { 5, 5, 5, -90, 0, 3 },
  { 5, 5, 0, -90, 0, 3 },
  { 5, 5, 0, -90, 0, 1 },
  { 5, 5, 5, -90, 0, 1 },
  { 8, 0, 5, -90, 0, 1 },
  { 2, -5, 5, -90, 0, 1 },
  { 2, -5, 0, -90, 0, 1 },
  { 2, -5, 0, -90, 0, 3 },
  { 2, -5, 5, -90, 0, 3 },
  { 8, 0, 5, -90, 0, 3 },
  { 8, 0, 0, -90, 0, 3 },
  { 8, 0, 0, -90, 0, 2 },
  { 8, 0, 5, -90, 0, 2 },
  { 2, 5, 5, -90, 0, 2 },
  { 2, 5, 0, -90, 0, 2 },
  { 2, 5, 0, -90, 0, 3 },
  { 2, 5, 5, -90, 0, 3 },
  { 2, -5, 5, -90, 0, 3 },
  { 2, -5, 0, -90, 0, 3 },
  { 2, -5, 0, -90, 0, 1 },
  { 2, -5, 5, -90, 0, 1 },
  { 8, 0, 5, -90, 0, 1 },
  { 8, 0, 0, -90, 0, 1 },
  { 8, 0, 0, -90, 0, 1 },
  { 8, 0, 0, -90, 0, 3 },
  { 8, 0, 5, -90, 0, 3 },
  { 5, -5, 5, -90, 0, 3 },
  { 5, -5, 0, -90, 0, 3 },
  { 5, -5, 0, -90, 0, 1.5 },
  { 5, -5, 5, -90, 0, 1.5 },
  { 8, 0, 5, -90, 0, 1.5 },
  { 8, 0, 1, -90, 0, 1.5 },
  { 8, 0, 1, -90, 0, 3 },
  { 8, 0, 5, -90, 0, 3 },
  { 8, 0, 1, -90, 0, 3 },
  { 8, 0, 1, -90, 0, 1.5 },
  { 8, 0, 1, -90, 90, 1.5 },
  { 8, 0, 1, -90, 90, 3 },
  { 8, 0, 5, -90, 90, 3 },
};
static const int appendix_e[42][TM_STEP_WORDS] = {
  { 8705, 256, 0, 0, 0, 0, 0 },
  { 8705, -18176, 244, -3072, -1280, 253, -768 },
  { 8705, -18060, -16204, -19392, -1021, 253, -513 },
  { 8705, -18060, -16204, 3392, -1021, 253, 767 },
  { 8705, -2956, -16328, -28352, -253, 255, 1023 },
  { 8705, -2956, -16328, -21696, -253, 255, 255 },
  { 8705, -18060, -16204, 10048, -1021, 253, -1 },
  { 8705, 9728, 141, 0, -768, 253, -256 },
  { 8705, -5178, -8725, 24099, -1030, -259, -255 },
  { 8705, -2618, -8744, 19235, -6, -257, 257 },
  { 8705, -2618, -8744, 12579, -6, -257, 1025 },
  { 8705, -5178, -8725, 17443, -1030, -259, 513 },
  { 8705, 9728, 141, -6656, -768, 253, 256 },
  { 8705, 3840, 230, 16128, 0, 254, 768 },
  { 8705, 3840, 230, -13312, 0, 254, 256 },
  { 8705, 9728, 141, 29440, -768, 253, 0 },
  { 8705, -5317, 9195, -11811, -1275, 509, 254 },
  { 8705, -2757, 9176, -16675, -251, 511, 766 },
  { 8705, -2757, 9176, 12765, -251, 511, 1278 },
  { 8705, -5317, 9195, 17629, -1275, 509, 766 },
  { 8705, -5178, -8725, 17443, -1030, -259, 513 },
  { 8705, -2618, -8744, 12579, -6, -257, 1025 },
  { 8705, -2618, -8744, 19235, -6, -257, 257 },
  { 8705, -5178, -8725, 24099, -1030, -259, -255 },
  { 8705, 9728, 141, 0, -768, 253, -256 },
  { 8705, 3840, 230, 22784, 0, 254, 0 },
  { 8705, 3840, 230, 22784, 0, 254, 0 },
  { 8705, 3840, 230, 16128, 0, 254, 768 },
  { 8705, 9728, 141, -6656, -768, 253, 256 },
  { 8705, -18035, 16564, 3520, -772, -3, 512 },
  { 8705, -2931, 16440, -28224, -4, -1, 768 },
  { 8705, -2931, 16440, 25792, -4, -1, 256 },
  { 8705, -18035, 16564, -8000, -772, -3, -256 },
  { 8705, 9728, 141, -18176, -768, 253, -256 },
  { 8705, 28672, 183, -7424, -256, 254, 0 },
  { 8705, 28672, 183, 4096, -256, 254, 768 },
  { 8705, 9728, 141, -6656, -768, 253, 256 },
  { 8705, 28672, 183, 4096, -256, 254, 768 },
  { 8705, 28672, 183, -7424, -256, 254, 0 },
  { 8705, 28672, -32585, -7296, -256, 510, 254 },
  { 8705, 28672, -32585, 4224, -256, 510, 1022 },
  { 8705, 9728, -32627, -6528, -768, 509, 510 },
};

/* Words of one pose with constant set k, as micc stores them. */
static int words_of(const tm_consts *k, const tm_pose *p, int w[TM_STEP_WORDS])
{
  tm_steps s;
  if (tm_ik_solve_with(k, p, &s) != TM_OK)
    return 0;
  tm_step_words(&s, TM_SPEED_THESIS, w);
  return 1;
}

static int count_words(const tm_consts *k, int verbose)
{
  int n, i, ok = 0;
  for (n = 0; n < 42; n++) {
    int w[TM_STEP_WORDS];
    ck_assert_msg(words_of(k, &appendix_c[n], w), "step %d unsolvable", n);
    for (i = 0; i < TM_STEP_WORDS; i++) {
      if (w[i] == appendix_e[n][i])
        ok++;
      else if (verbose)
        fprintf(stderr, "variant %s step %d word %d: %d, thesis %d\n",
                k->name, n, i, w[i], appendix_e[n][i]);
    }
  }
  return ok;
}

static int count_appendix_e(const tm_consts *k)
{
  int ok = count_words(k, 1);
  printf("variant %s: %d/294 Appendix E words\n", k->name, ok);
  return ok;
}

static int count_appendix_e_quiet(const tm_consts *k)
{
  return count_words(k, 0);
}

START_TEST(t_appendix_e_b)
{
  ck_assert_int_eq(count_appendix_e(&tm_variant_b), 294);
}
END_TEST

START_TEST(t_appendix_e_a)
{
  ck_assert_int_eq(count_appendix_e(&tm_variant_a), 294);
}
END_TEST

START_TEST(t_default_is_b)
{
  tm_steps s1, s2;
  ck_assert_ptr_eq(tm_default_consts(), &tm_variant_b);
  ck_assert_int_eq(tm_ik_solve(&appendix_c[7], &s1), TM_OK);
  ck_assert_int_eq(tm_ik_solve_with(&tm_variant_b, &appendix_c[7], &s2), TM_OK);
  ck_assert_mem_eq(&s1, &s2, sizeof s1);
}
END_TEST

/* Appendix E step 0: the home pose compiles to (0, 1, 0, 0, 0, 0), the
** signature of trunc(x+0.5) raw counts against Round home counts. */
START_TEST(t_home)
{
  static const tm_consts *const v[2] = { &tm_variant_a, &tm_variant_b };
  int i, m;
  for (i = 0; i < 2; i++) {
    tm_steps s;
    tm_pose p;
    ck_assert_int_eq(tm_ik_solve_with(v[i], &tm_home, &s), TM_OK);
    ck_assert_int_eq(s.j[0], 0);
    ck_assert_int_eq(s.j[1], 1);
    for (m = 2; m < 6; m++)
      ck_assert_int_eq(s.j[m], 0);
    /* all-zero registers (just after @RESET at home) read back as home */
    for (m = 0; m < 6; m++)
      s.j[m] = 0;
    ck_assert_int_eq(tm_fk_solve_with(v[i], &s, &p), TM_OK);
    ck_assert_double_eq_tol(p.x, 5.0, 0.01);
    ck_assert_double_eq_tol(p.y, 0.0, 0.01);
    ck_assert_double_eq_tol(p.z, 0.0, 0.01);
    ck_assert_double_eq_tol(p.pitch, -90.0, 0.3);
    ck_assert_double_eq_tol(p.roll, 0.0, 0.3);
    ck_assert_double_eq_tol(p.grip, 0.0, 1e-9);
  }
}
END_TEST

/* The tabled home counts are Round(C_i * theta_i(home)). */
START_TEST(t_home_counts)
{
  static const tm_consts *const v[2] = { &tm_variant_a, &tm_variant_b };
  static const long want[2][6] = {
    { 0, -508, 1162, 384, 384, 1162 }, { 0, -507, 1163, 384, 384, 1163 } };
  int i, m;
  for (i = 0; i < 2; i++) {
    const tm_consts *k = v[i];
    double P = -M_PI / 2, r0 = 5.0 - k->ll * cos(P), z0 = -k->ll * sin(P) - k->h;
    double beta = atan2(z0, r0), alpha = acos(hypot(r0, z0) / (2 * k->l));
    double t[5] = { 0, beta + alpha, beta - alpha, P, P };
    for (m = 0; m < 5; m++) {
      ck_assert_int_eq(tm_round_home(k->c[m] * t[m]), k->home[m]);
      ck_assert_int_eq(k->home[m], want[i][m]);
    }
    ck_assert_int_eq(k->home[5], k->home[2]);
  }
}
END_TEST

START_TEST(t_rounding)
{
  ck_assert_int_eq(tm_round_raw(883.57), 884);
  ck_assert_int_eq(tm_round_raw(-883.57), -883);   /* steps 2 and 29 */
  ck_assert_int_eq(tm_round_raw(-507.80), -507);
  ck_assert_int_eq(tm_round_home(-507.80), -508);
  ck_assert_int_eq(tm_round_raw(-0.5), 0);
  ck_assert_int_eq(tm_round_home(-0.5), -1);
  ck_assert_int_eq(tm_round_raw(0.5), 1);
  ck_assert_int_eq(tm_round_home(0.5), 1);
  ck_assert_int_eq(tm_round_raw(556.35), 556);      /* 370.9 * 1.5 */
  ck_assert_int_eq(tm_round_raw(-1.2), 0);
  ck_assert_int_eq(tm_round_raw(NAN), 0);
  ck_assert_int_gt(tm_round_raw(1e300), 0);
  ck_assert_int_lt(tm_round_home(-INFINITY), 0);
  ck_assert_int_eq(tm_round_raw(-384.0), -383);     /* exact negatives gain one */
  ck_assert_int_eq(tm_round_raw(-384.49), -383);
}
END_TEST

/* Symmetric poses differ by one count on the base: +884 / -883. */
START_TEST(t_asymmetry)
{
  tm_steps a, b;
  ck_assert_int_eq(tm_ik_solve(&appendix_c[2], &a), TM_OK);
  ck_assert_int_eq(tm_ik_solve(&appendix_c[29], &b), TM_OK);
  ck_assert_int_eq(a.j[0], 884);
  ck_assert_int_eq(b.j[0], -883);
}
END_TEST

/* IK -> FK over a grid covering the whole workspace (x 0..18, y -18..18,
** z -6..26 in steps of 1 in; seven pitches, four rolls, three grips).
** Three properties for every reachable grid pose:
**  1. geometry: FK of the unrounded counts gives the pose back to 1e-9;
**  2. rounding: FK of the stored counts is off by no more than the
**     counts' rounding allows (first-order bound, 1.5 counts per motor
**     under trunc(x+0.5), which biases negative counts by up to +1.5);
**  3. the position error is reported: max over the grid, and the share
**     of poses within 0.01 in.  0.01 in is below the arm's resolution
**     (one count of the base at full reach is 0.016 in), so it can only
**     be a statistic, not a bound; see docs/kinematics.md. */
typedef struct rt_stats {
  int reachable;        /* grid poses that solve */
  int within;           /* of those, position error <= 0.01 in */
  int within_m90;       /* the same for pitch -90 (all of MIC's poses) */
  int reachable_m90;    /* reachable poses with pitch -90 */
  double bound_max;     /* largest rounding bound seen, inches */
  double worst;         /* largest per-axis position error, inches */
} rt_stats;

/* Check records every assertion; in a loop of 10^6 that dominates the
** run time, so the loop tests with a plain if and asserts on failure. */
#define RT_REQUIRE(cond, ...) do { if (!(cond)) ck_abort_msg(__VA_ARGS__); } while (0)

static double axis_err(const tm_pose *p, const tm_pose *q)
{
  return fmax(fabs(q->x - p->x), fmax(fabs(q->y - p->y), fabs(q->z - p->z)));
}

static void round_trip(const tm_consts *k, rt_stats *st)
{
  double x, y, z;
  static const double pitches[] = { -90, -60, -30, 0, 30, 60, 90 };
  static const double rolls[] = { -180, 0, 45, 270 };
  static const double grips[] = { 0, 1.37, 3 };
  int ip, ir, ig, m;
  st->bound_max = 0;
  st->reachable = st->within = st->within_m90 = st->reachable_m90 = 0;
  st->worst = 0;
  for (x = 0; x <= 18; x += 1.0)
    for (y = -18; y <= 18; y += 1.0)
      for (z = -6; z <= 26; z += 1.0)
        for (ip = 0; ip < 7; ip++)
          for (ir = 0; ir < 4; ir++)
            for (ig = 0; ig < 3; ig++) {
              tm_pose p = { x, y, z, pitches[ip], rolls[ir], grips[ig] }, q;
              tm_steps s;
              double raw[TM_NMOTORS], e, bound = 1e-9;
              if (tm_ik_solve_with(k, &p, &s) != TM_OK)
                continue;
              ++st->reachable;
              /* 1: the geometry alone is exact */
              RT_REQUIRE(tm_ik_raw_with(k, &p, raw) == TM_OK, "raw IK failed");
              RT_REQUIRE(tm_fk_raw_with(k, raw, &q) == TM_OK, "raw FK failed");
              RT_REQUIRE(axis_err(&p, &q) <= 1e-9 && fabs(q.pitch - p.pitch) <= 1e-9 &&
                         fabs(q.roll - p.roll) <= 1e-9 && fabs(q.grip - p.grip) <= 1e-9,
                         "(%g,%g,%g,%g,%g,%g): unrounded round trip off", x, y, z,
                         p.pitch, p.roll, p.grip);
              /* 2: the stored counts, within their rounding */
              for (m = 0; m < 5; m++) {
                tm_pose d;
                raw[m] += 1.0;
                (void)tm_fk_raw_with(k, raw, &d);
                raw[m] -= 1.0;
                bound += (k->nearest ? 0.5 : 1.5) * axis_err(&q, &d);
              }
              RT_REQUIRE(tm_fk_solve_with(k, &s, &q) == TM_OK, "FK failed");
              e = axis_err(&p, &q);
              RT_REQUIRE(e <= bound * 1.01, "(%g,%g,%g,%g,%g,%g): off by %g in, bound %g",
                         x, y, z, p.pitch, p.roll, p.grip, e, bound);
              RT_REQUIRE(fabs(q.pitch - p.pitch) <= 1.5 / 244.46 * 180 / M_PI &&
                         fabs(q.grip - p.grip) <= 2.5 / 370.9,
                         "(%g,%g,%g,%g,%g,%g): pitch or grip off", x, y, z,
                         p.pitch, p.roll, p.grip);
              /* 3: statistics */
              if (bound > st->bound_max)
                st->bound_max = bound;
              if (e > st->worst)
                st->worst = e;
              if (e <= 0.01)
                st->within++;
              if (p.pitch == -90) {
                st->reachable_m90++;
                if (e <= 0.01)
                  st->within_m90++;
              }
            }
}

static rt_stats round_trip_report(const tm_consts *k)
{
  rt_stats st;
  round_trip(k, &st);
  printf("round trip %s: %d reachable grid poses, worst %.4f in (rounding bound "
         "%.4f), %.1f%% within 0.01 in (pitch -90: %.1f%% of %d)\n", k->name,
         st.reachable, st.worst, st.bound_max, 100.0 * st.within / st.reachable,
         100.0 * st.within_m90 / st.reachable_m90, st.reachable_m90);
  ck_assert_int_gt(st.reachable, 100000);
  ck_assert_double_le(st.worst, 0.05);
  return st;
}

START_TEST(t_round_trip_b)
{
  round_trip_report(&tm_variant_b);
}
END_TEST

START_TEST(t_round_trip_a)
{
  round_trip_report(&tm_variant_a);
}
END_TEST

/* With the raw counts rounded to nearest, 0.01 in holds at every pose. */
START_TEST(t_round_trip_nearest)
{
  rt_stats st = round_trip_report(&tm_variant_b_nearest);
  ck_assert_int_eq(st.within, st.reachable);
  ck_assert_double_le(st.worst, 0.01);
}
END_TEST

/* Nearest rounding puts home at zero, and is not Appendix E. */
START_TEST(t_nearest_home)
{
  tm_steps s;
  int m;
  ck_assert_int_eq(tm_ik_solve_with(&tm_variant_b_nearest, &tm_home, &s), TM_OK);
  for (m = 0; m < 6; m++)
    ck_assert_int_eq(s.j[m], 0);
  m = count_appendix_e_quiet(&tm_variant_b_nearest);
  printf("variant B-nearest: %d/294 Appendix E words (not the thesis's rule)\n", m);
  ck_assert_int_lt(m, 294);
}
END_TEST

/* Why B is the default: no raw count of the 42 thesis steps lies within
** 0.07 count of a rounding boundary; under A one lies 0.005 away. */
static double boundary_margin(const tm_consts *k)
{
  double m = 1;
  int n, i;
  for (n = 0; n < 42; n++) {
    double raw[TM_NMOTORS];
    ck_assert_int_eq(tm_ik_raw_with(k, &appendix_c[n], raw), TM_OK);
    raw[5] = k->c[5] * appendix_c[n].grip;   /* the gripper's own term */
    for (i = 0; i < TM_NMOTORS; i++) {
      double x = raw[i] + 0.5;
      m = fmin(m, fabs(x - round(x)));
    }
  }
  return m;
}

START_TEST(t_margins)
{
  double a = boundary_margin(&tm_variant_a), b = boundary_margin(&tm_variant_b);
  printf("closest raw count to a rounding boundary: A %.4f, B %.4f count\n", a, b);
  ck_assert_double_gt(b, 0.07);
  ck_assert_double_lt(a, 0.01);
}
END_TEST

/* One pose beyond each limit, each next to a pose that is inside. */
static const struct {
  tm_pose bad;          /* breaks exactly the limit below */
  tm_status want;       /* the status it must report */
} limit_cases[] = {
  { { 18, 0, 5, -90, 0, 0 },        TM_ERR_REACH },      /* RR > 17.8 */
  { { 10, 0, 20, -90, 0, 0 },       TM_ERR_REACH },      /* wrist beyond 2L */
  { { 1, 0, 0, -90, 0, 0 },         TM_ERR_BODY },
  { { 0, 2, 3, -90, 0, 0 },         TM_ERR_BODY },
  { { -5, 1, 2, -90, 0, 0 },        TM_ERR_BASE },
  { { -0.5, -8, 2, -90, 0, 0 },     TM_ERR_BASE },
  { { 9.8, 0, -6, -90, 0, 0 },      TM_ERR_SHOULDER },   /* below -35 deg */
  { { 0, 0, 16, 0, 0, 0 },          TM_ERR_SHOULDER },   /* beyond +144 deg */
  { { 5.8, 0, 8.6, 0, 0, 0 },       TM_ERR_ELBOW },      /* folded too tight */
  { { 5, 0, 5, 90, 0, 0 },          TM_ERR_PITCH },
  { { 5, 0, 0, -90, 361, 0 },       TM_ERR_ROLL },
  { { 5, 5, 0, -90, 340, 0 },       TM_ERR_ROLL },       /* 340 + 45 base */
  { { 5, 0, 0, -90, 0, 3.01 },      TM_ERR_GRIP },
  { { 5, 0, 0, -90, 0, -0.1 },      TM_ERR_GRIP },
  { { NAN, 0, 0, -90, 0, 0 },       TM_ERR_ARG },
  { { 5, 0, 0, -90, INFINITY, 0 },  TM_ERR_ARG },
};

START_TEST(t_limits)
{
  const tm_pose *p = &limit_cases[_i].bad;
  tm_steps s = { { 7, 7, 7, 7, 7, 7 } };
  tm_status st = tm_ik_solve(p, &s);
  ck_assert_msg(st == limit_cases[_i].want, "case %d (%g,%g,%g,%g,%g,%g): %s, want %s",
                _i, p->x, p->y, p->z, p->pitch, p->roll, p->grip,
                tm_status_str(st), tm_status_str(limit_cases[_i].want));
  ck_assert_int_eq(tm_ik_check(p), limit_cases[_i].want);
  ck_assert_int_eq(tm_ik_check_with(&tm_variant_a, p), limit_cases[_i].want);
  ck_assert_int_eq(s.j[0], 7);    /* output untouched on failure */
}
END_TEST

/* The limits are inclusive: points exactly on them solve. */
START_TEST(t_limit_edges)
{
  static const tm_pose ok[] = {
    { 5, 0, 0, -90, 0, 3 }, { 5, 0, 0, -90, 0, 0 }, { 0, 5, 0, -90, 0, 0 },
    { 0, -5, 0, -90, 0, 0 }, { 5, 0, 0, -90, 360, 0 }, { 5, 0, 0, -90, -360, 0 },
    { 17.79, 0, 7.625, 0, 0, 0 }, { 2.25, 0, 7, -90, 0, 0 },
  };
  size_t i;
  for (i = 0; i < sizeof ok / sizeof ok[0]; i++)
    ck_assert_msg(tm_ik_check(&ok[i]) == TM_OK, "edge %zu: %s", i,
                  tm_status_str(tm_ik_check(&ok[i])));
}
END_TEST

START_TEST(t_null_args)
{
  tm_steps s;
  tm_pose p;
  ck_assert_int_eq(tm_ik_solve(NULL, &s), TM_ERR_ARG);
  ck_assert_int_eq(tm_ik_solve(&tm_home, NULL), TM_ERR_ARG);
  ck_assert_int_eq(tm_fk_solve(NULL, &p), TM_ERR_ARG);
  ck_assert_int_eq(tm_fk_solve(&s, NULL), TM_ERR_ARG);
  ck_assert_int_eq(tm_ik_check_with(NULL, &tm_home), TM_ERR_ARG);
}
END_TEST

START_TEST(t_status_strings)
{
  int s;
  for (s = TM_OK; s <= TM_ERR_ARG; s++) {
    ck_assert_ptr_nonnull(tm_status_str((tm_status)s));
    ck_assert_ptr_nonnull(tm_status_limit((tm_status)s));
  }
  ck_assert_str_eq(tm_status_str(TM_ERR_SHOULDER), "shoulder limit");
  ck_assert_str_eq(tm_status_str((tm_status)99), "unknown status");
}
END_TEST

/* docs/teachmover.md section 5's example and the words both ways. */
START_TEST(t_words)
{
  tm_steps s = { { 100, -200, 0, 0, 0, 0 } }, t;
  int w[TM_STEP_WORDS], sp, n, i;
  tm_step_words(&s, 240, w);
  ck_assert_int_eq(w[0], 3841);
  ck_assert_int_eq((unsigned)w[1] & 0xFFFF, 14436);
  ck_assert_int_eq((unsigned)w[4] & 0xFFFF, 65280);
  ck_assert_int_eq(tm_words_step(w, &t, &sp), 1);
  ck_assert_int_eq(sp, 240);
  ck_assert_mem_eq(&s, &t, sizeof s);
  for (n = 0; n < 42; n++) {
    ck_assert_int_eq(tm_words_step(appendix_e[n], &t, &sp), 1);
    ck_assert_int_eq(sp, TM_SPEED_THESIS);
    tm_step_words(&t, sp, w);
    for (i = 0; i < TM_STEP_WORDS; i++)
      ck_assert_int_eq(w[i], appendix_e[n][i]);
  }
  w[0] = 0;
  ck_assert_int_eq(tm_words_step(w, &t, NULL), 0);
}
END_TEST

/* A relative @STEP is the difference of two absolute targets. */
START_TEST(t_delta)
{
  tm_steps a, b, d;
  int m;
  ck_assert_int_eq(tm_ik_solve(&appendix_c[0], &a), TM_OK);
  ck_assert_int_eq(tm_ik_solve(&appendix_c[1], &b), TM_OK);
  tm_steps_delta(&a, &b, &d);
  for (m = 0; m < 6; m++)
    ck_assert_int_eq(d.j[m], b.j[m] - a.j[m]);
  ck_assert_int_eq(d.j[1], -1096);
}
END_TEST

static double dist3(const double a[3], const double b[3])
{
  return sqrt((a[0]-b[0])*(a[0]-b[0]) + (a[1]-b[1])*(a[1]-b[1]) + (a[2]-b[2])*(a[2]-b[2]));
}

/* The links are the arm's real shape: links of the model's lengths, the
** tip where the pose says, the fingers the opening apart, and the hand
** at the pose's pitch; the frames of a motion start and end at its ends. */
START_TEST(t_links)
{
  const tm_consts *k = tm_default_consts();
  tm_pose p = { 8, 3, 2, -60, 30, 1.25 }, q;
  tm_links l, f0, fn, mid;
  double ax, dz;
  ck_assert_int_eq(tm_links_pose(&p, &l), TM_OK);
  ck_assert_double_eq_tol(l.shoulder[2], k->h, 1e-9);
  ck_assert_double_eq_tol(dist3(l.shoulder, l.elbow), k->l, 1e-9);
  ck_assert_double_eq_tol(dist3(l.elbow, l.wrist), k->l, 1e-9);
  ck_assert_double_eq_tol(dist3(l.wrist, l.tip), k->ll, 1e-9);
  ck_assert_double_eq_tol(l.tip[0], 8, 1e-9);
  ck_assert_double_eq_tol(l.tip[1], 3, 1e-9);
  ck_assert_double_eq_tol(l.tip[2], 2, 1e-9);
  ck_assert_double_eq_tol(dist3(l.finger[0], l.finger[1]), 1.25, 1e-9);
  ck_assert_double_eq_tol(l.grip, 1.25, 1e-9);
  dz = l.tip[2] - l.wrist[2];
  ax = sqrt((l.tip[0]-l.wrist[0])*(l.tip[0]-l.wrist[0]) + (l.tip[1]-l.wrist[1])*(l.tip[1]-l.wrist[1]));
  ck_assert_double_eq_tol(atan2(dz, ax) * 180 / M_PI, -60, 1e-9);
  q = (tm_pose){ 5, -4, 6, -90, 0, 0.5 };
  ck_assert_int_eq(tm_links_along(&p, &q, 0, 10, &f0), TM_OK);
  ck_assert_int_eq(tm_links_along(&p, &q, 10, 10, &fn), TM_OK);
  ck_assert_int_eq(tm_links_along(&p, &q, 5, 10, &mid), TM_OK);
  ck_assert_double_eq_tol(dist3(f0.tip, l.tip), 0, 1e-9);
  ck_assert_double_eq_tol(fn.tip[1], -4, 1e-9);
  ck_assert_double_eq_tol(dist3(mid.elbow, mid.shoulder), k->l, 1e-9);
  ck_assert_double_eq_tol(mid.grip, (1.25 + 0.5) / 2, 1e-9);
  q.x = 30;                                    /* out of reach: refused */
  ck_assert_int_eq(tm_links_along(&p, &q, 1, 2, &mid), TM_ERR_REACH);
  ck_assert_int_eq(tm_links_along(&p, &p, 3, 2, &mid), TM_ERR_ARG);
  ck_assert_int_eq(tm_links_raw_with(k, NULL, &mid), TM_ERR_ARG);
}
END_TEST

static Suite *kin_suite(void)
{
  Suite *s = suite_create("tm_kin");
  TCase *c = tcase_create("core");
  tcase_set_timeout(c, 60);
  tcase_add_test(c, t_appendix_e_b);
  tcase_add_test(c, t_appendix_e_a);
  tcase_add_test(c, t_default_is_b);
  tcase_add_test(c, t_home);
  tcase_add_test(c, t_home_counts);
  tcase_add_test(c, t_rounding);
  tcase_add_test(c, t_asymmetry);
  tcase_add_test(c, t_round_trip_b);
  tcase_add_test(c, t_round_trip_a);
  tcase_add_test(c, t_round_trip_nearest);
  tcase_add_test(c, t_nearest_home);
  tcase_add_test(c, t_margins);
  tcase_add_loop_test(c, t_limits, 0, (int)(sizeof limit_cases / sizeof limit_cases[0]));
  tcase_add_test(c, t_limit_edges);
  tcase_add_test(c, t_null_args);
  tcase_add_test(c, t_status_strings);
  tcase_add_test(c, t_words);
  tcase_add_test(c, t_delta);
  tcase_add_test(c, t_links);
  suite_add_tcase(s, c);
  return s;
}

int main(void)
{
  SRunner *r = srunner_create(kin_suite());
  int failed;
  srunner_run_all(r, CK_NORMAL);
  failed = srunner_ntests_failed(r);
  srunner_free(r);
  return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
