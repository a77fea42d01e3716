/*
** tm_proto.h: the TeachMover host protocol (@STEP, @READ, @QWRITE, ...).
**
** Two halves.  The pure half formats commands, parses replies, packs program
** steps, computes how long a move takes and how long to wait for its reply,
** and parses numbers strictly for every option parser of calc/; tmsim shares
** it, so the simulator and the host agree on the wire format and the timing
** model by construction.  The session half runs one command at a time over a
** tm_link: check the line is quiet, send, wait for the CR-terminated reply
** with a timeout, parse.
**
** The rules the session half enforces:
**
**   - one reply per command.  A byte that arrives while no command is
**     outstanding (line noise, or a second "done" for the last command)
**     is a fault, never silently dropped before a move;
**   - a move is never resent.  When a @STEP does not end with reply 1
**     (reply 2 = STOP key, reply 0 = joint limit, a timeout, a garbled
**     reply, a duplicate, a dead link) it asks the arm where it is with
**     @READ and returns those registers, with the fault named; if even
**     that fails the position is reported unknown (TM_PROTO_LOST);
**   - a "done" is checked: after reply 1 the registers are read back
**     and must be the target, so the caller never believes the arm is
**     somewhere it has not reached.
*/
#ifndef tm_proto_h
#define tm_proto_h

#include <stddef.h>
#include <stdint.h>

#include "tm_link.h"

#define TM_NMOTORS     6       /* base, shoulder, elbow, r. wrist, l. wrist, grip */
#define TM_PROG_STEPS  126     /* program memory slots (thesis Appendix E) */
#define TM_PROG_WORDS  7       /* data words per @QWRITE step after the number */
#define TM_SPEED_MAX   240     /* fastest @STEP speed byte */
#define TM_REPLY_MS    2000    /* wait for a reply that involves no motion */
#define TM_LINE_MAX    160     /* longest reply line accepted */

/* Outcome of a command that may move the arm. */
typedef enum tm_proto_status {
  TM_PROTO_OK = 0,                   /* reply 1, checked: registers at the target */
  TM_PROTO_STOPPED,                  /* reply 2: STOP key; registers re-read */
  TM_PROTO_REFUSED,                  /* reply 0: joint limit; registers re-read */
  TM_PROTO_FAULT,                    /* any other fault (res->fault); registers re-read */
  TM_PROTO_LOST                      /* no usable answer even to @READ: position unknown */
} tm_proto_status;

/* What went wrong, for the caller to name (docs/calc.md, the fault table). */
typedef enum tm_fault {
  TM_FAULT_NONE = 0,                 /* nothing */
  TM_FAULT_LIMIT,                    /* reply 0: the controller refused or cut the move short */
  TM_FAULT_STOP_KEY,                 /* reply 2: the STOP key on the pendant */
  TM_FAULT_GARBLED,                  /* a reply that does not parse, partial or overlong */
  TM_FAULT_TIMEOUT,                  /* no reply in time: the arm is silent */
  TM_FAULT_NOISE,                    /* stray bytes while no command was outstanding */
  TM_FAULT_DUPLICATE,                /* two replies to one command, or a "done" too early */
  TM_FAULT_HANGUP,                   /* the line closed */
  TM_FAULT_RESTART,                  /* the registers changed off the move's path: a restart */
  TM_FAULT_LINE                      /* any other error of the serial line */
} tm_fault;

/* How far the arm got, judged from the registers read back. */
typedef enum tm_moved {
  TM_MOVED_UNKNOWN = 0,              /* registers unknown before or after */
  TM_MOVED_NONE,                     /* still where the move started */
  TM_MOVED_PART,                     /* on the move's path, short of the target */
  TM_MOVED_ALL,                      /* at the target */
  TM_MOVED_OFF                       /* off the move's path (TM_FAULT_RESTART) */
} tm_moved;

typedef struct tm_proto_result {
  tm_proto_status status;            /* what happened */
  tm_fault fault;              /* which fault; TM_FAULT_NONE when status is TM_PROTO_OK */
  tm_moved moved;              /* how far the arm got */
  int reply;                   /* reply code 0/1/2, or -1 when none came */
  int reg_known;               /* 1 if reg[] holds the arm's registers */
  int32_t reg[TM_NMOTORS];     /* the registers after the command */
  char why[TM_LINK_ERRLEN];    /* one-line explanation when status != TM_PROTO_OK */
} tm_proto_result;

/* ---- pure half ------------------------------------------------------- */

/* "@STEP sp,j1,...,j6[,out]\r"; OUT < 0 leaves it out.  Returns length. */
int tm_proto_format_step(char *buf, size_t n, char ch, int speed,
                         const int32_t j[TM_NMOTORS], int out);
/* Parse up to MAX comma/space separated integers; -1 if anything else. */
int tm_proto_parse_ints(const char *line, long *v, int max);
/* A reply status line "0", "1" or "2"; -1 otherwise. */
int tm_proto_parse_status(const char *line);
/* Milliseconds per half-step at SPEED (clamped to 0..240), real arm. */
double tm_proto_halfstep_ms(int speed);
/* How long the real arm takes for the relative move J at SPEED. */
double tm_proto_move_ms(int speed, const int32_t j[TM_NMOTORS]);
/* How long to wait for the reply to that move: SCALE * 1.5 * move + 2 s. */
int tm_proto_step_timeout_ms(int speed, const int32_t j[TM_NMOTORS], double scale);
/* The same wait with an explicit REPLY_MS in place of TM_REPLY_MS. */
int tm_proto_motion_timeout_ms(int speed, const int32_t j[TM_NMOTORS], double scale,
                               int reply_ms);
/* Fault names: tm_fault_name gives the planner's atom ("joint_limit",
** "stop_key", ...), tm_fault_str the words ("joint limit", "STOP key"). */
const char *tm_fault_name(tm_fault f);
const char *tm_fault_str(tm_fault f);
const char *tm_moved_name(tm_moved m);            /* "none", "part", "all", ... */
/* Strict number parsing for option parsers: the whole of S (no leading or
** trailing garbage, no empty string), finite, within LO..HI.  0 and the
** value in *OUT, or -1 and *OUT untouched. */
int tm_parse_double(const char *s, double lo, double hi, double *out);
int tm_parse_long(const char *s, long lo, long hi, long *out);
/* Program step <-> @QWRITE words (absolute counts, docs/teachmover.md §5). */
void tm_proto_pack(int speed, const int32_t pos[TM_NMOTORS], int16_t w[TM_PROG_WORDS]);
/* Returns the function byte (1 = move); fills SPEED and POS. */
int tm_proto_unpack(const int16_t w[TM_PROG_WORDS], int *speed, int32_t pos[TM_NMOTORS]);

/* ---- session half ---------------------------------------------------- */

typedef struct tm_proto tm_proto;

/* Open PORT.  $TEACHMOVER_TIMEOUT_SCALE (0.001..1000, multiplies motion
** timeouts) and $TEACHMOVER_REPLY_MS (1..60000, the wait for a reply
** without motion, default 2000) are read here, so every program that opens
** a TeachMover port honours them (calc, calc.so, micc --download); a value
** that is not a number in range is refused: NULL, and ERR names the
** variable.  NULL and ERR on any other failure too. */
tm_proto *tm_proto_open(const char *port, char *err, size_t errlen);
tm_proto *tm_proto_wrap(tm_link *link);      /* takes ownership of LINK */
void tm_proto_close(tm_proto *p);
tm_link *tm_proto_link(tm_proto *p);
const char *tm_proto_error(const tm_proto *p);
void tm_proto_set_timeout_scale(tm_proto *p, double scale);
/* Wait for a reply that involves no motion (default TM_REPLY_MS); also
** the slack added to every motion timeout.  MS outside 1..3600000 is ignored. */
void tm_proto_set_reply_ms(tm_proto *p, int ms);
/* The kind of the last failure of a call that returned -1. */
tm_fault tm_proto_fault(const tm_proto *p);

/* Cached registers (valid after a successful @READ/@RESET/@STEP). */
int tm_proto_registers(const tm_proto *p, int32_t reg[TM_NMOTORS]);

/* @READ: registers and the IN word.  0, or -1 with a message.  Stray input
** before it is dropped, and status lines before its own (a late reply to a
** failed move) are skipped: reading back is always safe. */
int tm_proto_read(tm_proto *p, int32_t reg[TM_NMOTORS], int *in);
/* @STEP: one relative move; never resent; a reply 1 is checked by @READ
** against the target.  Returns res->status. */
tm_proto_status tm_proto_step(tm_proto *p, int speed, const int32_t j[TM_NMOTORS],
                        int out, tm_proto_result *res);
/* @CLOSE: close the gripper until it meets the object; re-reads. */
tm_proto_status tm_proto_close_grip(tm_proto *p, tm_proto_result *res);
/* @RUN: run the stored program from step START; re-reads.  TIMEOUT_MS. */
tm_proto_status tm_proto_run(tm_proto *p, int start, int timeout_ms, tm_proto_result *res);
/* @RESET (registers zeroed, motors off), @SET (back to the pendant),
** @ARM c.  Each returns the reply code 0/1/2, or -1 with a message. */
int tm_proto_reset(tm_proto *p);
int tm_proto_set(tm_proto *p);
int tm_proto_arm(tm_proto *p, char c);
/* @QWRITE n,w1..w7.  Reply code or -1.  Like @RESET, @SET and @ARM, it
** fails (TM_FAULT_NOISE or TM_FAULT_DUPLICATE) if stray input is waiting. */
int tm_proto_qwrite(tm_proto *p, int n, const int16_t w[TM_PROG_WORDS]);
/* @QDUMP into PROG; returns the number of steps read or -1. */
int tm_proto_qdump(tm_proto *p, int16_t prog[TM_PROG_STEPS][TM_PROG_WORDS]);

#endif
