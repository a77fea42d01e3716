/*
** tmsim_arm.h: the simulated TeachMover controller, as pure logic.
**
** Everything tmsim knows about the arm lives here and does no I/O: the six
** motor registers, the program memory, the command interpreter, and motion
** as a sequence of half-steps advanced by elapsed time.  tmsim.c owns the
** pty, the clock, the signals and the log, and feeds this module lines and
** milliseconds; the unit test drives it directly.
**
** Motion: every motor moves together, linearly, so that at half-step k of a
** move of n (n = the longest joint) motor i is at from[i] + round(k*d[i]/n).
** Before each half-step the new registers are checked against the joint
** limits (the kinematics library's limits, through forward kinematics); a
** half-step that would break one is not taken, the move ends there and the
** reply is 0.  The STOP key ends the move where it is with reply 2.
*/
#ifndef tmsim_arm_h
#define tmsim_arm_h

#include <stddef.h>
#include <stdint.h>

#include "tm_proto.h"

#define TMSIM_CLOSE_SPEED 120   /* @CLOSE closes slowly, at this speed */
#define TMSIM_REPLY_MAX   8192  /* longest reply (@QDUMP: 126 lines) */

/* Joint-limit predicate: 0 if REG is allowed, else 1 and a reason in WHY. */
typedef int (*tmsim_limit_fn)(const int32_t reg[TM_NMOTORS], char *why, size_t n);

typedef enum tmsim_kind {
  TMSIM_MOVE_STEP = 1,          /* @STEP */
  TMSIM_MOVE_CLOSE,             /* @CLOSE */
  TMSIM_MOVE_RUN                /* @RUN, one program step at a time */
} tmsim_kind;

typedef struct tmsim_motion {
  int active;                   /* a move is in flight */
  tmsim_kind kind;              /* which command started it */
  int32_t from[TM_NMOTORS];     /* registers when the segment began */
  int32_t d[TM_NMOTORS];        /* relative move of the segment */
  long n;                       /* half-steps of the longest joint */
  long k;                       /* half-steps done */
  double period_ms;             /* real-arm time per half-step */
  double t_ms;                  /* real-arm time spent in the segment */
  int run_step;                 /* @RUN: program step being executed */
  int result;                   /* reply code once !active: 1, 2 or 0 */
  char why[96];                 /* reason for a reply 0 */
  int cut;                      /* fault injection: end the segment early */
  long cut_k;                   /* after this many half-steps of it */
  int cut_result;               /* with this reply (2 STOP key, 0 joint limit) */
  int mark;                     /* fault injection: pause at a half-step */
  long mark_k;                  /* after this many half-steps of the segment */
  int at_mark;                  /* 1 once advance paused there (the caller clears it) */
} tmsim_motion;

typedef struct tmsim_arm {
  int32_t reg[TM_NMOTORS];      /* motor position registers, half-steps */
  int16_t prog[TM_PROG_STEPS][TM_PROG_WORDS];  /* program memory */
  char ch;                      /* command character ('@' until @ARM) */
  int last_key;                 /* last pendant key: 0 none, 7 Stop */
  int in_bits;                  /* user input bits (low byte of IN) */
  int out_bits;                 /* user output bits from @STEP */
  int powered;                  /* motors energised (off after @RESET) */
  int pendant;                  /* 1 after @SET: the pendant has control */
  double object_in;             /* width of the object between the fingers, in; <0 none */
  double grip_per_in;           /* motor-6 half-steps per inch of opening */
  tmsim_limit_fn limit;         /* joint-limit predicate */
} tmsim_arm;

/* Registers zero (the home pose), memory zero, '@', kinematic limits. */
void tmsim_arm_init(tmsim_arm *a);

/* Interpret one command LINE (without CR).  Either the complete reply is
** written to REPLY (CR-terminated lines) and 0 is returned, or a motion is
** started in M and 1 is returned: call tmsim_arm_advance until it ends,
** then tmsim_arm_motion_reply.  A line not for this arm's character, and
** an empty line, give 0 with an empty reply (the arm stays silent). */
int tmsim_arm_command(tmsim_arm *a, const char *line, char *reply, size_t n,
                      tmsim_motion *m);

/* Let DT_MS of real-arm time pass.  Returns 1 while M is still moving. */
int tmsim_arm_advance(tmsim_arm *a, tmsim_motion *m, double dt_ms);

/* Real-arm milliseconds until M takes its next half-step (for sleeping). */
double tmsim_arm_next_ms(const tmsim_motion *m);

/* The STOP key: end M where it is, reply 2. */
void tmsim_arm_stop(tmsim_arm *a, tmsim_motion *m);

/* Fault injection: end M's segment after K half-steps (K < 0: half of
** it; more than it has: at its end) with reply RESULT, 2 as the STOP key
** does, 0 as a joint limit does. */
void tmsim_arm_cut(tmsim_motion *m, long k, int result);

/* Fault injection: let tmsim_arm_advance pause M once, after K half-steps
** of its segment (K < 0: half of it; more than it has: at its end, before
** the reply), with M still active and M->at_mark set, so that the caller
** can act at that exact point (tmsim closes the line there); the next
** advance goes on. */
void tmsim_arm_mark(tmsim_motion *m, long k);

/* The reply line of a finished motion. */
int tmsim_arm_motion_reply(const tmsim_motion *m, char *reply, size_t n);

/* The default limit predicate: forward kinematics, then tm_ik_check. */
int tmsim_arm_kin_limit(const int32_t reg[TM_NMOTORS], char *why, size_t n);

#endif
