/*
** lex.h -- RVG lexicons: the .lex loader, lookup and morphology.
*/
#ifndef rvg_lex_h
#define rvg_lex_h

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "syn.h"

enum rvg_class {                     /* token classes (extension) */
  RVG_CLASS_NONE,                    /* an ordinary spelled entry */
  RVG_CLASS_NUMBER,                  /* any number: 90, -5, 3.75 */
  RVG_CLASS_COORD,                   /* [8,0,0], (8, 0, 0), 8 0 0 */
  RVG_CLASS_NAME,                    /* an unknown name with a digit: part4 */
  RVG_CLASS_FILE,                    /* a file name: cell.svg, /tmp/x.svg */
  RVG_CLASS_NEW,                     /* a word no entry spells: tower, superblock */
  RVG_NCLASS                         /* (how many classes) */
};

enum {                               /* morphology flags (extension) */
  RVG_MORPH_NOUN = 1,                /* accepts plural -s/-es/-ies */
  RVG_MORPH_VERB = 2                 /* accepts -s, -ed, -ing */
};

typedef struct rvg_attr {
  char *key;                         /* attribute name: colour, task ... */
  char *val;                         /* its value: red, stack ... */
} rvg_attr;

typedef struct rvg_entry {
  char *spelling;                    /* lower-cased spelling ('_' = space) */
  int cls;                           /* enum rvg_class */
  int *prod;                         /* production indices, in order */
  int nprod;                         /* how many */
  rvg_word *sem;                     /* semantic vector, or NULL */
  rvg_attr *attr;                    /* attributes for Pragma */
  int nattr;                         /* how many */
  int morph;                         /* RVG_MORPH_* flags */
  int line;                          /* source line, for the editor */
  int next;                          /* next entry, same spelling, or -1 */
  char *lead;                        /* comment lines before it, or NULL */
} rvg_entry;

/* One slot of the word table: a key is a spelling, or the first word of
** a multiword spelling ("on" of "on_top_of"), or both; one probe answers
** both questions the tokenizer asks of a token. */
typedef struct rvg_wslot {
  const char *key;                   /* the key (len bytes in the lexicon's
                                        keys, no NUL), or NULL: a free slot */
  unsigned len;                      /* its length */
  unsigned hash;                     /* its hash */
  int first;                         /* the first entry spelled key, or -1 */
  int mwords;                        /* most words of a multiword spelling
                                        starting with key (0: none) */
  int list[3];                       /* where key's lookups start in the
                                        lexicon's lists: every entry spelled
                                        key, those with any morphology, those
                                        with verb morphology (RVG_LIST_*) */
  unsigned char nlist[3];            /* their lengths (at most 16) */
  uint64_t follow;                   /* a first word: one bit (of the hash)
                                        for each token that may follow it in
                                        a join making a multiword spelling */
} rvg_wslot;

enum { RVG_LIST_ALL, RVG_LIST_MORPH, RVG_LIST_VERB };  /* rvg_wslot.list */

typedef struct rvg_lexicon {
  const rvg_grammar *g;              /* grammar the indices refer to */
  rvg_entry *e;                      /* entries in file order */
  int n;                             /* how many */
  int nsem;                          /* semantic features (extension) */
  int snw;                           /* words per half of a sem vector */
  char **sem;                        /* their names */
  int nmacro;                        /* macros (kept for the editor) */
  char **macro;                      /* their names */
  int **mbody;                       /* their production lists */
  int *mlen;                         /* their lengths */
  struct rvg_wslot *word;            /* the word table (open addressing) */
  unsigned *wtag;                    /* each slot's hash | 1 (0: free), apart:
                                        a probe reads these first */
  char *keys;                        /* the slots' keys, end to end */
  int *lists;                        /* the slots' entry lists, end to end:
                                        a lookup points into them */
  int wsize;                         /* its slots (power of two) */
  int clsent[RVG_NCLASS][16];        /* the entries of each token class */
  int ncls[RVG_NCLASS];              /* how many (file order, at most 16) */
  int extended;                      /* uses any extension: robot tokenizer */
  int maxwords;                      /* longest multiword spelling */
  int umorph;                        /* an entry with morphology has a '_' in
                                        its spelling (else a join's lookup
                                        is of its exact spelling only) */
  char *head;                        /* comments before the first line */
  char *mlead;                       /* comments before macros_cat */
  char *elead;                       /* comments before entries */
  char *tail;                        /* after the last entry */
} rvg_lexicon;

/* Load a lexicon for grammar g; NULL with file:line:col message. */
rvg_lexicon *rvg_lex_parse(const rvg_grammar *g, const char *file,
                           const char *src, size_t len, char *err,
                           size_t errsize);
rvg_lexicon *rvg_lex_load(const rvg_grammar *g, const char *path,
                          char *err, size_t errsize);
void rvg_lex_free(rvg_lexicon *x);
/* Rebuild the lookup table after the editor changed entries. */
int rvg_lex_rehash(rvg_lexicon *x);

/* The result of looking a word up: 32 bytes, all by reference (a long
** sentence's lookups stay in the cache). */
typedef struct rvg_lookup {
  const int *idx;                    /* matching entries, in file order (the
                                        lexicon's own list) */
  int n;                             /* how many (at most 16) */
  const char *stem;                  /* stem found: the word looked up if
                                        exact, else an entry's spelling (a
                                        quoted name: see rvg_lex_lookup_slot) */
  const char *suffix;                /* inflection stripped: "", "s", "ing".. */
} rvg_lookup;

/* Look up a word (lower-case); classes are tried after spellings and
** morphology.  Returns the number of entries found.  The lookup refers to
** word (its stem when exact) and to the lexicon. */
int rvg_lex_lookup(const rvg_lexicon *x, const char *word, rvg_lookup *out);
/* The same for a word of n bytes, without the token classes: only the
** entries that spell it, exactly or as a stem with an inflection.  (A
** multiword join asks only this: a class never makes one.) */
int rvg_lex_lookup_spelled(const rvg_lexicon *x, const char *word, size_t n,
                           rvg_lookup *out);
/* The most words a multiword spelling starting with `word` has (0: no
** multiword spelling starts with it), so the tokenizer tries only joins
** that can match. */
int rvg_lex_multi_words(const rvg_lexicon *x, const char *word);
/* Might a token `next` (n bytes) follow the word of slot in a multiword
** spelling?  0 when none can (a filter: 1 may still join nothing). */
int rvg_lex_may_join(const rvg_lexicon *x, int slot, const char *next, size_t n);
/* Both at once for a word of n bytes, with one probe: its word-table
** slot (-1: neither a spelling nor a multiword's first word), for
** rvg_lex_lookup_slot. */
int rvg_lex_probe(const rvg_lexicon *x, const char *word, size_t n);
/* rvg_lex_lookup of a word of n bytes that rvg_lex_probe gave slot.  A
** quoted name's stem is its inside, written to inside (room for n - 1
** bytes) when it is not NULL, else the word itself; *used says how many
** bytes of inside it took (0 or n - 1). */
int rvg_lex_lookup_slot(const rvg_lexicon *x, const char *word, size_t n,
                        int slot, rvg_lookup *out, char *inside, size_t *used);
/* Up to max known spellings closest to an unknown word (edit distance at
** most 2, nearest first; multiword spellings with spaces), into out;
** returns how many. */
int rvg_lex_suggest(const rvg_lexicon *x, const char *word, char out[][64], int max);
/* The value of attribute key on entry e, or NULL. */
const char *rvg_lex_attr(const rvg_entry *e, const char *key);
/* Write the lexicon back in .lex format (used by the editor). */
int rvg_lex_write(const rvg_lexicon *x, const char *path, char *err, size_t errsize);
/* The same text to an open stream. */
void rvg_lex_print(const rvg_lexicon *x, FILE *f);

#endif
