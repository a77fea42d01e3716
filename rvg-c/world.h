/*
** world.h -- a read-only view of the planner's world model.
*/
#ifndef rvg_world_h
#define rvg_world_h

#define RVG_WORLD_MAXOBJ 64          /* objects in one snapshot */
#define RVG_WORLD_MAXATTR 8          /* attributes per object */

typedef struct rvg_object {
  char name[32];                     /* planner label: part1 */
  double pos[3];                     /* centre of the bottom face, inches */
  double ori[3];                     /* pitch, roll, grip width */
  double dim[3];                     /* length, width, height */
  char key[RVG_WORLD_MAXATTR][16];   /* attribute names: colour ... */
  char val[RVG_WORLD_MAXATTR][32];   /* their values: red ... */
  int nattr;                         /* how many */
} rvg_object;

typedef struct rvg_world {
  rvg_object obj[RVG_WORLD_MAXOBJ];  /* objects in planner order */
  int n;                             /* how many */
  double arm[3];                     /* arm position */
  double armori[3];                  /* pitch, roll, grip */
  char holding[32];                  /* held object or "nothing" */
} rvg_world;

/* Read the snapshot text rvg_bridge:snapshot/1 writes:
**   obj NAME X Y Z P R G L W H key=value ...
**   arm X Y Z P R G
**   holding NAME
** Returns 0, or -1 on a malformed line (the rest is still read). */
int rvg_world_read(rvg_world *w, const char *text);
/* The object called name, or NULL. */
const rvg_object *rvg_world_find(const rvg_world *w, const char *name);
/* An attribute's value or NULL. */
const char *rvg_world_attr(const rvg_object *o, const char *key);
/* Does a rest directly on top of b? */
int rvg_world_on(const rvg_object *a, const rvg_object *b);
/* Does o stand on the table? */
int rvg_world_on_table(const rvg_object *o);
/* Is o at position p (x, y and z)? */
int rvg_world_at(const rvg_object *o, const double p[3]);
/* Format a coordinate like the planner: [5,-5,0], [3.75,4.25,0]. */
void rvg_world_fmt_pos(const double p[3], char *buf, int size);

#endif
