/*
** tm_proto.h: the TeachMover host protocol (@STEP, @READ, @QWRITE, ...).
**
** Two halves.  The pure half formats commands, parses replies, packs program
** steps and computes how long a move takes and how long to wait for its
** reply; tmsim shares it, so the simulator and the host agree on the wire
** format and the timing model by construction.  The session half runs one
** command at a time over a tm_link: flush stale input, send, wait for the
** CR-terminated reply with a timeout, parse.
**
** The rule the session half enforces: a move is never resent.  When a @STEP
** does not end with reply 1 (reply 2 = STOP key, reply 0 = refused or cut
** short, a timeout, a garbled reply, a dead link) it asks the arm where it is
** with @READ and returns those registers; if even that fails the position is
** reported unknown (TM_PROTO_LOST), and the caller must resynchronise.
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
  TM_PROTO_OK = 0,                   /* reply 1: done, registers as commanded */
  TM_PROTO_STOPPED,                  /* reply 2: STOP key; registers re-read */
  TM_PROTO_REFUSED,                  /* reply 0: cut short / refused; registers re-read */
  TM_PROTO_NOREPLY,                  /* timeout or garbage; registers re-read */
  TM_PROTO_LOST                      /* no usable answer even to @READ: position unknown */
} tm_proto_status;

typedef struct tm_proto_result {
  tm_proto_status status;            /* what happened */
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
/* Program step <-> @QWRITE words (absolute counts, docs/teachmover.md §4). */
void tm_proto_pack(int speed, const int32_t pos[TM_NMOTORS], int16_t w[TM_PROG_WORDS]);
/* Returns the function byte (1 = move); fills SPEED and POS. */
int tm_proto_unpack(const int16_t w[TM_PROG_WORDS], int *speed, int32_t pos[TM_NMOTORS]);

/* ---- session half ---------------------------------------------------- */

typedef struct tm_proto tm_proto;

tm_proto *tm_proto_open(const char *port, char *err, size_t errlen);
tm_proto *tm_proto_wrap(tm_link *link);      /* takes ownership of LINK */
void tm_proto_close(tm_proto *p);
tm_link *tm_proto_link(tm_proto *p);
const char *tm_proto_error(const tm_proto *p);
void tm_proto_set_timeout_scale(tm_proto *p, double scale);

/* Cached registers (valid after a successful @READ/@RESET/@STEP). */
int tm_proto_registers(const tm_proto *p, int32_t reg[TM_NMOTORS]);

/* @READ: registers and the IN word.  0, or -1 with a message. */
int tm_proto_read(tm_proto *p, int32_t reg[TM_NMOTORS], int *in);
/* @STEP: one relative move; never resent.  Returns res->status. */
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
/* @QWRITE n,w1..w7.  Reply code or -1. */
int tm_proto_qwrite(tm_proto *p, int n, const int16_t w[TM_PROG_WORDS]);
/* @QDUMP into PROG; returns the number of steps read or -1. */
int tm_proto_qdump(tm_proto *p, int16_t prog[TM_PROG_STEPS][TM_PROG_WORDS]);

#endif
