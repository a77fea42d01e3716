/*
** calc_core.h: CALC, the thesis's bridge from planner points to arm motion.
**
** In the thesis (§3.2.1) CALC takes the planner's current and next point,
** checks the range, converts the next point to motor steps, sends them to
** the TeachMover, waits for the handshake, and after an emergency stop
** reads back where the arm really is.  This module is that program as a
** library, shared by calc.so (the planner's foreign library) and the calc
** command line.  It joins the kinematics (tm_kin) and the protocol
** (tm_proto) and adds two rules of its own:
**
**   - no rounding drift: a move's target is the absolute count vector of
**     the target point (tm_ik_solve, the same counts micc stores with
**     @QWRITE), and the @STEP sent is that minus the arm's registers;
**   - after the position is lost, motion is refused until calc_connect.
**
** Every outcome but CALC_OK names its fault (tm_fault, the protocol's
** kinds) and says how far the arm got (tm_moved), so
** the planner can tell "the arm did not move" from "it stopped short" and
** from "it got there but the move was not confirmed".
*/
#ifndef calc_core_h
#define calc_core_h

#include <stddef.h>
#include <stdint.h>

#include "tm_kin.h"
#include "tm_proto.h"

#define CALC_SPEED_MAX 15       /* the planner's speed/1 scale is 0..15 */

typedef enum calc_outcome {
  CALC_OK = 0,                  /* the arm is at the target */
  CALC_REJECTED,                /* the kinematics refused it; nothing sent */
  CALC_STOPPED,                 /* the move ended early; actual pose known */
  CALC_LOST                     /* position unknown (or reset by a restart): reconnect */
} calc_outcome;

typedef struct calc_result {
  calc_outcome outcome;         /* what happened */
  tm_fault fault;               /* which fault, for CALC_STOPPED and CALC_LOST */
  tm_moved moved;               /* how far the arm got (CALC_STOPPED) */
  char reason[TM_LINK_ERRLEN];  /* why, for anything but CALC_OK: the fault's words first */
  int known;                    /* reg/actual are valid */
  int32_t reg[TM_NMOTORS];      /* the arm's registers afterwards */
  tm_pose actual;               /* their forward kinematics */
} calc_result;

typedef struct calc calc;       /* one connection to an arm */

/* The @STEP speed byte for planner speed S (0..15): 16*S, 15 -> 240. */
int calc_speed_byte(int s);

/* Pure kinematics: NULL if P is reachable, else the limit broken. */
const char *calc_check(const tm_pose *p);
/* Absolute counts of P (relative to home); 0, or -1 and the reason. */
int calc_ik(const tm_pose *p, int32_t counts[TM_NMOTORS], const char **why);
/* Pose of register counts. */
void calc_fk(const int32_t counts[TM_NMOTORS], tm_pose *p);

/* Open PORT and synchronise: @READ the registers.  NULL and ERR on failure.
** tm_proto_open reads $TEACHMOVER_TIMEOUT_SCALE and $TEACHMOVER_REPLY_MS
** (and refuses a value that is not a number in range, naming the variable). */
calc *calc_connect(const char *port, char *err, size_t errlen);
void calc_disconnect(calc *c);
int calc_is_lost(const calc *c);
tm_proto *calc_proto(calc *c);

/* Move to TO at planner speed S with one @STEP. */
calc_outcome calc_move(calc *c, const tm_pose *to, int s, calc_result *r);
/* @CLOSE: close on the object; the result holds the new registers. */
calc_outcome calc_close_grip(calc *c, calc_result *r);
/* @READ: registers and pose.  0, or -1 with the reason in R. */
int calc_read(calc *c, calc_result *r);
/* @RESET at home: registers to zero.  0, or -1 with the reason in R. */
int calc_reset(calc *c, calc_result *r);

#endif
