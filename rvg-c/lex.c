/*
** lex.c -- RVG lexicons: the .lex loader, lookup and morphology.
**
** A lexicon maps each spelling to an ordered list of productions: the
** word's own lexical production and the non-lexical ones allowed to fire
** before it.  The loader reads the reference format (glennblank/rvg
** lexasm.py: optional macros_cat with #MACRO lists, then entries
** "e SPELLING cat ITEM ..."), lower-cases spellings and expands macros in
** place.  Repeated spellings are lexically ambiguous and kept in file
** order.  The robot domain adds, all optional and documented in
** docs/rvg-format.md: semantic_features and a `sem VECTOR` per entry
** (the semantic ternary vector the thesis puts on lexical entries),
** `attr KEY VALUE` pairs that Pragma reads, `morph noun|verb` so the
** lexicon lists stems, and `class number|coord|name` entries for token
** classes no finite list can spell.  Lookup is a hash probe, then
** suffix stripping, then classes.
*/
#include <ctype.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "scan.h"
#include "file.h"
#include "lex.h"

typedef struct loader {
  rvg_scan s;                        /* the token stream */
  rvg_lexicon *x;                    /* the lexicon being built */
} loader;

static char *dupstr(const char *t)
{
  size_t n = strlen(t) + 1;
  char *p = malloc(n);
  if (p) memcpy(p, t, n);
  return p;
}

static void lower(char *t)
{
  for (; *t; t++) *t = (char)tolower((unsigned char)*t);
}

/* The length of a multiword spelling's first word ("on" of "on_top_of"). */
static size_t first_word_len(const char *s)
{
  const char *u = strchr(s + 1, '_');
  return u ? (size_t)(u - s) : strlen(s);
}

/* Loads of 8, 4 or 1 bytes at t, in bounds. */
static inline uint64_t load8(const char *t) { uint64_t v; memcpy(&v, t, 8); return v; }
static inline uint64_t load4(const char *t) { uint32_t v; memcpy(&v, t, 4); return v; }

/* The bytes of a key of n > 0 bytes as two words that, with n, tell it
** from any other key: for 8 or more bytes the first and the last eight
** (and a running fold of the middle in *mid), for 4 to 7 the first and
** last four, for 1 to 3 its first, middle and last byte.  The loads may
** overlap; they never leave the key, and need no byte loop (whose exit
** branch a probe mispredicted at every word). */
static inline void key_words(const char *t, size_t n, uint64_t *a, uint64_t *b)
{
  if (n >= 8) { *a = load8(t); *b = load8(t + n - 8); }
  else if (n >= 4) { *a = load4(t); *b = load4(t + n - 4); }
  else { *a = (uint64_t)(unsigned char)t[0] << 16 | (uint64_t)(unsigned char)t[n / 2] << 8 | (unsigned char)t[n - 1]; *b = 0; }
}

static inline unsigned hash_n(const char *t, size_t n)
{
  uint64_t a = 0, b = 0, h = 0x9e3779b97f4a7c15ull ^ n;
  if (n) key_words(t, n, &a, &b);
  for (size_t i = 8; i + 8 < n; i += 8) {   /* the middle of a long key */
    h = (h ^ load8(t + i)) * 0xff51afd7ed558ccdull;
    h ^= h >> 32;
  }
  h = (h ^ a) * 0xc4ceb9fe1a85ec53ull;
  h = (h ^ b ^ (h >> 29)) * 0xbf58476d1ce4e5b9ull;
  return (unsigned)(h ^ (h >> 32));
}

/* Do a and b (n bytes each) hold the same bytes? */
static inline int same_bytes(const char *a, const char *b, size_t n)
{
  if (n == 0) return 1;
  uint64_t a1, a2, b1, b2;
  key_words(a, n, &a1, &a2);
  key_words(b, n, &b1, &b2);
  if (a1 != b1 || a2 != b2) return 0;
  return n <= 16 || memcmp(a + 8, b + 8, n - 16) == 0;
}

/* The slot of key w (n bytes, hash h): holding it, or the free one
** where it would go. */
static inline int slot_of(const rvg_lexicon *x, const char *w, size_t n, unsigned h)
{
  unsigned mask = (unsigned)x->wsize - 1, k = h & mask, tag = h | 1u;
  const rvg_wslot *t = x->word;
  const unsigned *tags = x->wtag;    /* 4 bytes a slot: a miss stays in them */
  while (tags[k] && !(tags[k] == tag && t[k].hash == h && t[k].len == n && same_bytes(t[k].key, w, n)))
    k = (k + 1) & mask;
  return (int)k;
}

/* The slot of key w, made if it is not there. */
static rvg_wslot *slot_add(rvg_lexicon *x, const char *w, size_t n)
{
  unsigned h = hash_n(w, n);
  rvg_wslot *t = &x->word[slot_of(x, w, n, h)];
  if (!t->key) {
    t->key = w; t->len = (unsigned)n; t->hash = h; t->first = -1; t->mwords = 0;
    x->wtag[t - x->word] = h | 1u;
  }
  return t;
}

int rvg_lex_probe(const rvg_lexicon *x, const char *word, size_t n)
{
  if (!x->word) return -1;
  int k = slot_of(x, word, n, hash_n(word, n));
  return x->wtag[k] ? k : -1;
}

int rvg_lex_may_join(const rvg_lexicon *x, int slot, const char *next, size_t n)
{
  if (x->umorph || slot < 0) return 1;    /* an inflected join: not filtered */
  return n > 0 && (x->word[slot].follow >> (hash_n(next, n) >> 26 & 63) & 1);
}

int rvg_lex_multi_words(const rvg_lexicon *x, const char *word)
{
  int k = word[0] ? rvg_lex_probe(x, word, strlen(word)) : -1;
  return k >= 0 ? x->word[k].mwords : 0;
}

int rvg_lex_rehash(rvg_lexicon *x)
{
  int keys = 0, size = 64;            /* at most a spelling and a first word each */
  for (int i = 0; i < x->n; i++)
    if (x->e[i].cls == RVG_CLASS_NONE) keys += 1 + (strchr(x->e[i].spelling + 1, '_') != NULL);
  while (size < 2 * keys + 1) size *= 2;
  rvg_wslot *t = calloc((size_t)size, sizeof *t);
  unsigned *tags = calloc((size_t)size, sizeof *tags);
  if (!t || !tags) { free(t); free(tags); return -1; }
  free(x->word);
  free(x->wtag);
  x->word = t;
  x->wtag = tags;
  x->wsize = size;
  x->maxwords = 1;
  x->umorph = 0;
  memset(x->ncls, 0, sizeof x->ncls);
  for (int i = 0; i < x->n; i++) {
    rvg_entry *e = &x->e[i];
    e->next = -1;
    if (e->cls != RVG_CLASS_NONE) {      /* a class: looked up by its list */
      if (e->cls > 0 && e->cls < RVG_NCLASS && x->ncls[e->cls] < 16)
        x->clsent[e->cls][x->ncls[e->cls]++] = i;
      continue;
    }
    int words = 1;
    for (const char *c = e->spelling; *c; c++) if (*c == '_' && c != e->spelling && c[1]) words++;
    if (e->morph && strchr(e->spelling, '_')) x->umorph = 1;
    if (words > x->maxwords) x->maxwords = words;
    if (words > 1) {
      size_t fl = first_word_len(e->spelling);
      rvg_wslot *f = slot_add(x, e->spelling, fl);
      if (f->mwords < words) f->mwords = words;
      /* the tokens that may follow the first in a join making it: the
      ** rest of the spelling up to any '_', or all of it */
      const char *rest = e->spelling + fl + 1;
      for (const char *c = rest + 1; ; c++)
        if (*c == '_' || !*c) {
          f->follow |= (uint64_t)1 << (hash_n(rest, (size_t)(c - rest)) >> 26 & 63);
          if (!*c) break;
        }
    }
    rvg_wslot *w = slot_add(x, e->spelling, strlen(e->spelling));
    if (w->first < 0) w->first = i;
    else {                            /* append to the same-spelling chain */
      int j = w->first;
      while (x->e[j].next >= 0) j = x->e[j].next;
      x->e[j].next = i;
    }
  }
  /* the keys copied end to end (a few kilobytes: a probe's compare
  ** reads them, not spellings spread over the heap) */
  size_t keybytes = 1;
  for (int k = 0; k < size; k++) if (t[k].key) keybytes += t[k].len;
  char *pool = malloc(keybytes);
  if (!pool) return -1;
  free(x->keys);
  x->keys = pool;
  for (int k = 0; k < size; k++)
    if (t[k].key) { memcpy(pool, t[k].key, t[k].len); t[k].key = pool; pool += t[k].len; }
  /* each slot's three lookups, made once: a lookup points at one */
  int *lists = malloc(sizeof(int) * (size_t)(3 * x->n + 1));
  if (!lists) return -1;
  free(x->lists);
  x->lists = lists;
  int at = 0;
  static const int flag[3] = { 0, RVG_MORPH_NOUN | RVG_MORPH_VERB, RVG_MORPH_VERB };
  for (int k = 0; k < size; k++) {
    if (!t[k].key) continue;
    for (int l = 0; l < 3; l++) {
      t[k].list[l] = at;
      t[k].nlist[l] = 0;
      for (int i = t[k].first; i >= 0 && t[k].nlist[l] < 16; i = x->e[i].next)
        if (flag[l] == 0 || (x->e[i].morph & flag[l])) { lists[at++] = i; t[k].nlist[l]++; }
    }
  }
  return 0;
}

static int find_macro(const rvg_lexicon *x, const char *name)
{
  for (int i = 0; i < x->nmacro; i++) if (strcmp(x->macro[i], name) == 0) return i;
  return -1;
}

static int push_int(int **arr, int *n, int v)
{
  int *na = realloc(*arr, sizeof(int) * (size_t)(*n + 1));
  if (!na) return 0;
  *arr = na;
  na[(*n)++] = v;
  return 1;
}

/* Is the current token a keyword of an entry (and no production)? */
static int entry_keyword(loader *L, const char *kw)
{
  return rvg_scan_is(&L->s, kw) && L->s.kind == RVG_TOK_NAME &&
         rvg_syn_find(L->x->g, kw) < 0;
}

/* A semantic VECTOR over semantic_features: +F -F ?F +A..B. */
static int parse_sem(loader *L, rvg_word *v)
{
  rvg_scan *s = &L->s;
  rvg_lexicon *x = L->x;
  while (s->kind == RVG_TOK_PUNCT && (s->text[0] == '+' || s->text[0] == '-' || s->text[0] == '?')) {
    char sign = s->text[0];
    int a = -1, b;
    rvg_scan_next(s);
    for (int i = 0; s->kind == RVG_TOK_NAME && i < x->nsem; i++)
      if (strcmp(x->sem[i], s->text) == 0) a = i;
    if (a < 0) return rvg_scan_error(s, "Expected semantic feature but found %s", rvg_scan_what(s));
    b = a;
    rvg_scan_next(s);
    if (rvg_scan_is(s, ".")) {
      rvg_scan_next(s);
      if (!rvg_scan_is(s, ".")) return rvg_scan_error(s, "Expected '..' but found %s", rvg_scan_what(s));
      rvg_scan_next(s);
      b = -1;
      for (int i = 0; s->kind == RVG_TOK_NAME && i < x->nsem; i++)
        if (strcmp(x->sem[i], s->text) == 0) b = i;
      if (b < a) return rvg_scan_error(s, "Expected semantic feature after %s but found %s", x->sem[a], rvg_scan_what(s));
      rvg_scan_next(s);
    }
    for (int i = a; i <= b; i++) rvg_vec_set(v, x->snw, i, sign);
  }
  return 1;
}

/* Production items (names and #macros) up to the first other token. */
static int parse_items(loader *L, int **list, int *n, int in_macro)
{
  rvg_scan *s = &L->s;
  rvg_lexicon *x = L->x;
  for (;;) {
    if (s->kind == RVG_TOK_PUNCT && s->text[0] == '#') {
      if (in_macro) return 1;          /* next macro */
      rvg_scan_next(s);
      int m = s->kind == RVG_TOK_NAME ? find_macro(x, s->text) : -1;
      if (m < 0) return rvg_scan_error(s, "Expected macro name but found %s", rvg_scan_what(s));
      for (int k = 0; k < x->mlen[m]; k++)
        if (!push_int(list, n, x->mbody[m][k])) return rvg_scan_error(s, "out of memory");
      rvg_scan_next(s);
      continue;
    }
    if (s->kind != RVG_TOK_NAME) return 1;
    if (in_macro && rvg_scan_is(s, "entries")) return 1;
    if (!in_macro && (rvg_scan_is(s, "e") || rvg_scan_is(s, "class") ||
                      entry_keyword(L, "sem") || entry_keyword(L, "attr") ||
                      entry_keyword(L, "morph")))
      return 1;
    int p = rvg_syn_find(x->g, s->text);
    if (p < 0) return rvg_scan_error(s, "Expected production name but found %s", rvg_scan_what(s));
    if (!push_int(list, n, p)) return rvg_scan_error(s, "out of memory");
    rvg_scan_next(s);
  }
}

static int parse_entry(loader *L)
{
  rvg_scan *s = &L->s;
  rvg_lexicon *x = L->x;
  int is_class = rvg_scan_is(s, "class");
  rvg_entry *ne = realloc(x->e, sizeof *ne * (size_t)(x->n + 1));
  if (!ne) return rvg_scan_error(s, "out of memory");
  x->e = ne;
  rvg_entry *e = &x->e[x->n];
  memset(e, 0, sizeof *e);
  e->line = s->tline;
  e->next = -1;
  char *lead = rvg_scan_lead(s);
  rvg_scan_next(s);
  if (is_class) {
    x->extended = 1;
    if (rvg_scan_is(s, "number")) e->cls = RVG_CLASS_NUMBER;
    else if (rvg_scan_is(s, "coord")) e->cls = RVG_CLASS_COORD;
    else if (rvg_scan_is(s, "name")) e->cls = RVG_CLASS_NAME;
    else if (rvg_scan_is(s, "file")) e->cls = RVG_CLASS_FILE;
    else if (rvg_scan_is(s, "new")) e->cls = RVG_CLASS_NEW;
    else return free(lead), rvg_scan_error(s, "Expected number, coord, name, file or new but found %s", rvg_scan_what(s));
  } else if (s->kind == RVG_TOK_PUNCT) {
    if (s->text[0] == '%' || (unsigned char)s->text[0] < 33 || (unsigned char)s->text[0] > 126)
      return free(lead), rvg_scan_error(s, "Expected spelling but found %s", rvg_scan_what(s));
    if (!strchr(".?#+-", s->text[0])) x->extended = 1;
  } else if (s->kind != RVG_TOK_NAME)
    return free(lead), rvg_scan_error(s, "Expected spelling but found %s", rvg_scan_what(s));
  if (!(e->spelling = dupstr(s->text))) return free(lead), rvg_scan_error(s, "out of memory");
  x->n++;                              /* owned by x from here on */
  e->lead = lead;
  lower(e->spelling);
  rvg_scan_next(s);
  if (!rvg_scan_is(s, "cat")) return rvg_scan_error(s, "Expected cat but found %s", rvg_scan_what(s));
  rvg_scan_next(s);
  if (!parse_items(L, &e->prod, &e->nprod, 0)) return 0;
  for (;;) {
    if (entry_keyword(L, "sem")) {
      x->extended = 1;
      if (!x->nsem) return rvg_scan_error(s, "sem needs a semantic_features section");
      if (!e->sem && !(e->sem = calloc(2 * (size_t)x->snw, sizeof(rvg_word))))
        return rvg_scan_error(s, "out of memory");
      rvg_scan_next(s);
      if (!parse_sem(L, e->sem)) return 0;
    } else if (entry_keyword(L, "attr")) {
      x->extended = 1;
      char key[128];
      rvg_scan_next(s);
      if (s->kind != RVG_TOK_NAME) return rvg_scan_error(s, "Expected attribute name but found %s", rvg_scan_what(s));
      snprintf(key, sizeof key, "%s", s->text);
      rvg_scan_next(s);
      if (s->kind != RVG_TOK_NAME && s->kind != RVG_TOK_NUMBER)
        return rvg_scan_error(s, "Expected attribute value but found %s", rvg_scan_what(s));
      rvg_attr *na = realloc(e->attr, sizeof *na * (size_t)(e->nattr + 1));
      if (!na) return rvg_scan_error(s, "out of memory");
      e->attr = na;
      na[e->nattr].key = dupstr(key);
      na[e->nattr].val = dupstr(s->text);
      e->nattr++;
      if (!na[e->nattr - 1].key || !na[e->nattr - 1].val) return rvg_scan_error(s, "out of memory");
      rvg_scan_next(s);
    } else if (entry_keyword(L, "morph")) {
      x->extended = 1;
      rvg_scan_next(s);
      if (rvg_scan_is(s, "noun")) e->morph |= RVG_MORPH_NOUN;
      else if (rvg_scan_is(s, "verb")) e->morph |= RVG_MORPH_VERB;
      else return rvg_scan_error(s, "Expected noun or verb but found %s", rvg_scan_what(s));
      rvg_scan_next(s);
    } else break;
  }
  if (!rvg_scan_is(s, "e") && !rvg_scan_is(s, "class") && s->kind != RVG_TOK_EOF)
    return rvg_scan_error(s, "Expected production name but found %s", rvg_scan_what(s));
  return 1;
}

rvg_lexicon *rvg_lex_parse(const rvg_grammar *g, const char *file,
                           const char *src, size_t len, char *err,
                           size_t errsize)
{
  loader L;
  rvg_scan *s = &L.s;
  rvg_scan_init(s, file, src, len, err, errsize);
  rvg_lexicon *x = L.x = calloc(1, sizeof *x);
  if (!x) { snprintf(err, errsize, "%s: out of memory", file); return NULL; }
  x->g = g;
  x->snw = 1;
  rvg_scan_next(s);
  x->head = rvg_scan_lead(s);
  for (;;) {
    if (rvg_scan_is(s, "semantic_features")) {
      x->extended = 1;
      if (x->nsem) { rvg_scan_error(s, "semantic_features given twice"); goto fail; }
      while (rvg_scan_next(s) == RVG_TOK_NAME && !rvg_scan_is(s, "entries") && !rvg_scan_is(s, "macros_cat")) {
        char **na = realloc(x->sem, sizeof(char *) * (size_t)(x->nsem + 1));
        if (!na) { rvg_scan_error(s, "out of memory"); goto fail; }
        x->sem = na;
        if (!(na[x->nsem++] = dupstr(s->text))) { rvg_scan_error(s, "out of memory"); goto fail; }
      }
      x->snw = rvg_vec_words(x->nsem);
      continue;
    }
    if (rvg_scan_is(s, "macros_cat")) {
      if (!x->mlead && x->nsem) x->mlead = rvg_scan_lead(s);
      rvg_scan_next(s);
      while (s->kind == RVG_TOK_PUNCT && s->text[0] == '#') {
        rvg_scan_next(s);
        if (s->kind != RVG_TOK_NAME) { rvg_scan_error(s, "Expected macro name but found %s", rvg_scan_what(s)); goto fail; }
        int m = find_macro(x, s->text);
        if (m < 0) {
          char **nm = realloc(x->macro, sizeof(char *) * (size_t)(x->nmacro + 1));
          int **nb = nm ? realloc(x->mbody, sizeof(int *) * (size_t)(x->nmacro + 1)) : NULL;
          int *nl = nb ? realloc(x->mlen, sizeof(int) * (size_t)(x->nmacro + 1)) : NULL;
          if (nm) x->macro = nm;
          if (nb) x->mbody = nb;
          if (nl) x->mlen = nl;
          if (!nm || !nb || !nl) { rvg_scan_error(s, "out of memory"); goto fail; }
          m = x->nmacro;
          x->mbody[m] = NULL;
          x->mlen[m] = 0;
          if (!(x->macro[m] = dupstr(s->text))) { rvg_scan_error(s, "out of memory"); goto fail; }
          x->nmacro++;
        } else { rvg_scan_error(s, "macro #%s is defined twice", s->text); goto fail; }
        rvg_scan_next(s);
        if (!parse_items(&L, &x->mbody[m], &x->mlen[m], 1)) goto fail;
      }
      continue;
    }
    break;
  }
  if (!rvg_scan_is(s, "entries")) { rvg_scan_error(s, "Expected entries but found %s", rvg_scan_what(s)); goto fail; }
  if (x->nsem || x->nmacro) x->elead = rvg_scan_lead(s);   /* else it was the head */
  rvg_scan_next(s);
  while (rvg_scan_is(s, "e") || rvg_scan_is(s, "class"))
    if (!parse_entry(&L)) goto fail;
  if (s->kind != RVG_TOK_EOF) { rvg_scan_error(s, "Expected e but found %s", rvg_scan_what(s)); goto fail; }
  x->tail = rvg_scan_lead(s);
  if (rvg_lex_rehash(x) < 0) { rvg_scan_error(s, "out of memory"); goto fail; }
  return x;
fail:
  if (err && errsize && !err[0]) snprintf(err, errsize, "%s: cannot load lexicon", file);
  rvg_lex_free(x);
  return NULL;
}

rvg_lexicon *rvg_lex_load(const rvg_grammar *g, const char *path, char *err,
                          size_t errsize)
{
  size_t len;
  char *src = rvg_scan_slurp(path, &len, err, errsize);
  if (!src) return NULL;
  rvg_lexicon *x = rvg_lex_parse(g, path, src, len, err, errsize);
  free(src);
  return x;
}

void rvg_lex_free(rvg_lexicon *x)
{
  if (!x) return;
  for (int i = 0; i < x->n; i++) {
    rvg_entry *e = &x->e[i];
    free(e->spelling); free(e->prod); free(e->sem);
    for (int k = 0; k < e->nattr; k++) { free(e->attr[k].key); free(e->attr[k].val); }
    free(e->attr); free(e->lead);
  }
  free(x->e);
  free(x->head); free(x->mlead); free(x->elead); free(x->tail);
  for (int i = 0; i < x->nsem; i++) free(x->sem[i]);
  free(x->sem);
  for (int i = 0; i < x->nmacro; i++) { free(x->macro[i]); free(x->mbody[i]); }
  free(x->macro); free(x->mbody); free(x->mlen);
  free(x->word);
  free(x->wtag);
  free(x->keys);
  free(x->lists);
  free(x);
}

const char *rvg_lex_attr(const rvg_entry *e, const char *key)
{
  for (int i = 0; i < e->nattr; i++)
    if (strcmp(e->attr[i].key, key) == 0) return e->attr[i].val;
  return NULL;
}

/* The lookup list l (RVG_LIST_*) of word-table slot k, if it has
** entries; how many. */
static int take(const rvg_lexicon *x, int k, int l, rvg_lookup *out)
{
  if (k < 0 || !x->word[k].nlist[l]) return 0;
  out->idx = x->lists + x->word[k].list[l];
  return out->n = x->word[k].nlist[l];
}

static int is_number(const char *w)
{
  const char *p = w;
  if (*p == '-' || *p == '+') p++;
  int digits = 0, dot = 0;
  for (; *p; p++) {
    if (isdigit((unsigned char)*p)) digits++;
    else if (*p == '.' && !dot) dot = 1;
    else return 0;
  }
  return digits > 0;
}

static int is_name_word(const char *w)
{
  size_t n = strlen(w);
  if (n >= 2 && (w[0] == '\'' || w[0] == '"') && w[n - 1] == w[0]) return n > 2;
  if (!isalpha((unsigned char)w[0])) return 0;
  int digit = 0;
  for (const char *p = w; *p; p++) {
    if (isdigit((unsigned char)*p)) digit = 1;
    else if (!isalnum((unsigned char)*p) && *p != '_') return 0;
  }
  return digit;
}

/* A word of letters (and '_') that no entry spells: the `new` class,
** for a word the user is about to define or a name without a digit. */
static int is_new_word(const char *w)
{
  if (!isalpha((unsigned char)w[0])) return 0;
  for (const char *p = w; *p; p++)
    if (!isalpha((unsigned char)*p) && *p != '_') return 0;
  return 1;
}

/* A file name as the robot tokenizer makes it (parse.c): no spaces, a
** '/' or a '.', and a letter or digit. */
static int is_file_word(const char *w)
{
  int sep = 0, alnum = 0;
  if (w[0] == '\'' || w[0] == '"') return 0;
  for (const char *p = w; *p; p++) {
    if (*p == '/' || *p == '.') sep = 1;
    else if (isalnum((unsigned char)*p)) alnum = 1;
    else if (!strchr("_~+-", *p)) return 0;
  }
  return sep && alnum;
}

/* Try stem = word (n bytes) minus cut chars plus add, for list l. */
static int try_stem(const rvg_lexicon *x, const char *w, size_t n, size_t cut,
                    const char *add, int l, const char *suffix, rvg_lookup *out)
{
  char stem[64];
  size_t k = strlen(add);
  if (n <= cut + 1 || n - cut + k >= sizeof stem) return 0;
  memcpy(stem, w, n - cut);
  memcpy(stem + (n - cut), add, k + 1);
  int slot = rvg_lex_probe(x, stem, n - cut + k);
  if (!take(x, slot, l, out)) return 0;
  out->stem = x->e[x->word[slot].first].spelling;   /* the stem, NUL-ended */
  out->suffix = suffix;
  return 1;
}

/* Does w (n bytes) end in suf, with something before it? */
static int ends(const char *w, size_t n, const char *suf)
{
  size_t k = strlen(suf);
  return n > k && memcmp(w + (n - k), suf, k) == 0;
}

/* Spelled entries of word (n bytes) whose word-table slot is slot (-1:
** none): exact, else through morphology. */
static int lookup_spelled(const rvg_lexicon *x, const char *word, size_t n, int slot,
                          rvg_lookup *out)
{
  static const int no_entries[1] = { -1 };
  out->idx = no_entries;
  out->n = 0;
  out->stem = word;
  out->suffix = "";
  if (take(x, slot, RVG_LIST_ALL, out)) return out->n;
  const int V = RVG_LIST_VERB, NV = RVG_LIST_MORPH;
  const char *w = word;
  if (ends(w, n, "ies") && try_stem(x, w, n, 3, "y", NV, "s", out)) return out->n;
  if (ends(w, n, "es") && try_stem(x, w, n, 2, "", NV, "s", out)) return out->n;
  if (ends(w, n, "s") && !ends(w, n, "ss") && try_stem(x, w, n, 1, "", NV, "s", out)) return out->n;
  if (ends(w, n, "ing")) {
    if (try_stem(x, w, n, 3, "", V, "ing", out) || try_stem(x, w, n, 3, "e", V, "ing", out))
      return out->n;
    if (n > 5 && w[n - 4] == w[n - 5] && try_stem(x, w, n, 4, "", V, "ing", out)) return out->n;
  }
  if (ends(w, n, "ed")) {
    if (try_stem(x, w, n, 2, "", V, "ed", out) || try_stem(x, w, n, 1, "", V, "ed", out))
      return out->n;
    if (ends(w, n, "ied") && try_stem(x, w, n, 3, "y", V, "ed", out)) return out->n;
    if (n > 4 && w[n - 3] == w[n - 4] && try_stem(x, w, n, 3, "", V, "ed", out)) return out->n;
  }
  return 0;
}

int rvg_lex_lookup_spelled(const rvg_lexicon *x, const char *word, size_t n,
                           rvg_lookup *out)
{
  int slot = rvg_lex_probe(x, word, n);
  /* every stem an inflection gives a word with '_' keeps a '_' (a suffix
  ** is letters, a doubled one before it has its twin in the stem): with
  ** no inflecting spelling that has one, only the exact one can match */
  if (!x->umorph && memchr(word, '_', n)) {
    static const int no_entries[1] = { -1 };
    out->idx = no_entries;
    out->n = 0;
    out->stem = word;
    out->suffix = "";
    return take(x, slot, RVG_LIST_ALL, out);
  }
  return lookup_spelled(x, word, n, slot, out);
}

int rvg_lex_lookup_slot(const rvg_lexicon *x, const char *word, size_t n,
                        int slot, rvg_lookup *out, char *inside, size_t *used)
{
  if (used) *used = 0;
  if (lookup_spelled(x, word, n, slot, out)) return out->n;
  int cls = word[0] == '[' ? RVG_CLASS_COORD : is_number(word) ? RVG_CLASS_NUMBER
          : is_name_word(word) ? RVG_CLASS_NAME : is_file_word(word) ? RVG_CLASS_FILE
          : is_new_word(word) ? RVG_CLASS_NEW : RVG_CLASS_NONE;
  if (cls != RVG_CLASS_NONE && x->ncls[cls]) {
    out->idx = x->clsent[cls];
    out->n = x->ncls[cls];
  }
  if (cls == RVG_CLASS_NAME && out->n && (word[0] == '\'' || word[0] == '"') && inside) {
    memcpy(inside, word + 1, n - 2);
    inside[n - 2] = '\0';
    out->stem = inside;
    if (used) *used = n - 1;
  }
  return out->n;
}

int rvg_lex_lookup(const rvg_lexicon *x, const char *word, rvg_lookup *out)
{
  size_t n = strlen(word);
  return rvg_lex_lookup_slot(x, word, n, rvg_lex_probe(x, word, n), out, NULL, NULL);
}

static void write_sem(FILE *f, const rvg_lexicon *x, const rvg_word *v)
{
  for (int i = 0; i < x->nsem; i++) {
    char c = rvg_vec_get(v, x->snw, i);
    if (c != '?') fprintf(f, " %c%s", c, x->sem[i]);
  }
}

static void print_rvg_lex_write(FILE *f, const void *ctx)
{
  rvg_lex_print((const rvg_lexicon *)ctx, f);
}

int rvg_lex_write(const rvg_lexicon *x, const char *path, char *err, size_t errsize)
{
  return rvg_file_replace(path, print_rvg_lex_write, x, err, errsize);
}

void rvg_lex_print(const rvg_lexicon *x, FILE *f)
{
  rvg_scan_put_lead(f, x->head);
  if (x->nsem) {
    fprintf(f, "semantic_features");
    for (int i = 0; i < x->nsem; i++) fprintf(f, " %s", x->sem[i]);
    fprintf(f, "\n");
  }
  rvg_scan_put_lead(f, x->mlead);       /* macros are not written: their */
  rvg_scan_put_lead(f, x->elead);       /* comments go before entries */
  fprintf(f, "entries\n");                /* macros are written expanded */
  for (int i = 0; i < x->n; i++) {
    const rvg_entry *e = &x->e[i];
    static const char *cls[] = { "", "number", "coord", "name", "file", "new" };
    rvg_scan_put_lead(f, e->lead);
    if (e->cls) fprintf(f, "class %s cat", cls[e->cls]);
    else fprintf(f, "e %s cat", e->spelling);
    for (int k = 0; k < e->nprod; k++) fprintf(f, " %s", x->g->prod[e->prod[k]].name);
    if (e->sem) { fprintf(f, " sem"); write_sem(f, x, e->sem); }
    for (int k = 0; k < e->nattr; k++) fprintf(f, " attr %s %s", e->attr[k].key, e->attr[k].val);
    if (e->morph & RVG_MORPH_NOUN) fprintf(f, " morph noun");
    if (e->morph & RVG_MORPH_VERB) fprintf(f, " morph verb");
    fprintf(f, "\n");
  }
}

/* ------------------------------------------------------------ suggestions */

/* Levenshtein distance of a and b, or limit + 1 once it exceeds limit. */
static int edit_distance(const char *a, const char *b, int limit)
{
  size_t la = strlen(a), lb = strlen(b);
  if (la > 63 || lb > 63) return limit + 1;
  if ((la > lb ? la - lb : lb - la) > (size_t)limit) return limit + 1;
  int row[64], prev[64];
  for (size_t j = 0; j <= lb; j++) prev[j] = (int)j;
  for (size_t i = 1; i <= la; i++) {
    row[0] = (int)i;
    int best = row[0];
    for (size_t j = 1; j <= lb; j++) {
      int c = prev[j - 1] + (a[i - 1] != b[j - 1]);
      if (prev[j] + 1 < c) c = prev[j] + 1;
      if (row[j - 1] + 1 < c) c = row[j - 1] + 1;
      row[j] = c;
      if (c < best) best = c;
    }
    if (best > limit) return limit + 1;
    memcpy(prev, row, sizeof(int) * (lb + 1));
  }
  return prev[lb];
}

int rvg_lex_suggest(const rvg_lexicon *x, const char *word, char out[][64], int max)
{
  int n = 0;
  if (max > 16) max = 16;
  if (!isalpha((unsigned char)word[0])) return 0;        /* "(" is not a typo of "a" */
  int limit = strlen(word) <= 3 ? 1 : 2;
  for (int d = 1; d <= limit && n < max; d++)
    for (int i = 0; i < x->n && n < max; i++) {
      const rvg_entry *e = &x->e[i];
      if (e->cls != RVG_CLASS_NONE || !isalpha((unsigned char)e->spelling[0])) continue;
      if (edit_distance(word, e->spelling, limit) != d) continue;
      char sp[64];
      snprintf(sp, sizeof sp, "%s", e->spelling);
      for (char *c = sp; *c; c++) if (*c == '_') *c = ' ';
      int dup = 0;
      for (int k = 0; k < n; k++) if (!strcmp(out[k], sp)) dup = 1;
      if (dup) continue;
      snprintf(out[n], 64, "%s", sp);
      n++;
    }
  return n;
}
