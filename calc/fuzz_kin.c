/*
** fuzz_kin.c: libFuzzer target for the TeachMover kinematics.
**
** Feeds arbitrary bit patterns as the six doubles of a pose (NaN,
** infinities, denormals, huge values included) to the limit check, IK
** and FK, and checks the library's promises: no crash, no sanitizer
** report, the check and the solve agree, and a solved pose comes back
** through FK within the rounding bound (0.05 in).
*/
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "tm_kin.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  double v[6] = { 5, 0, 0, -90, 0, 0 };
  tm_pose p, q;
  tm_steps s;
  tm_status a, b;
  memcpy(v, data, size < sizeof v ? size : sizeof v);
  p = (tm_pose){ v[0], v[1], v[2], v[3], v[4], v[5] };
  a = tm_ik_check(&p);
  b = tm_ik_solve(&p, &s);
  if (a != b || b > TM_ERR_ARG)
    abort();
  if (b == TM_OK) {
    (void)tm_fk_solve(&s, &q);
    if (fabs(q.x - p.x) > 0.05 || fabs(q.y - p.y) > 0.05 || fabs(q.z - p.z) > 0.05)
      abort();
  }
  (void)tm_status_str(b);
  return 0;
}
