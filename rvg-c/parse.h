/*
** parse.h -- the RVG parser: CSSR, CPSR, two strategies.
*/
#ifndef rvg_parse_h
#define rvg_parse_h

#include <stdio.h>
#include "lex.h"

/* A tokenized sentence with its lexicon lookups. */
typedef struct rvg_sentence {
  int n;                             /* number of tokens */
  char **word;                       /* tokens, lower-cased */
  int *len;                          /* each token's length */
  rvg_lookup *lk;                    /* lookup of each token */
  char *buf;                         /* storage for the words */
  size_t bufcap;                     /* buf's size */
  int wcap;                          /* word's size */
  int lkcap;                         /* lk's size */
} rvg_sentence;

/* Split a line the reference's way (lower-case, a space before the first
** '.' and the first '?', split on blanks), or, for extended lexicons, the
** robot way (punctuation split off, coordinates and multiword spellings
** joined, a final '.' supplied).  Returns 0, or -1 when out of memory. */
int rvg_sentence_split(rvg_sentence *s, const rvg_lexicon *x, const char *line);
/* The same into s's own memory, kept from its last split (s zeroed, or
** split before): a filter that splits line after line allocates only
** when a line is longer than any before.  rvg_sentence_free still frees. */
int rvg_sentence_resplit(rvg_sentence *s, const rvg_lexicon *x, const char *line);
void rvg_sentence_free(rvg_sentence *s);

/* A growing byte buffer: result lines are appended to it, of any length. */
typedef struct rvg_buf {
  char *b;                           /* the bytes (not NUL-terminated) */
  size_t n;                          /* how many */
  size_t cap;                        /* b's size */
} rvg_buf;

/* Room for more bytes after out->n; a pointer to them, or NULL when out
** of memory. */
char *rvg_buf_room(rvg_buf *out, size_t more);

enum rvg_ev_kind {
  RVG_EV_START,                      /* the empty trace */
  RVG_EV_FIRE,                       /* a production fired (maybe lexing) */
  RVG_EV_STORE,                      /* storeRel ran */
  RVG_EV_RESTORE,                    /* restoreRel ran */
  RVG_EV_OPEN                        /* a CPSR frame was opened */
};

/* One step of a parse path.  Paths share their prefixes, so a CSSR copy
** in the queue or a boundary register costs one pointer for its trace
** and CPSR. */
typedef struct rvg_event {
  const struct rvg_event *prev;      /* the step before, or NULL */
  int kind;                          /* enum rvg_ev_kind */
  int prod;                          /* production (FIRE) or role (OPEN) */
  int word;                          /* token lexed (FIRE), or -1 */
  int entry;                         /* lexicon entry used, or -1 */
  size_t tlen;                       /* trace length up to here */
  const rvg_word *fsem;              /* current frame's semantics or NULL */
} rvg_event;

enum rvg_status {
  RVG_OK,                            /* parse succeeds */
  RVG_FAIL,                          /* Parse fails at */
  RVG_UNKNOWN,                       /* WORD is not in lexicon */
  RVG_ENDFAIL,                       /* end reached, final state unmatched */
  RVG_NOMEM                          /* out of memory */
};

enum rvg_strategy {
  RVG_BACKTRACK,                     /* the reference's boundary registers */
  RVG_QUEUE                          /* the thesis's queue of CSSR copies */
};

typedef struct rvg_arena rvg_arena;

typedef struct rvg_parser {
  const rvg_grammar *g;              /* grammar */
  const rvg_lexicon *x;              /* lexicon */
  int strategy;                      /* enum rvg_strategy */
  long budget;                       /* most production tests per sentence */
  FILE *trace;                       /* --trace output, or NULL */
  rvg_arena *arena;                  /* per-sentence memory */
  rvg_arena *scratch[2];             /* queue: per-word memory (CSSR copies,
                                        queues), words in turn: a long
                                        sentence reuses it, word by word */
  size_t scratch_used;               /* bytes it handed out this sentence */
  int *plen;                         /* each production's name length */
  unsigned char *psem;               /* each production's semantic test:
                                        1 if it lexes with no open before */
  int *same;                         /* queue: for each entry's production i,
                                        the last j < i that is the same one,
                                        or -1 (entries' lists end to end) */
  int *sameat;                       /* where each entry's part of same starts */
  rvg_word *econd;                   /* each entry's productions' conditions,
                                        laid out as same (2 nw words each):
                                        the scan reads them in a row */
  int *resume;                       /* backtracking: registers to resume */
  int capres;                        /* resume's size */
  int lw;                            /* backtracking: words of a mask of the
                                        productions left (the longest entry) */
  rvg_word *bstore;                  /* backtracking: the live state's and each
                                        register's CSSR and mask, kept */
  /* results of the last rvg_parse_run */
  int status;                        /* enum rvg_status */
  const rvg_event *path;             /* accepted path (RVG_OK) */
  const rvg_event *furthest;         /* longest trace reached */
  int unknown;                       /* token not in lexicon */
  long steps;                        /* production tests made */
  size_t mem;                        /* bytes of parse memory used */
  int exhausted;                     /* budget ran out */
} rvg_parser;

int rvg_parse_init(rvg_parser *p, const rvg_grammar *g, const rvg_lexicon *x,
                   int strategy);
void rvg_parse_free(rvg_parser *p);
/* Parse one sentence; returns p->status. */
int rvg_parse_run(rvg_parser *p, const rvg_sentence *s);
/* The result line the reference prints (its trace with no trailing
** space, no newline), appended to out whole, however long; 0, or -1 when
** out of memory (out unchanged). */
int rvg_parse_append(const rvg_parser *p, const rvg_sentence *s, rvg_buf *out);
/* The same line written to f. */
void rvg_parse_write(const rvg_parser *p, const rvg_sentence *s, FILE *f);
/* The same line into buf (cut to size - 1 bytes); returns its whole
** length, so that a caller can tell a cut line (>= size) from a whole one. */
size_t rvg_parse_result(const rvg_parser *p, const rvg_sentence *s, char *buf,
                        size_t size);
/* Steps of a path in order; returns the count (caller frees *out). */
int rvg_parse_steps(const rvg_event *ev, const rvg_event ***out);

#endif
