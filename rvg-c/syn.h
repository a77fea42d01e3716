/*
** syn.h -- RVG grammars: the .syn loader and the production table.
*/
#ifndef rvg_syn_h
#define rvg_syn_h

#include <stddef.h>
#include <stdio.h>
#include "vec.h"

enum rvg_act_kind {
  RVG_ACT_LEX,                       /* consume the current word */
  RVG_ACT_SAVE,                      /* save state in a boundary register */
  RVG_ACT_STOREREL,                  /* copy state to short-term memory */
  RVG_ACT_RESTOREREL,                /* restore state from it */
  RVG_ACT_OPEN                       /* extension: open a CPSR frame */
};

typedef struct rvg_action {
  enum rvg_act_kind kind;            /* what to do */
  int arg;                           /* register (SAVE) or role (OPEN) */
} rvg_action;

typedef struct rvg_prod {
  char *name;                        /* production name */
  rvg_word *cond;                    /* condition vector (defaultcond-based) */
  rvg_word *change;                  /* change vector (unmentioned = ?) */
  rvg_action *act;                   /* actions in source order */
  int nact;                          /* how many */
  int lexes;                         /* a lex runs (it ends the list) */
  int line;                          /* source line, for the editor */
  char *lead;                        /* comment lines before it, or NULL */
} rvg_prod;

typedef struct rvg_grammar {
  int nfeat;                         /* number of features */
  int nw;                            /* words per HI/LO half */
  char **feat;                       /* feature names in bit order */
  rvg_word *defcond;                 /* defaultcond (all ? if absent) */
  int has_defcond;                   /* defaultcond was given */
  int nbound;                        /* boundary registers */
  char **bound;                      /* their names */
  int nrole;                         /* CPSR frame roles (extension) */
  char **role;                       /* their names */
  rvg_prod *prod;                    /* productions in file order */
  int nprod;                         /* how many */
  int initfinal;                     /* index of the initfinal production */
  rvg_word *init;                    /* initial state: initfinal's change on ? */
  char *lead[5];                     /* comments before ordering_features,
                                        defaultcond, boundaries, productions,
                                        initfinal (each NULL if none) */
  char *tail;                        /* comments after the last line */
  int *pslot;                        /* production names hashed: the first
                                        index with a name + 1 per slot, 0
                                        free (open addressing), or NULL */
  int pslots;                        /* its size (a power of two) */
  int pcount;                        /* nprod when it was built (else the
                                        table is stale: names are scanned) */
} rvg_grammar;

/* Where loader warnings go (NULL = stderr) and a switch to mute them. */
extern FILE *rvg_syn_warnings;
extern int rvg_syn_quiet;

/* Load a grammar from text; NULL with "file:line:col: message" in err. */
rvg_grammar *rvg_syn_parse(const char *file, const char *src, size_t len,
                           char *err, size_t errsize);
/* Load a grammar file. */
rvg_grammar *rvg_syn_load(const char *path, char *err, size_t errsize);
void rvg_syn_free(rvg_grammar *g);
/* Index of the first production called name, or -1. */
int rvg_syn_find(const rvg_grammar *g, const char *name);
/* Index of a feature, or -1. */
int rvg_syn_feature(const rvg_grammar *g, const char *name);
/* Write the grammar back in .syn format (used by the editor). */
int rvg_syn_write(const rvg_grammar *g, const char *path, char *err, size_t errsize);
/* The same text to an open stream. */
void rvg_syn_print(const rvg_grammar *g, FILE *f);
/* Recompute init, lexes and the name table after the editor changed
** productions. */
void rvg_syn_refresh(rvg_grammar *g);
/* A fresh vector of the grammar's width (all ?), or NULL. */
rvg_word *rvg_syn_newvec(const rvg_grammar *g);

#endif
