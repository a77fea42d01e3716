/*
** tm_kin.h: TeachMover kinematics (inverse, forward, limit check).
**
** This is the one place that knows the Microbot TeachMover's geometry,
** its motor constants and the rounding rule that reproduces the opcode
** table of the 1986 RVG thesis (Appendix E) word for word.  Both micc
** (the MIC compiler, which stores absolute counts with @QWRITE) and CALC
** (which moves the arm with relative @STEP commands) link it, so that a
** point means the same motor counts everywhere.  It is pure computation:
** no I/O, no allocation, no global state beyond two constant tables.
** See docs/kinematics.md for the model, the two constant sets and the
** @STEP versus @QWRITE rule.
*/
#ifndef tm_kin_h
#define tm_kin_h

/* Number of motors: 1 base, 2 shoulder, 3 elbow, 4 right wrist,
** 5 left wrist, 6 gripper.  Arrays are indexed 0..5 for motors 1..6. */
#define TM_NMOTORS 6

/* A Cartesian point as MIC writes it. */
typedef struct tm_pose {
  double x;        /* inches, forward from the base axis */
  double y;        /* inches, to the left (base + is toward +y) */
  double z;        /* inches, up from the table (fingertips) */
  double pitch;    /* degrees from horizontal, -90 = hand pointing down */
  double roll;     /* degrees, referenced to the workspace */
  double grip;     /* gripper opening, inches (0 closed .. 3 open) */
} tm_pose;

/* Motor positions in half-steps, relative to the home pose
** (5, 0, 0, -90, 0, 0) where @RESET zeroes the position registers.
** These are the values @QWRITE stores and @READ returns. */
typedef struct tm_steps {
  long j[TM_NMOTORS];   /* motors 1..6 at j[0]..j[5] */
} tm_steps;

/* Result of a solve.  Every limit that a point can break has its own
** code; the order below is the order in which tm_ik_check tests them. */
typedef enum tm_status {
  TM_OK = 0,
  TM_ERR_REACH,      /* beyond reach of the arm */
  TM_ERR_BODY,       /* hand too close to the body (base column) */
  TM_ERR_BASE,       /* base rotation beyond +/-90 deg */
  TM_ERR_SHOULDER,   /* shoulder elevation outside -35..+144 deg */
  TM_ERR_ELBOW,      /* elbow bend outside -149..0 deg (relative) */
  TM_ERR_PITCH,      /* wrist pitch beyond +/-90 deg of the forearm */
  TM_ERR_ROLL,       /* wrist roll beyond +/-360 deg */
  TM_ERR_GRIP,       /* gripper opening outside 0..3 in */
  TM_ERR_ARG         /* NULL pointer, NaN or infinite value, count overflow */
} tm_status;

/* One complete set of constants.  Two are built in (docs/kinematics.md
** section "Constants"); both reproduce Appendix E, 294 of 294 words. */
typedef struct tm_consts {
  const char *name;        /* "A" or "B" */
  double c[TM_NMOTORS];    /* half-steps per radian (motors 1-5), per inch (6) */
  double h;                /* table to shoulder axis, inches */
  double l;                /* shoulder-elbow = elbow-wrist, inches */
  double ll;               /* wrist axis to fingertips, inches */
  long home[TM_NMOTORS];   /* raw counts at the home pose (Round half away) */
  int nearest;             /* 0: raw counts trunc(x+0.5), as Appendix E;
                              1: half away from zero (more accurate) */
} tm_consts;

extern const tm_consts tm_variant_a;   /* manual geometry, C3 = -661.25 */
extern const tm_consts tm_variant_b;   /* C3 = -4158/2pi, H-LL = 3.83; default */
extern const tm_consts tm_variant_b_nearest;  /* B, raw counts rounded to
                                                 nearest: not Appendix E */

/* The home pose, (5, 0, 0, -90, 0, 0). */
extern const tm_pose tm_home;

/* Joint limits, degrees (and inches for the gripper, reach). */
#define TM_REACH_MAX     17.8    /* max horizontal reach RR, inches */
#define TM_BODY_MIN      2.25    /* min RR while z < TM_BODY_ZMAX, inches */
#define TM_BODY_ZMAX     15.0
#define TM_BASE_MAX      90.0
#define TM_SHOULDER_MIN  (-35.0)
#define TM_SHOULDER_MAX  144.0
#define TM_ELBOW_MIN     (-149.0)
#define TM_ELBOW_MAX     0.0
#define TM_PITCH_MAX     90.0
#define TM_ROLL_MAX      360.0
#define TM_GRIP_MIN      0.0
#define TM_GRIP_MAX      3.0

/* Inverse kinematics with the default constants (variant B).
** On success *out holds the counts relative to home; on failure *out is
** left untouched and the status names the first limit broken. */
tm_status tm_ik_solve(const tm_pose *p, tm_steps *out);

/* Forward kinematics with the default constants: counts to pose.
** Returns TM_ERR_ARG only for a NULL pointer. */
tm_status tm_fk_solve(const tm_steps *s, tm_pose *out);

/* Limit check only (no counts). Same codes as tm_ik_solve. */
tm_status tm_ik_check(const tm_pose *p);

/* The same three with an explicit constant set. */
tm_status tm_ik_solve_with(const tm_consts *k, const tm_pose *p, tm_steps *out);
tm_status tm_fk_solve_with(const tm_consts *k, const tm_steps *s, tm_pose *out);
tm_status tm_ik_check_with(const tm_consts *k, const tm_pose *p);

/* Unrounded counts: raw[i] = C_i * theta_i for motors 1..5 and
** raw[5] = C3 * theta3 + C6 * grip, not yet rounded nor made relative to
** home.  For smooth interpolation (tmsim) and for testing the geometry
** apart from the rounding.  Same limit check and codes as tm_ik_solve. */
tm_status tm_ik_raw_with(const tm_consts *k, const tm_pose *p, double raw[TM_NMOTORS]);

/* Forward kinematics of unrounded absolute counts (inverse of the above). */
tm_status tm_fk_raw_with(const tm_consts *k, const double raw[TM_NMOTORS], tm_pose *out);

/* The default constant set (tm_variant_b). */
const tm_consts *tm_default_consts(void);

/* Human-readable name of a status, e.g. "beyond reach"; never NULL. */
const char *tm_status_str(tm_status s);

/* Longer description naming the limit, e.g. "shoulder outside -35..144 deg". */
const char *tm_status_limit(tm_status s);

/* Relative move from `from` to `to` (to - from, motor by motor): the six
** J values of an @STEP command.  Differences of absolute counts, so a
** sequence of moves never accumulates rounding error. */
void tm_steps_delta(const tm_steps *from, const tm_steps *to, tm_steps *out);

/* The rounding rules of Appendix E: trunc(x + 0.5) for raw counts
** (Pascal Trunc(x+0.5)), half away from zero for the home counts. */
long tm_round_raw(double x);
long tm_round_home(double x);

/* The TeachMover's program memory (@QWRITE / @QDUMP): one step is seven
** 16-bit words, printed signed as in Appendix E.  w[0] = function byte
** 0x01 (move) | (255 - speed) << 8; w[1..3] = low bytes of motors 1..6,
** two per word, odd motor in the low byte; w[4..6] = the high bytes. */
#define TM_STEP_WORDS   7
#define TM_MEM_STEPS    126     /* step slots 0..125 */
#define TM_SPEED_MAX    240     /* @STEP speeds 0..240; higher is faster */
#define TM_SPEED_THESIS 221     /* the speed of every step in Appendix E */

/* Encode counts and speed (0..240) as seven signed words.  Counts are
** taken modulo 2^16 (tm_ik_solve never returns more than 16 bits). */
void tm_step_words(const tm_steps *s, int speed, int w[TM_STEP_WORDS]);

/* Decode seven words; returns 0 if w[0]'s function byte is not 0x01.
** *speed may be NULL. */
int tm_words_step(const int w[TM_STEP_WORDS], tm_steps *s, int *speed);

/* Where the arm's parts are, for drawing it: the joints of the same
** forward kinematics as tm_fk_raw_with, in inches, in the pose's frame
** (x forward, y left, z up from the table). */
typedef struct tm_links {
  double base[3];       /* foot of the base column, on the table */
  double shoulder[3];   /* shoulder axis, on the base axis at height h */
  double elbow[3];      /* elbow axis */
  double wrist[3];      /* wrist axis */
  double tip[3];        /* centre of the fingertips: the pose's x, y, z */
  double finger[2][3];  /* the two fingertips, grip apart across the jaws */
  double grip;          /* gripper opening, inches */
} tm_links;

/* The links of unrounded absolute counts (tm_ik_raw_with's output, or a
** mix of two of them along a motion).  TM_ERR_ARG for a NULL pointer. */
tm_status tm_links_raw_with(const tm_consts *k, const double raw[TM_NMOTORS], tm_links *out);

/* The links of a pose, default constants; the status of tm_ik_check when
** the arm cannot take the pose (*out untouched). */
tm_status tm_links_pose(const tm_pose *p, tm_links *out);

/* Frame i of n (0..n) of the motion from a to b as the arm makes it: the
** motors' counts move together in proportion, so the path is a straight
** line in count space, not in space.  Fails as tm_links_pose when a or b
** cannot be taken; n must be at least 1. */
tm_status tm_links_along(const tm_pose *a, const tm_pose *b, int i, int n, tm_links *out);

#endif
