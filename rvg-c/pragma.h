/*
** pragma.h -- Pragma: Denote and Interpret, from CPSR to planner goals.
*/
#ifndef rvg_pragma_h
#define rvg_pragma_h

#include "parse.h"
#include "world.h"

#define RVG_FRAME_WORDS 16           /* words kept per CPSR frame */
#define RVG_CLAUSE_FRAMES 48         /* frames kept per clause */

typedef struct rvg_wref {
  const char *tok;                   /* the token as typed (lower-cased) */
  const char *stem;                  /* its stem (token if no morphology) */
  const char *suffix;                /* inflection stripped, or "" */
  const rvg_entry *e;                /* lexicon entry that lexed it */
  const char *prod;                  /* production that lexed it */
} rvg_wref;

typedef struct rvg_frame {
  const char *role;                  /* act, np, pp, q, loc, num ... */
  rvg_wref w[RVG_FRAME_WORDS];       /* its words in order */
  int n;                             /* how many */
} rvg_frame;

typedef struct rvg_clause {
  rvg_frame f[RVG_CLAUSE_FRAMES];    /* frames in order */
  int n;                             /* how many */
} rvg_clause;

/* Split an accepted parse's CPSR into clauses (at "and"/"then" frames);
** returns the number of clauses written to out (at most max). */
int rvg_pragma_clauses(const rvg_parser *p, const rvg_sentence *s,
                       rvg_clause *out, int max);

enum rvg_outcome {
  RVG_P_GOALS,                       /* run goals[] in the planner */
  RVG_P_ANSWER,                      /* print text */
  RVG_P_ASK_WHICH,                   /* ask which of choices[] is meant */
  RVG_P_ASK_CREATE,                  /* ask whether to create choices[0] */
  RVG_P_ERROR,                       /* cannot do it: print text */
  RVG_P_QUIT                         /* leave the shell */
};

#define RVG_MAXGOALS 8

typedef struct rvg_interp {
  int kind;                          /* enum rvg_outcome */
  char goal[RVG_MAXGOALS][256];      /* planner goals, in order */
  int ngoal;                         /* how many */
  char text[1024];                   /* answer, message or question */
  char choice[16][32];               /* candidate names for a question */
  int nchoice;                       /* how many */
  char focus[32];                    /* the object "it" will mean next */
} rvg_interp;

typedef struct rvg_pragma {
  char it[32];                       /* last object mentioned */
  char chosen[32];                   /* the user's pick after ASK_WHICH */
  const char *port;                  /* robot port for "connect" */
} rvg_pragma;

/* Denote and Interpret one clause against world w. */
void rvg_pragma_interpret(rvg_pragma *d, const rvg_clause *c,
                          const rvg_world *w, rvg_interp *out);
/* After the goals of out succeeded: remember its focus as "it". */
void rvg_pragma_done(rvg_pragma *d, const rvg_interp *out);

#endif
