/*
** bench_kin.c: IK solves per second for the TeachMover kinematics.
**
** A fixed pseudo-random stream of poses spread over the workspace (most
** reachable, some not, as a planner would produce) is solved for about
** one second of wall time; the figure printed is solves per second, plus
** FK solves per second.  The stream is generated before timing starts.
** Each figure has its baseline from the same run: the libm calls that a
** solve cannot do without (IK: two atan2, one acos, one sincos, two sqrt;
** FK: four sincos) on the same inputs, and the ratio solve / floor.
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "tm_kin.h"

#define NPOSE 4096

static double now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + ts.tv_nsec / 1e9;
}

static double urand(unsigned *seed, double lo, double hi)
{
  *seed = *seed * 1103515245u + 12345u;
  return lo + (hi - lo) * ((*seed >> 8) & 0xFFFFFF) / (double)0xFFFFFF;
}

/* Solves (or floor evaluations) per second over the stream, best of 3. */
typedef double (*bench_fn)(const tm_pose *, tm_steps *);

static double rate(bench_fn f, const tm_pose *poses, tm_steps *steps, double *sink)
{
  double best = 0;
  for (int r = 0; r < 3; r++) {
    long n = 0;
    double t0 = now(), t1;
    do {
      for (int i = 0; i < NPOSE; i++) *sink += f(&poses[i], &steps[i]);
      n += NPOSE;
      t1 = now();
    } while (t1 - t0 < 0.3);
    if (n / (t1 - t0) > best) best = n / (t1 - t0);
  }
  return best;
}

static double ik_one(const tm_pose *p, tm_steps *s) { return tm_ik_solve(p, s) == TM_OK; }

static double ik_floor(const tm_pose *p, tm_steps *s)
{
  double sp, cp;
  (void)s;
  sincos(p->pitch, &sp, &cp);
  return atan2(p->y, p->x) + sqrt(p->x * p->x + p->y * p->y) + atan2(p->z, sp)
       + acos(cp * 0.5) + sqrt(p->z * p->z + cp * cp);
}

static double fk_one(const tm_pose *p, tm_steps *s)
{
  tm_pose q;
  (void)p;
  (void)tm_fk_solve(s, &q);
  return q.x;
}

static double fk_floor(const tm_pose *p, tm_steps *s)
{
  double a, b, c, d, e, f, g, h;
  (void)p;
  sincos(s->j[0] * 1e-3, &a, &b);
  sincos(s->j[1] * 1e-3, &c, &d);
  sincos(s->j[2] * 1e-3, &e, &f);
  sincos(s->j[3] * 1e-3, &g, &h);
  return a + b + c + d + e + f + g + h;
}

int main(void)
{
  static tm_pose poses[NPOSE];
  static tm_steps steps[NPOSE];
  unsigned seed = 1986;
  long n = 0, ok = 0, i;
  double t0, t1, sink = 0;
  for (i = 0; i < NPOSE; i++) {
    tm_pose p = { urand(&seed, 0, 16), urand(&seed, -12, 12), urand(&seed, 0, 12),
                  urand(&seed, -90, 0), urand(&seed, -180, 180), urand(&seed, 0, 3) };
    poses[i] = p;
    steps[i] = (tm_steps){ { 0, 0, 0, 0, 0, 0 } };
  }
  t0 = now();
  do {
    for (i = 0; i < NPOSE; i++)
      ok += tm_ik_solve(&poses[i], &steps[i]) == TM_OK;
    n += NPOSE;
    t1 = now();
  } while (t1 - t0 < 1.0);
  printf("kin bench: %.0f IK solves/s (%ld solves, %.1f%% reachable)\n",
         n / (t1 - t0), n, 100.0 * ok / n);
  n = 0;
  t0 = now();
  do {
    for (i = 0; i < NPOSE; i++) {
      tm_pose q;
      (void)tm_fk_solve(&steps[i], &q);
      sink += q.x;
    }
    n += NPOSE;
    t1 = now();
  } while (t1 - t0 < 1.0);
  printf("kin bench: %.0f FK solves/s (checksum %.3f)\n", n / (t1 - t0), sink / n);
  {
    double ik = rate(ik_one, poses, steps, &sink), ikf = rate(ik_floor, poses, steps, &sink);
    double fk = rate(fk_one, poses, steps, &sink), fkf = rate(fk_floor, poses, steps, &sink);
    printf("kin bench: IK %.1f ns/solve, its libm floor %.1f ns: the solve takes %.2fx the floor\n",
           1e9 / ik, 1e9 / ikf, ikf / ik);
    printf("kin bench: FK %.1f ns/solve, its libm floor %.1f ns: the solve takes %.2fx the floor (checksum %.3g)\n",
           1e9 / fk, 1e9 / fkf, fkf / fk, sink);
    /* the summary rows make bench collects (tests/bench.sh) */
    printf("goal | IK solves/s | %.1fM/s | its libm floor %.1fM/s | %.2fx the floor's time | >= 10M/s | %s\n",
           ik / 1e6, ikf / 1e6, ikf / ik, ik >= 1e7 ? "met" : "NOT met");
    printf("goal | FK solves/s | %.1fM/s | its libm floor %.1fM/s | %.2fx the floor's time | >= 10M/s | %s\n",
           fk / 1e6, fkf / 1e6, fkf / fk, fk >= 1e7 ? "met" : "NOT met");
  }
  return 0;
}
