/*
** bench_kin.c: IK solves per second for the TeachMover kinematics.
**
** A fixed pseudo-random stream of poses spread over the workspace (most
** reachable, some not, as a planner would produce) is solved for about
** one second of wall time; the figure printed is solves per second, plus
** FK solves per second.  The stream is generated before timing starts.
*/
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
  return 0;
}
