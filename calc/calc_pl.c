/*
** calc_pl.c: calc.so, the planner's foreign library (SWI-Prolog bindings).
**
** prolog/robot.pl loads this with use_foreign_library(foreign(calc)) and
** wraps it in the robot module's documented interface; these predicates
** are its private plumbing and keep Prolog terms at the edge only:
**
**   calc_check(+p(X,Y,Z,P,R,G), -Verdict)     ok | rejected(Reason)
**   calc_ik(+Point, -Counts)                  list of six, or rejected(Reason)
**   calc_fk(+Counts, -Point)
**   calc_connect(+Port, -Result)              ok | error(Message)
**   calc_disconnect, calc_connected, calc_lost
**   calc_move(+To, +Speed, -Outcome)          ok | rejected(R) | stopped(P, F) | lost(F)
**   calc_close(-Outcome)                      ok | stopped(P, F) | lost(F)
**   calc_read(-Result, -Counts)               p/6 and list, or error(Msg) and []
**   calc_reset(-Result)                       ok | error(Message)
**
** F, the fault, is fault(Kind, Moved, Text): Kind an atom (joint_limit,
** stop_key, garbled, timeout, noise, duplicate, hangup, restart,
** line_error, not_connected), Moved how far the arm got (none, part, all,
** unknown; always unknown in lost/1), Text the message, the fault's
** words first.  One connection per process (the thesis's CALC drove one
** arm).  Points are p/6 of numbers; poses that come back are rounded to
** 0.0001 so that the planner prints 8.0 rather than 7.99999998.
*/
#include <math.h>
#include <string.h>

#include <SWI-Prolog.h>

#include "calc_core.h"

static calc *conn;              /* the one connection, or NULL */

static int get_pose(term_t t, tm_pose *p)
{
  double *f[6] = { &p->x, &p->y, &p->z, &p->pitch, &p->roll, &p->grip };
  term_t a = PL_new_term_ref();
  atom_t name;
  size_t arity;
  if (!PL_get_name_arity(t, &name, &arity) || arity != 6 ||
      strcmp(PL_atom_chars(name), "p") != 0)
    return PL_type_error("p/6 point", t);
  for (int i = 0; i < 6; i++)
    if (!PL_get_arg(i + 1, t, a) || !PL_get_float_ex(a, f[i])) return FALSE;
  return TRUE;
}

static double r4(double x)
{
  double y = round(x * 1e4) / 1e4;
  return y == 0 ? 0.0 : y;                     /* no -0.0 */
}

static int unify_pose(term_t t, const tm_pose *p)
{
  return PL_unify_term(t, PL_FUNCTOR_CHARS, "p", 6,
                       PL_FLOAT, r4(p->x), PL_FLOAT, r4(p->y), PL_FLOAT, r4(p->z),
                       PL_FLOAT, r4(p->pitch), PL_FLOAT, r4(p->roll),
                       PL_FLOAT, r4(p->grip));
}

static int unify_counts(term_t t, const int32_t c[TM_NMOTORS])
{
  term_t l = PL_copy_term_ref(t), h = PL_new_term_ref();
  for (int i = 0; i < TM_NMOTORS; i++)
    if (!PL_unify_list(l, h, l) || !PL_unify_integer(h, c[i])) return FALSE;
  return PL_unify_nil(l);
}

static int unify_tagged(term_t t, const char *tag, const char *msg)
{
  return PL_unify_term(t, PL_FUNCTOR_CHARS, tag, 1, PL_CHARS, msg);
}

/* fault(Kind, Moved, Text) */
static int unify_fault(term_t t, const char *kind, const char *moved, const char *text)
{
  return PL_unify_term(t, PL_FUNCTOR_CHARS, "fault", 3, PL_CHARS, kind, PL_CHARS, moved,
                       PL_CHARS, text);
}

static int unify_outcome(term_t t, const calc_result *r)
{
  term_t f = PL_new_term_ref(), p = PL_new_term_ref();
  switch (r->outcome) {
  case CALC_OK:       return PL_unify_atom_chars(t, "ok");
  case CALC_REJECTED: return unify_tagged(t, "rejected", r->reason);
  case CALC_LOST:
    return unify_fault(f, tm_fault_name(r->fault), "unknown", r->reason) &&
           PL_unify_term(t, PL_FUNCTOR_CHARS, "lost", 1, PL_TERM, f);
  case CALC_STOPPED:
    return unify_pose(p, &r->actual) &&
           unify_fault(f, tm_fault_name(r->fault), tm_moved_name(r->moved), r->reason) &&
           PL_unify_term(t, PL_FUNCTOR_CHARS, "stopped", 2, PL_TERM, p, PL_TERM, f);
  }
  return FALSE;
}

static int not_connected(term_t result)
{
  return unify_tagged(result, "error", "not connected to a TeachMover");
}

/* lost(fault(not_connected, unknown, 'not connected to a TeachMover')) */
static int lost_unconnected(term_t outcome)
{
  term_t f = PL_new_term_ref();
  return unify_fault(f, "not_connected", "unknown", "not connected to a TeachMover") &&
         PL_unify_term(outcome, PL_FUNCTOR_CHARS, "lost", 1, PL_TERM, f);
}

static foreign_t pl_check(term_t point, term_t verdict)
{
  tm_pose p;
  const char *why;
  if (!get_pose(point, &p)) return FALSE;
  why = calc_check(&p);
  return why ? unify_tagged(verdict, "rejected", why) : PL_unify_atom_chars(verdict, "ok");
}

static foreign_t pl_ik(term_t point, term_t counts)
{
  tm_pose p;
  int32_t c[TM_NMOTORS];
  const char *why;
  if (!get_pose(point, &p)) return FALSE;
  if (calc_ik(&p, c, &why) < 0) return unify_tagged(counts, "rejected", why);
  return unify_counts(counts, c);
}

static foreign_t pl_fk(term_t counts, term_t point)
{
  int32_t c[TM_NMOTORS];
  tm_pose p;
  term_t l = PL_copy_term_ref(counts), h = PL_new_term_ref();
  for (int i = 0; i < TM_NMOTORS; i++) {
    int v;
    if (!PL_get_list_ex(l, h, l) || !PL_get_integer_ex(h, &v)) return FALSE;
    if (v < INT16_MIN || v > INT16_MAX) return PL_domain_error("16-bit motor count", h);
    c[i] = v;
  }
  if (!PL_get_nil_ex(l)) return FALSE;
  calc_fk(c, &p);
  return unify_pose(point, &p);
}

static foreign_t pl_connect(term_t port, term_t result)
{
  char *name, err[TM_LINK_ERRLEN];
  if (!PL_get_chars(port, &name, CVT_ATOM | CVT_STRING | CVT_EXCEPTION | REP_UTF8))
    return FALSE;
  calc_disconnect(conn);
  conn = calc_connect(name, err, sizeof err);
  return conn ? PL_unify_atom_chars(result, "ok") : unify_tagged(result, "error", err);
}

static foreign_t pl_disconnect(void)
{
  calc_disconnect(conn);
  conn = NULL;
  return TRUE;
}

static foreign_t pl_connected(void)
{
  return conn != NULL;
}

static foreign_t pl_lost(void)
{
  return conn != NULL && calc_is_lost(conn);
}

static foreign_t pl_move(term_t to, term_t speed, term_t outcome)
{
  tm_pose p;
  int s;
  calc_result r;
  if (!get_pose(to, &p) || !PL_get_integer_ex(speed, &s)) return FALSE;
  if (conn == NULL) {
    /* still range-check first: a rejected point is rejected offline too */
    const char *why = calc_check(&p);
    return why ? unify_tagged(outcome, "rejected", why) : lost_unconnected(outcome);
  }
  calc_move(conn, &p, s, &r);
  return unify_outcome(outcome, &r);
}

static foreign_t pl_close(term_t outcome)
{
  calc_result r;
  if (conn == NULL) return lost_unconnected(outcome);
  calc_close_grip(conn, &r);
  return unify_outcome(outcome, &r);
}

static foreign_t pl_read(term_t result, term_t counts)
{
  calc_result r;
  if (conn == NULL) return not_connected(result) && PL_unify_nil(counts);
  if (calc_read(conn, &r) < 0)
    return unify_tagged(result, "error", r.reason) && PL_unify_nil(counts);
  return unify_pose(result, &r.actual) && unify_counts(counts, r.reg);
}

static foreign_t pl_reset(term_t result)
{
  calc_result r;
  if (conn == NULL) return not_connected(result);
  if (calc_reset(conn, &r) < 0) return unify_tagged(result, "error", r.reason);
  return PL_unify_atom_chars(result, "ok");
}

/* [X,Y,Z] of a link point, 4 decimals */
static int put_point(term_t t, const double v[3])
{
  term_t l = PL_copy_term_ref(t), h = PL_new_term_ref();
  for (int i = 0; i < 3; i++)
    if (!PL_unify_list(l, h, l) || !PL_unify_float(h, r4(v[i]))) return FALSE;
  return PL_unify_nil(l);
}

/* links(Base, Shoulder, Elbow, Wrist, Tip, Finger1, Finger2, Grip) */
static int unify_links(term_t t, const tm_links *k)
{
  const double *pt[7] = { k->base, k->shoulder, k->elbow, k->wrist, k->tip,
                          k->finger[0], k->finger[1] };
  term_t a = PL_new_term_refs(8);
  for (int i = 0; i < 7; i++)
    if (!put_point(a + i, pt[i])) return FALSE;
  if (!PL_put_float(a + 7, r4(k->grip))) return FALSE;
  functor_t f = PL_new_functor(PL_new_atom("links"), 8);
  term_t l = PL_new_term_ref();
  return PL_cons_functor_v(l, f, a) && PL_unify(t, l);
}

/* calc_path(+From, +To, +N, -Frames): the N+1 poses of the arm's links
** along the motion From -> To (tm_links_along), or rejected(Why) when the
** arm cannot take one of the two points. */
static foreign_t pl_path(term_t from, term_t to, term_t nt, term_t frames)
{
  tm_pose a, b;
  tm_links k;
  tm_status st;
  int n;
  if (!get_pose(from, &a) || !get_pose(to, &b) || !PL_get_integer_ex(nt, &n)) return FALSE;
  if (n < 1 || n > 10000) return PL_domain_error("frame count 1..10000", nt);
  term_t l = PL_copy_term_ref(frames), h = PL_new_term_ref();
  for (int i = 0; i <= n; i++) {
    if ((st = tm_links_along(&a, &b, i, n, &k)) != TM_OK)
      return unify_tagged(frames, "rejected", tm_status_limit(st));
    if (!PL_unify_list(l, h, l) || !unify_links(h, &k)) return FALSE;
  }
  return PL_unify_nil(l);
}

/* calc_links(+Point, -Links): the arm's links at Point, or rejected(Why). */
static foreign_t pl_links(term_t point, term_t links)
{
  tm_pose p;
  tm_links k;
  tm_status st;
  if (!get_pose(point, &p)) return FALSE;
  if ((st = tm_links_pose(&p, &k)) != TM_OK)
    return unify_tagged(links, "rejected", tm_status_limit(st));
  return unify_links(links, &k);
}

install_t install_calc(void);
install_t install_calc(void)
{
  PL_register_foreign("calc_check", 2, pl_check, 0);
  PL_register_foreign("calc_ik", 2, pl_ik, 0);
  PL_register_foreign("calc_fk", 2, pl_fk, 0);
  PL_register_foreign("calc_links", 2, pl_links, 0);
  PL_register_foreign("calc_path", 4, pl_path, 0);
  PL_register_foreign("calc_connect", 2, pl_connect, 0);
  PL_register_foreign("calc_disconnect", 0, pl_disconnect, 0);
  PL_register_foreign("calc_connected", 0, pl_connected, 0);
  PL_register_foreign("calc_lost", 0, pl_lost, 0);
  PL_register_foreign("calc_move", 3, pl_move, 0);
  PL_register_foreign("calc_close", 1, pl_close, 0);
  PL_register_foreign("calc_read", 2, pl_read, 0);
  PL_register_foreign("calc_reset", 1, pl_reset, 0);
}
