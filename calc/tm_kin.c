/*
** tm_kin.c: TeachMover inverse and forward kinematics and limit check.
**
** The model is the manual's published inverse kinematics (absolute joint
** elevations, differential wrist with the base angle added into roll,
** gripper cable riding the elbow) with the constants and the mixed
** rounding rule that reproduce the 294 data words of the thesis's
** Appendix E exactly (docs/kinematics.md, docs/teachmover.md section 8).  It
** is written as plain functions of their arguments so that the compiler,
** the simulator and the unit tests all see the same numbers; nothing
** here prints, allocates or keeps state.
*/
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "tm_kin.h"

#define PI      3.14159265358979323846
#define DEG     (PI / 180.0)
#define EPS     1e-9            /* slack on limit boundaries, degrees/inches */
#define CMAX    32767L          /* counts must fit a signed 16-bit word */

/* Variant A: the manual's geometry (H 7.625, LL 3.8) and home offsets
** (0, -508, 1162, 384, 384); elbow constant fitted to Appendix E. */
const tm_consts tm_variant_a = {
  "A",
  { 1125.0, -1125.0, -661.25, -1536.0 / (2 * PI), -1536.0 / (2 * PI), 370.9 },
  7.625, 7.0, 3.8,
  { 0, -508, 1162, 384, 384, 1162 }, 0
};

/* Variant B: the published elbow constant 4158 half-steps per turn and
** H - LL = 3.83 (LL shortened by 0.005 in); wide margins on every fit. */
const tm_consts tm_variant_b = {
  "B",
  { 1125.0, -1125.0, -4158.0 / (2 * PI), -1536.0 / (2 * PI), -1536.0 / (2 * PI), 370.9 },
  7.625, 7.0, 3.795,
  { 0, -507, 1163, 384, 384, 1163 }, 0
};

/* Variant B with honest rounding of the raw counts: the home pose is all
** zeros and every grid point comes back within 0.01 in, but the words
** differ from Appendix E (docs/kinematics.md section 6). */
const tm_consts tm_variant_b_nearest = {
  "B-nearest",
  { 1125.0, -1125.0, -4158.0 / (2 * PI), -1536.0 / (2 * PI), -1536.0 / (2 * PI), 370.9 },
  7.625, 7.0, 3.795,
  { 0, -507, 1163, 384, 384, 1163 }, 1
};

const tm_pose tm_home = { 5.0, 0.0, 0.0, -90.0, 0.0, 0.0 };

/* Joint angles of a pose, radians, before any limit is applied. */
typedef struct angles {
  double t[5];     /* theta1..theta5: base, shoulder, elbow (absolute), wrists */
  double rr;       /* horizontal distance of the fingertips from the base axis */
  double d;        /* distance shoulder axis to wrist centre */
} angles;

const tm_consts *tm_default_consts(void)
{
  return &tm_variant_b;
}

/* Counts never come near these; the clamp keeps the casts defined for
** any argument a caller might pass (NaN gives 0). */
#define RMAX 1e15

long tm_round_raw(double x)
{
  if (!(fabs(x) < RMAX))
    return isnan(x) ? 0 : x > 0 ? (long)RMAX : -(long)RMAX;
  return (long)trunc(x + 0.5);
}

long tm_round_home(double x)
{
  if (!(fabs(x) < RMAX))
    return isnan(x) ? 0 : x > 0 ? (long)RMAX : -(long)RMAX;
  return (long)lround(x);
}

static int bad_double(double v)
{
  return !isfinite(v);
}

/* The geometry shared by the check and the solve.  Returns TM_OK or
** TM_ERR_REACH when the wrist centre is beyond the two links. */
static tm_status pose_angles(const tm_consts *k, const tm_pose *p, angles *a)
{
  double P = p->pitch * DEG, R = p->roll * DEG;
  double r0, z0, beta, alpha, sp, cp;
  a->t[0] = atan2(p->y, p->x);
  sincos(P, &sp, &cp);
  r0 = a->rr - k->ll * cp;
  z0 = p->z - k->ll * sp - k->h;
  a->d = sqrt(r0 * r0 + z0 * z0);    /* finite and small: no hypot needed */
  if (a->d > 2 * k->l)
    return TM_ERR_REACH;
  beta = atan2(z0, r0);
  alpha = acos(a->d / (2 * k->l));
  a->t[1] = beta + alpha;
  a->t[2] = beta - alpha;
  a->t[3] = P - R - a->t[0];
  a->t[4] = P + R + a->t[0];
  return TM_OK;
}

/* The range checks, and the joint angles they need, computed once: the
** solve uses the angles of the check that admitted the pose. */
static tm_status checked_angles(const tm_consts *k, const tm_pose *p, angles *a)
{
  double sh, el, pr, ro;
  if (k == NULL || p == NULL)
    return TM_ERR_ARG;
  if (bad_double(p->x) || bad_double(p->y) || bad_double(p->z) ||
      bad_double(p->pitch) || bad_double(p->roll) || bad_double(p->grip))
    return TM_ERR_ARG;
  /* a huge x or y overflows to inf, which is beyond reach all the same */
  a->rr = sqrt(p->x * p->x + p->y * p->y);
  if (a->rr > TM_REACH_MAX + EPS)
    return TM_ERR_REACH;
  if (pose_angles(k, p, a) != TM_OK)
    return TM_ERR_REACH;
  if (a->rr < TM_BODY_MIN - EPS && p->z < TM_BODY_ZMAX)
    return TM_ERR_BODY;
  if (fabs(a->t[0] / DEG) > TM_BASE_MAX + EPS)
    return TM_ERR_BASE;
  sh = a->t[1] / DEG;
  if (sh < TM_SHOULDER_MIN - EPS || sh > TM_SHOULDER_MAX + EPS)
    return TM_ERR_SHOULDER;
  el = (a->t[2] - a->t[1]) / DEG;
  if (el < TM_ELBOW_MIN - EPS || el > TM_ELBOW_MAX + EPS)
    return TM_ERR_ELBOW;
  pr = p->pitch - a->t[2] / DEG;          /* hand relative to the forearm */
  if (fabs(pr) > TM_PITCH_MAX + EPS)
    return TM_ERR_PITCH;
  ro = p->roll + a->t[0] / DEG;           /* what the wrist cables see */
  if (fabs(ro) > TM_ROLL_MAX + EPS)
    return TM_ERR_ROLL;
  if (p->grip < TM_GRIP_MIN - EPS || p->grip > TM_GRIP_MAX + EPS)
    return TM_ERR_GRIP;
  return TM_OK;
}

tm_status tm_ik_check_with(const tm_consts *k, const tm_pose *p)
{
  angles a;
  return checked_angles(k, p, &a);
}

tm_status tm_ik_solve_with(const tm_consts *k, const tm_pose *p, tm_steps *out)
{
  angles a;
  tm_steps s;
  long raw[TM_NMOTORS];
  int i;
  tm_status st = checked_angles(k, p, &a);
  if (st != TM_OK)
    return st;
  if (out == NULL)
    return TM_ERR_ARG;
  for (i = 0; i < 5; i++)
    raw[i] = k->nearest ? tm_round_home(k->c[i] * a.t[i]) : tm_round_raw(k->c[i] * a.t[i]);
  raw[5] = raw[2] + (k->nearest ? tm_round_home(k->c[5] * p->grip)
                                : tm_round_raw(k->c[5] * p->grip));
  for (i = 0; i < TM_NMOTORS; i++) {
    s.j[i] = raw[i] - k->home[i];
    if (s.j[i] > CMAX || s.j[i] < -CMAX - 1)
      return TM_ERR_ARG;
  }
  *out = s;
  return TM_OK;
}

tm_status tm_ik_raw_with(const tm_consts *k, const tm_pose *p, double raw[TM_NMOTORS])
{
  angles a;
  int i;
  tm_status st = checked_angles(k, p, &a);
  if (st != TM_OK)
    return st;
  if (raw == NULL)
    return TM_ERR_ARG;
  for (i = 0; i < 5; i++)
    raw[i] = k->c[i] * a.t[i];
  raw[5] = raw[2] + k->c[5] * p->grip;
  return TM_OK;
}

tm_status tm_fk_raw_with(const tm_consts *k, const double raw[TM_NMOTORS], tm_pose *out)
{
  double t[5], P, rr, s0, c0, s1, c1, s2, c2, sp, cp;
  int i;
  if (k == NULL || raw == NULL || out == NULL)
    return TM_ERR_ARG;
  for (i = 0; i < 5; i++)
    t[i] = raw[i] / k->c[i];
  P = (t[3] + t[4]) / 2;
  sincos(t[0], &s0, &c0);
  sincos(t[1], &s1, &c1);
  sincos(t[2], &s2, &c2);
  sincos(P, &sp, &cp);
  rr = k->l * c1 + k->l * c2 + k->ll * cp;
  out->x = rr * c0;
  out->y = rr * s0;
  out->z = k->h + k->l * s1 + k->l * s2 + k->ll * sp;
  out->pitch = P / DEG;
  out->roll = ((t[4] - t[3]) / 2 - t[0]) / DEG;
  out->grip = (raw[5] - raw[2]) / k->c[5];
  return TM_OK;
}

tm_status tm_fk_solve_with(const tm_consts *k, const tm_steps *s, tm_pose *out)
{
  double raw[TM_NMOTORS];
  int i;
  if (k == NULL || s == NULL || out == NULL)
    return TM_ERR_ARG;
  /* HOME6 = HOME3, so raw6 - raw3 = J6 - J3: the gripper's own count */
  for (i = 0; i < TM_NMOTORS; i++)
    raw[i] = (double)(s->j[i] + k->home[i]);
  return tm_fk_raw_with(k, raw, out);
}

tm_status tm_ik_solve(const tm_pose *p, tm_steps *out)
{
  return tm_ik_solve_with(tm_default_consts(), p, out);
}

tm_status tm_fk_solve(const tm_steps *s, tm_pose *out)
{
  return tm_fk_solve_with(tm_default_consts(), s, out);
}

tm_status tm_ik_check(const tm_pose *p)
{
  return tm_ik_check_with(tm_default_consts(), p);
}

void tm_steps_delta(const tm_steps *from, const tm_steps *to, tm_steps *out)
{
  int i;
  for (i = 0; i < TM_NMOTORS; i++)
    out->j[i] = to->j[i] - from->j[i];
}

void tm_step_words(const tm_steps *s, int speed, int w[TM_STEP_WORDS])
{
  unsigned lo[TM_NMOTORS], hi[TM_NMOTORS];
  int i;
  for (i = 0; i < TM_NMOTORS; i++) {
    unsigned long u = (unsigned long)s->j[i] & 0xFFFFu;
    lo[i] = (unsigned)(u & 0xFFu);
    hi[i] = (unsigned)(u >> 8);
  }
  w[0] = (int)(int16_t)(uint16_t)(0x01u | ((unsigned)(255 - speed) & 0xFFu) << 8);
  for (i = 0; i < 3; i++) {
    w[1 + i] = (int)(int16_t)(uint16_t)(lo[2 * i] | lo[2 * i + 1] << 8);
    w[4 + i] = (int)(int16_t)(uint16_t)(hi[2 * i] | hi[2 * i + 1] << 8);
  }
}

int tm_words_step(const int w[TM_STEP_WORDS], tm_steps *s, int *speed)
{
  int i;
  unsigned h = (unsigned)w[0] & 0xFFFFu;
  if ((h & 0xFFu) != 0x01u)
    return 0;
  if (speed != NULL)
    *speed = 255 - (int)(h >> 8);
  for (i = 0; i < 3; i++) {
    unsigned lo = (unsigned)w[1 + i] & 0xFFFFu, hi = (unsigned)w[4 + i] & 0xFFFFu;
    s->j[2 * i] = (int16_t)(uint16_t)((lo & 0xFFu) | (hi & 0xFFu) << 8);
    s->j[2 * i + 1] = (int16_t)(uint16_t)((lo >> 8) | (hi >> 8) << 8);
  }
  return 1;
}

const char *tm_status_str(tm_status s)
{
  switch (s) {
  case TM_OK:           return "ok";
  case TM_ERR_REACH:    return "beyond reach";
  case TM_ERR_BODY:     return "too close to body";
  case TM_ERR_BASE:     return "base limit";
  case TM_ERR_SHOULDER: return "shoulder limit";
  case TM_ERR_ELBOW:    return "elbow limit";
  case TM_ERR_PITCH:    return "pitch limit";
  case TM_ERR_ROLL:     return "roll limit";
  case TM_ERR_GRIP:     return "gripper range";
  case TM_ERR_ARG:      return "bad argument";
  }
  return "unknown status";
}

const char *tm_status_limit(tm_status s)
{
  switch (s) {
  case TM_OK:           return "within all limits";
  case TM_ERR_REACH:    return "beyond reach (over 17.8 in from the base axis, "
                               "or wrist over 14 in from the shoulder)";
  case TM_ERR_BODY:     return "too close to body (under 2.25 in from the base "
                               "axis below z = 15 in)";
  case TM_ERR_BASE:     return "base outside -90..+90 deg";
  case TM_ERR_SHOULDER: return "shoulder outside -35..+144 deg";
  case TM_ERR_ELBOW:    return "elbow outside -149..0 deg";
  case TM_ERR_PITCH:    return "pitch outside -90..+90 deg of the forearm";
  case TM_ERR_ROLL:     return "roll outside -360..+360 deg";
  case TM_ERR_GRIP:     return "gripper outside 0..3 in";
  case TM_ERR_ARG:      return "bad argument (not a finite number, or counts "
                               "beyond 16 bits)";
  }
  return "unknown status";
}

/* --- links, for drawing the arm ------------------------------------- */

static void set3(double v[3], double x, double y, double z)
{
  v[0] = x; v[1] = y; v[2] = z;
}

tm_status tm_links_raw_with(const tm_consts *k, const double raw[TM_NMOTORS], tm_links *out)
{
  double t[5], P, rho, s0, c0, s1, c1, s2, c2, sp, cp, sr, cr, a[3], s[3], j[3];
  int i, f;
  if (k == NULL || raw == NULL || out == NULL)
    return TM_ERR_ARG;
  for (i = 0; i < 5; i++)
    t[i] = raw[i] / k->c[i];
  P = (t[3] + t[4]) / 2;
  rho = (t[4] - t[3]) / 2;                      /* roll relative to the arm */
  sincos(t[0], &s0, &c0);
  sincos(t[1], &s1, &c1);
  sincos(t[2], &s2, &c2);
  sincos(P, &sp, &cp);
  sincos(rho, &sr, &cr);
  set3(out->base, 0, 0, 0);
  set3(out->shoulder, 0, 0, k->h);
  set3(out->elbow, k->l * c1 * c0, k->l * c1 * s0, k->h + k->l * s1);
  set3(out->wrist, out->elbow[0] + k->l * c2 * c0, out->elbow[1] + k->l * c2 * s0,
       out->elbow[2] + k->l * s2);
  set3(a, cp * c0, cp * s0, sp);                /* the hand's axis, unit */
  set3(out->tip, out->wrist[0] + k->ll * a[0], out->wrist[1] + k->ll * a[1],
       out->wrist[2] + k->ll * a[2]);
  /* The jaws open across the arm's plane at roll 0; rolling turns that
  ** direction about the hand's axis (a is perpendicular to it). */
  set3(s, -s0, c0, 0);
  set3(j, cr * s[0] + sr * (a[1] * s[2] - a[2] * s[1]),
       cr * s[1] + sr * (a[2] * s[0] - a[0] * s[2]),
       cr * s[2] + sr * (a[0] * s[1] - a[1] * s[0]));
  out->grip = (raw[5] - raw[2]) / k->c[5];
  for (f = 0; f < 2; f++)
    for (i = 0; i < 3; i++)
      out->finger[f][i] = out->tip[i] + (f == 0 ? 0.5 : -0.5) * out->grip * j[i];
  return TM_OK;
}

tm_status tm_links_pose(const tm_pose *p, tm_links *out)
{
  return tm_links_along(p, p, 0, 1, out);
}

tm_status tm_links_along(const tm_pose *a, const tm_pose *b, int i, int n, tm_links *out)
{
  const tm_consts *k = tm_default_consts();
  double ra[TM_NMOTORS], rb[TM_NMOTORS], r[TM_NMOTORS], f;
  tm_status st;
  int m;
  if (a == NULL || b == NULL || out == NULL || n < 1 || i < 0 || i > n)
    return TM_ERR_ARG;
  if ((st = tm_ik_raw_with(k, a, ra)) != TM_OK || (st = tm_ik_raw_with(k, b, rb)) != TM_OK)
    return st;
  f = (double)i / n;
  for (m = 0; m < TM_NMOTORS; m++)
    r[m] = ra[m] + f * (rb[m] - ra[m]);
  return tm_links_raw_with(k, r, out);
}
