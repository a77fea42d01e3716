/*
** bench_link.c: protocol round trips per second against tmsim on a pty.
**
** Starts ./tmsim with --instant (moves take no time), then times
** @READ exchanges, zero-length @STEPs, and full CALC moves between two
** Appendix B points (IK + @STEP + reply + the @READ that checks it).  A pty is far faster than the
** arm's 9600 baud line (about 960 bytes/s, so a @READ exchange costs ~35
** ms on the wire); the numbers measure the software, not the link.
*/
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "calc_core.h"

extern char **environ;

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + ts.tv_nsec / 1e9;
}

int main(void)
{
  char link[64], err[256];
  pid_t pid;
  int n = 2000;
  calc *c = NULL;
  calc_result r;
  tm_proto_result pr;
  int32_t zero[TM_NMOTORS] = { 0 };
  const tm_pose a = { 5, 0, 5, -90, 0, 0 }, b = { 8, 0, 5, -90, 90, 3 };

  snprintf(link, sizeof link, "/tmp/bench-tmsim-%d", (int)getpid());
  char *argv[] = { "tmsim", "--link", link, "--instant", "--quiet", NULL };
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);  /* its pty name */
  if (posix_spawn(&pid, "./tmsim", &fa, NULL, argv, environ) != 0) {
    perror("bench_link: ./tmsim");
    return 1;
  }
  for (int i = 0; i < 100 && c == NULL; i++) {
    usleep(20000);
    if (access(link, F_OK) == 0) c = calc_connect(link, err, sizeof err);
  }
  if (c == NULL) {
    fprintf(stderr, "bench_link: %s\n", err);
    kill(pid, SIGTERM);
    return 1;
  }

  double t0 = now_s();
  for (int i = 0; i < n; i++)
    if (tm_proto_read(calc_proto(c), NULL, NULL) < 0) return 1;
  double t1 = now_s();
  for (int i = 0; i < n; i++)
    if (tm_proto_step(calc_proto(c), 240, zero, -1, &pr) != TM_PROTO_OK) return 1;
  double t2 = now_s();
  for (int i = 0; i < n; i++)
    if (calc_move(c, i % 2 ? &a : &b, 15, &r) != CALC_OK) return 1;
  double t3 = now_s();

  printf("bench_link: @READ round trips   %8.0f /s  (%d in %.3f s)\n", n / (t1 - t0), n, t1 - t0);
  printf("bench_link: @STEP 0 (+ its @READ)%7.0f /s  (%d in %.3f s)\n", n / (t2 - t1), n, t2 - t1);
  printf("bench_link: calc_move (IK+@STEP+@READ) %5.0f /s  (%d in %.3f s)\n", n / (t3 - t2), n, t3 - t2);
  calc_disconnect(c);
  kill(pid, SIGTERM);
  waitpid(pid, NULL, 0);
  return 0;
}
