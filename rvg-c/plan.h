/*
** plan.h -- the MIC Planner embedded through SWI-Prolog's C interface.
*/
#ifndef rvg_plan_h
#define rvg_plan_h

#include "world.h"

/* Start Prolog and load planner.pl and rvg_bridge.pl from prolog_dir;
** 0, or -1 with a message in err. */
int rvg_plan_open(const char *argv0, const char *prolog_dir, char *err, int errsize);
void rvg_plan_close(void);
/* Call a goal (text) in module planner.  Returns 1 on success, 0 on
** failure and -1 on a Prolog error; why gets the one-line reason. */
int rvg_plan_call(const char *goal, int quiet, char *why, int whysize);
/* Read the planner's world into w; 0 or -1. */
int rvg_plan_snapshot(rvg_world *w);

#endif
