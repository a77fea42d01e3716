/*
** parse.c -- the RVG parser: CSSR, CPSR, two strategies.
**
** The CSSR (Current Syntactic State Register) is a ternary vector; each
** word's lexicon entry lists the productions that may fire while it is
** current, and a production fires when the CSSR matches its condition,
** then changes the CSSR.  The CPSR (Current Predicative State Register)
** is the chain of events a path has gone through: productions fired, the
** words they consumed, and the semantic frames opened by `open`; each
** frame carries a semantic ternary vector that every lexed word's own
** semantic vector must match, so semantics rejects a path as soon as a
** word does not fit ("the red green block").
**
** Two strategies share this machinery.  RVG_BACKTRACK is the public
** reference (glennblank/rvg 0.4, rvgprocessor.py) step for step: one live
** state register, first matching production fires and is removed from the
** word's list copy, rescan from the start, `save` copies the state into a
** boundary register, and when a word's entries are exhausted the most
** recent register resumes.  RVG_QUEUE is the thesis's description
** (Werkman 1986, 4.1.1): every matching production yields a CSSR copy;
** copies that lexed wait in the queue of the next word; identical copies
** (same CSSR and short-term memory) are merged, which keeps the queue
** bounded by the number of distinct states and the parse linear.  Both
** keep a single short-term-memory register for centre embedding.  Events
** live in a per-sentence arena; paths share prefixes.
*/
#include <ctype.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "parse.h"

/* ---------------------------------------------------------------- arena */

/* The arena keeps its blocks from one sentence to the next: a reset only
** goes back to the first block, so a sentence needing as much memory as
** the one before takes no malloc and touches no new page.  What it keeps
** is bounded by ARENA_KEEP; blocks beyond it are handed back at a reset. */
#define ARENA_BLOCK 65536            /* the least block size */
#define ARENA_KEEP (64u << 20)       /* the most bytes kept across a reset */
#define ARENA_ALIGN 8                /* what the parser keeps needs no more
                                        (pointers, sizes, 64-bit words) */

typedef struct block {
  struct block *next;                /* the block filled after this one */
  size_t used, size;                 /* bytes used / available */
  max_align_t data[];                /* the memory */
} block;

struct rvg_arena {
  block *first;                      /* the block filled first */
  block *cur;                        /* the block being filled */
  size_t total;                      /* bytes handed out since reset */
};

/* arena_alloc's slow path: the next kept block, or a new one. */
static void *arena_grow(rvg_arena *a, size_t n)
{
  block *b = a->cur;
  while (!b || b->used + n > b->size) {
    if (b && b->next && b->next->size >= n) {   /* a kept block */
      b = b->next;
      b->used = 0;
      continue;
    }
    size_t size = n > ARENA_BLOCK ? n : ARENA_BLOCK;
    block *nb = malloc(sizeof *nb + size);
    if (!nb) return NULL;
    nb->used = 0;
    nb->size = size;
    if (b) { nb->next = b->next; b->next = nb; }
    else { nb->next = a->first; a->first = nb; }
    b = nb;
  }
  a->cur = b;
  void *p = (char *)b->data + b->used;
  b->used += n;
  a->total += n;
  return p;
}

static inline void *arena_alloc(rvg_arena *a, size_t n)
{
  n = (n + ARENA_ALIGN - 1) / ARENA_ALIGN * ARENA_ALIGN;
  block *b = a->cur;
  if (!b || b->used + n > b->size) return arena_grow(a, n);
  void *p = (char *)b->data + b->used;
  b->used += n;
  a->total += n;
  return p;
}

static void arena_reset(rvg_arena *a)
{
  size_t kept = 0;
  block **link = &a->first;
  while (*link && kept + (*link)->size <= ARENA_KEEP) {
    kept += (*link)->size;
    link = &(*link)->next;
  }
  for (block *o = *link; o;) { block *n = o->next; free(o); o = n; }
  *link = NULL;
  a->cur = a->first;
  if (a->cur) a->cur->used = 0;
  a->total = 0;
}

static void arena_free(rvg_arena *a)
{
  block *b = a->first;
  while (b) { block *n = b->next; free(b); b = n; }
  a->first = a->cur = NULL;
}

/* ------------------------------------------------------------- sentences */

/* The robot tokenizer's character classes, ASCII (what the C locale and
** a UTF-8 one say of every byte): a table, not a ctype call a byte. */
enum { C_SPACE = 1, C_DIGIT = 2, C_ALPHA = 4, C_UPPER = 8, C_WORD = 16, C_FILEX = 32 };
static const unsigned char ctab[256] = {
  [' '] = C_SPACE, ['\t'] = C_SPACE, ['\n'] = C_SPACE, ['\v'] = C_SPACE,
  ['\f'] = C_SPACE, ['\r'] = C_SPACE,
  ['0' ... '9'] = C_DIGIT | C_WORD,
  ['a' ... 'z'] = C_ALPHA | C_WORD,
  ['A' ... 'Z'] = C_ALPHA | C_UPPER | C_WORD,
  ['_'] = C_WORD,
  /* what may follow a word's letters in a file name: '.' and '/' make
  ** one, '~' '+' '-' may come before them */
  ['.'] = C_FILEX, ['/'] = C_FILEX, ['~'] = C_FILEX, ['+'] = C_FILEX, ['-'] = C_FILEX,
};

static inline char lower_ch(unsigned char c)
{
  return (char)(ctab[c] & C_UPPER ? c + ('a' - 'A') : c);
}

static int grow_words(rvg_sentence *s)
{
  int nc = s->wcap ? s->wcap * 2 : 16;
  char **nw = realloc(s->word, sizeof(char *) * (size_t)nc);
  if (nw) s->word = nw;
  int *nl = nw ? realloc(s->len, sizeof(int) * (size_t)nc) : NULL;
  if (nl) s->len = nl;
  if (!nw || !nl) return -1;
  s->wcap = nc;
  return 0;
}

static inline int push_word(rvg_sentence *s, char *w, size_t len)
{
  if (s->n + 1 >= s->wcap && grow_words(s) < 0) return -1;
  s->len[s->n] = (int)len;
  s->word[s->n++] = w;
  return 0;
}

static int is_num_tok(const char *w)
{
  const char *p = w;
  if (*p == '-' || *p == '+') p++;
  if (!isdigit((unsigned char)*p)) return 0;
  while (isdigit((unsigned char)*p) || *p == '.') p++;
  return *p == '\0';
}

/* The length of a file name starting at c (the robot tokenizer's file
** token: cell.svg, out/cell.svg, /tmp/cell.svg, ../x.svg), or 0.  A run
** of letters, digits and _ . / ~ + - is a file name when it has a '/'
** or ends in an extension: a '.' after a letter, digit or '_', then a
** letter and letters or digits, that is not itself a word of the lexicon
** ("part3.then" is two sentences run together).  Dots that end the run
** are the sentence's. */
static size_t file_len(const rvg_lexicon *x, const char *c)
{
  size_t n = 0, dot = 0;
  int slash = 0, alnum = 0;
  if (!(isalpha((unsigned char)*c) || *c == '_' || *c == '/' || *c == '.' || *c == '~')) return 0;
  int sep = 0;
  for (;; n++) {                     /* the run; most words have no '.' or '/' */
    unsigned char ch = (unsigned char)c[n];
    if (ch == '.' || ch == '/') sep = 1;
    else if (!isalnum(ch) && ch != '_' && ch != '~' && ch != '+' && ch != '-') break;
  }
  if (!sep) return 0;
  while (n && c[n - 1] == '.') n--;
  for (size_t i = 0; i < n; i++) {
    if (c[i] == '/') slash = 1, dot = 0;
    else if (c[i] == '.') dot = i > 0 && (isalnum((unsigned char)c[i - 1]) || c[i - 1] == '_') ? i + 1 : 0;
    else if (isalnum((unsigned char)c[i])) alnum = 1;
  }
  if (!alnum) return 0;
  if (slash) return n;
  if (!dot || dot >= n || !isalpha((unsigned char)c[dot])) return 0;
  for (size_t i = dot; i < n; i++)
    if (!isalnum((unsigned char)c[i])) return 0;
  char ext[64];
  rvg_lookup lk;
  size_t k = n - dot;
  if (k >= sizeof ext) return n;
  for (size_t i = 0; i < k; i++) ext[i] = (char)tolower((unsigned char)c[dot + i]);
  ext[k] = '\0';
  if (rvg_lex_lookup(x, ext, &lk) && x->e[lk.idx[0]].cls == RVG_CLASS_NONE) return 0;
  return n;
}

/* Room in s->lk for a lookup of every token, and one more. */
static int grow_lookups(rvg_sentence *s)
{
  if (s->lkcap > s->n && s->lk) return 0;
  int nc = s->n + 1 > 16 ? s->n + 1 : 16;
  rvg_lookup *nl = realloc(s->lk, sizeof(rvg_lookup) * (size_t)nc);
  if (!nl) return -1;
  s->lk = nl;
  s->lkcap = nc;
  return 0;
}

int rvg_sentence_split(rvg_sentence *s, const rvg_lexicon *x, const char *line)
{
  memset(s, 0, sizeof *s);
  return rvg_sentence_resplit(s, x, line);
}

int rvg_sentence_resplit(rvg_sentence *s, const rvg_lexicon *x, const char *line)
{
  size_t len = strlen(line);
  s->n = 0;
  /* room for the words and their NULs (2 len), coordinates rewritten
  ** (under 2 len more), multiword joins (under 2 len more), quoted
  ** names' insides (under len) and a '.'; the reference tokenizer's copy
  ** of the line (len + 3) after that */
  size_t need = 8 * len + 64;
  if (s->bufcap < need) {
    char *nb = realloc(s->buf, need);
    if (!nb) return -1;
    s->buf = nb;
    s->bufcap = need;
  }
  char *buf = s->buf;
  char *out = buf;
  if (!x->extended) {                 /* the reference tokenizer */
    char *tmp = buf + 7 * len + 60, *t = tmp;
    int dot = 0, q = 0;
    for (const char *c = line; *c; c++) {
      char ch = (char)tolower((unsigned char)*c);
      if (ch == '.' && !dot) { *t++ = ' '; dot = 1; }
      else if (ch == '?' && !q) { *t++ = ' '; q = 1; }
      *t++ = ch;
    }
    *t = '\0';
    for (char *c = tmp; *c;) {
      while (*c && isspace((unsigned char)*c)) c++;
      if (!*c) break;
      char *w = out;
      while (*c && !isspace((unsigned char)*c)) *out++ = *c++;
      *out = '\0';
      if (push_word(s, w, (size_t)(out - w)) < 0) return -1;
      out++;
    }
  } else {                            /* the robot tokenizer */
    const char *c = line;
    while (*c) {
      unsigned char ch = (unsigned char)*c;
      if (ctab[ch] & C_SPACE) { c++; continue; }
      char *w = out;
      size_t fl;
      if ((ch == '/' || ch == '.' || ch == '~') && (fl = file_len(x, c)) > 0) {
        memcpy(out, c, fl);           /* a file name exactly as typed */
        out += fl;
        c += fl;
      } else if ((ctab[ch] & C_DIGIT) || ((ch == '-' || ch == '+') && (ctab[(unsigned char)c[1]] & C_DIGIT))) {
        *out++ = (char)*c++;
        while ((ctab[(unsigned char)*c] & C_DIGIT) || (*c == '.' && (ctab[(unsigned char)c[1]] & C_DIGIT)))
          *out++ = *c++;
      } else if (ctab[ch] & (C_ALPHA | C_WORD) && !(ctab[ch] & C_DIGIT)) {
        /* letters, digits and '_', lower-cased as they are copied; only
        ** when '.' '/' '~' '+' or '-' follows can it be a file name */
        const char *b = c;
        while (ctab[(unsigned char)*c] & C_WORD) *out++ = lower_ch((unsigned char)*c++);
        if ((ctab[(unsigned char)*c] & C_FILEX) && (fl = file_len(x, b)) > 0) {
          out = w;                    /* a file name exactly as typed */
          memcpy(out, b, fl);
          out += fl;
          c = b + fl;
        } else
          for (;;) {
            unsigned char d = (unsigned char)*c;
            if (ctab[d] & C_WORD) *out++ = lower_ch(d);
            else if (!(d == '\'' && (ctab[(unsigned char)c[1]] & C_ALPHA) && out > w)) break;
            c++;                      /* don't -> dont */
          }
      } else if ((ch == '\'' || ch == '"') && strchr(c + 1, (char)ch)) {
        const char *end = strchr(c + 1, (char)ch);
        *out++ = (char)ch;
        for (c++; c < end; c++) *out++ = *c;   /* a quoted name exactly as typed */
        *out++ = (char)ch;
        c = end + 1;
      } else {
        *out++ = ch == '!' ? '.' : (char)ch;
        c++;
      }
      *out = '\0';
      if (push_word(s, w, (size_t)(out - w)) < 0) return -1;
      out++;
    }
    char **words = s->word;
    int *wlen = s->len;
    /* join coordinates: [a,b,c] (a,b,c) a,b,c a b c */
    int m = 0;
    for (int i = 0; i < s->n; i++) {
      int j = i, open = 0, k = 0;
      const char *num[3];
      if (words[j][0] == '[' || words[j][0] == '(') { open = words[j][0]; j++; }
      while (k < 3 && j < s->n && is_num_tok(words[j])) {
        num[k++] = words[j++];
        if (k < 3 && j < s->n && words[j][0] == ',' && !words[j][1]) j++;
      }
      int ok = k == 3;
      if (ok && open) ok = j < s->n && words[j][0] == (open == '[' ? ']' : ')') && !words[j][1];
      if (ok) {
        if (open) j++;
        char *w = out;
        *out++ = '[';
        for (int q = 0; q < 3; q++) {
          size_t l = strlen(num[q]);
          memcpy(out, num[q], l);
          out += l;
          *out++ = q < 2 ? ',' : ']';
        }
        *out = '\0';
        wlen[m] = (int)(out - w);
        out++;
        words[m++] = w;
        i = j - 1;
      } else { wlen[m] = wlen[i]; words[m++] = words[i]; }
    }
    s->n = m;
    /* join multiword spellings (longest first), looking each token up
    ** as it is settled: one probe of the word table says both whether a
    ** multiword spelling starts with the token and what spells it */
    if (grow_lookups(s) < 0) return -1;
    m = 0;
    for (int i = 0; i < s->n; i++) {
      size_t wl = (size_t)wlen[i];
      int slot = rvg_lex_probe(x, words[i], wl), joined = 0;
      int most = slot >= 0 ? x->word[slot].mwords : 0;
      if (most >= 2 && i + 1 < s->n && !rvg_lex_may_join(x, slot, words[i + 1], (size_t)wlen[i + 1]))
        most = 0;                     /* no spelling goes on with the next token */
      for (int k = most; k >= 2 && !joined; k--) {
        if (i + k > s->n) continue;
        char *tmp = out;              /* the join, where it stays if it is one */
        size_t t = 0;
        int fits = 1;
        for (int q = 0; q < k && fits; q++) {
          size_t l = (size_t)wlen[i + q];
          if (t + l + 2 >= 256) fits = 0;
          else { if (q) tmp[t++] = '_'; memcpy(tmp + t, words[i + q], l); t += l; }
        }
        tmp[t] = '\0';
        if (fits && rvg_lex_lookup_spelled(x, tmp, t, &s->lk[m])) {
          out += t + 1;
          wlen[m] = (int)t;
          words[m++] = tmp;
          i += k - 1;
          joined = 1;
        }
      }
      if (!joined) {
        size_t used;
        rvg_lex_lookup_slot(x, words[i], wl, slot, &s->lk[m], out, &used);
        out += used;
        wlen[m] = (int)wl;
        words[m++] = words[i];
      }
    }
    s->n = m;
    if (s->n && wlen[s->n - 1] == 1 && (words[s->n - 1][0] == '.' || words[s->n - 1][0] == '?')) {
      /* already ends properly */
    } else if (s->n) {
      char *w = out;
      *out++ = '.'; *out++ = '\0';
      if (push_word(s, w, 1) < 0) return -1;
      rvg_lex_lookup(x, w, &s->lk[s->n - 1]);
    }
    return 0;
  }
  if (grow_lookups(s) < 0) return -1;
  for (int i = 0; i < s->n; i++)
    rvg_lex_lookup_slot(x, s->word[i], (size_t)s->len[i],
                        rvg_lex_probe(x, s->word[i], (size_t)s->len[i]), &s->lk[i], NULL, NULL);
  return 0;
}

void rvg_sentence_free(rvg_sentence *s)
{
  free(s->word);
  free(s->len);
  free(s->lk);
  free(s->buf);
  memset(s, 0, sizeof *s);
}

/* ---------------------------------------------------------------- events */

static const rvg_event start_event = { NULL, RVG_EV_START, -1, -1, -1, 0, NULL };

/* Length this event adds to the trace. */
static inline size_t ev_len(const rvg_parser *p, const rvg_sentence *s, int kind,
                     int prod, int word)
{
  switch (kind) {
    case RVG_EV_STORE: return 9;            /* "storeRel:" */
    case RVG_EV_RESTORE: return 11;         /* "restoreRel:" */
    case RVG_EV_FIRE:
      return (size_t)p->plen[prod] + 1 + (word >= 0 ? (size_t)s->len[word] + 1 : 0);
    default: return 0;
  }
}

static inline const rvg_event *ev_push(rvg_parser *p, const rvg_sentence *s,
                                const rvg_event *prev, int kind, int prod,
                                int word, int entry, const rvg_word *fsem)
{
  rvg_event *e = arena_alloc(p->arena, sizeof *e);
  if (!e) return NULL;
  e->prev = prev;
  e->kind = kind;
  e->prod = prod;
  e->word = word;
  e->entry = entry;
  e->tlen = prev->tlen + ev_len(p, s, kind, prod, word);
  e->fsem = kind == RVG_EV_OPEN ? NULL : fsem;
  return e;
}

int rvg_parse_steps(const rvg_event *ev, const rvg_event ***out)
{
  int n = 0;
  for (const rvg_event *e = ev; e && e->kind != RVG_EV_START; e = e->prev) n++;
  *out = malloc(sizeof(rvg_event *) * (size_t)(n ? n : 1));
  if (!*out) return -1;
  int i = n;
  for (const rvg_event *e = ev; e && e->kind != RVG_EV_START; e = e->prev) (*out)[--i] = e;
  return n;
}

char *rvg_buf_room(rvg_buf *out, size_t more)
{
  if (more > (size_t)-1 / 2 - out->n) return NULL;
  if (out->cap - out->n < more) {
    size_t cap = out->cap ? out->cap : 4096;
    while (cap - out->n < more) cap *= 2;
    char *nb = realloc(out->b, cap);
    if (!nb) return NULL;
    out->b = nb;
    out->cap = cap;
  }
  return out->b + out->n;
}

/* Is this event a piece of the trace that ends with a word? */
static int word_piece(const rvg_event *e)
{
  return e->kind == RVG_EV_FIRE && e->word >= 0;
}

/* Copy k bytes: a trace's pieces are a few bytes, where a memcpy call
** costs more than the copy (two overlapping loads up to 16 bytes). */
static inline void copy_short(char *dst, const char *src, size_t k)
{
  uint64_t a, b;
  uint32_t c, d;
  if (k >= 8 && k <= 16) {
    memcpy(&a, src, 8); memcpy(&b, src + k - 8, 8);
    memcpy(dst, &a, 8); memcpy(dst + k - 8, &b, 8);
  } else if (k >= 4 && k < 8) {
    memcpy(&c, src, 4); memcpy(&d, src + k - 4, 4);
    memcpy(dst, &c, 4); memcpy(dst + k - 4, &d, 4);
  } else if (k > 16) memcpy(dst, src, k);
  else for (size_t i = 0; i < k; i++) dst[i] = src[i];
}

/* Append a path's trace in the reference format: "PROD:word " for a
** production that took a word, "PROD:" for one that did not,
** "storeRel:"/"restoreRel:" for the relative-clause register, and no
** space after the last piece.  Each event knows the trace's length up to
** it (tlen, which counts the space after every word), so the line is
** sized at once and filled from its end, walking the path backwards: no
** list of steps, no second pass. */
static int trace_append(const rvg_parser *p, const rvg_sentence *s,
                        const rvg_event *ev, rvg_buf *out)
{
  const rvg_event *last = ev;
  while (last && last->kind == RVG_EV_OPEN) last = last->prev;
  size_t len = ev->tlen - (last && word_piece(last) ? 1 : 0);
  char *b = rvg_buf_room(out, len);
  if (!b) return -1;
  size_t at = len;
  int follows = 0;                   /* a piece is written after this one */
  for (const rvg_event *e = ev; e && e->kind != RVG_EV_START; e = e->prev) {
    const char *piece = e->kind == RVG_EV_STORE ? "storeRel:"
                      : e->kind == RVG_EV_RESTORE ? "restoreRel:" : NULL;
    size_t k;
    if (piece) {
      k = strlen(piece);
      memcpy(b + (at -= k), piece, k);
    } else if (e->kind == RVG_EV_FIRE) {
      if (e->word >= 0) {
        if (follows) b[--at] = ' ';
        k = (size_t)s->len[e->word];
        copy_short(b + (at -= k), s->word[e->word], k);
      }
      b[--at] = ':';
      k = (size_t)p->plen[e->prod];
      copy_short(b + (at -= k), p->g->prod[e->prod].name, k);
    } else continue;
    follows = 1;
  }
  out->n += len;
  return 0;
}

/* Append a NUL-terminated string. */
static int put(rvg_buf *out, const char *t)
{
  size_t k = strlen(t);
  char *b = rvg_buf_room(out, k);
  if (!b) return -1;
  memcpy(b, t, k);
  out->n += k;
  return 0;
}

int rvg_parse_append(const rvg_parser *p, const rvg_sentence *s, rvg_buf *out)
{
  size_t n0 = out->n;
  int rc;
  switch (p->status) {
    case RVG_OK:
      rc = put(out, "parse succeeds: ") < 0 || trace_append(p, s, p->path, out) < 0 ? -1 : 0;
      break;
    case RVG_UNKNOWN:
      rc = put(out, s->word[p->unknown]) < 0 || put(out, " is not in lexicon") < 0 ? -1 : 0;
      break;
    case RVG_ENDFAIL:
      rc = put(out, "parse reaches end of sentence but fails to match final state");
      break;
    case RVG_NOMEM:
      rc = put(out, "out of memory");
      break;
    default:
      rc = put(out, "Parse fails at: ") < 0 || trace_append(p, s, p->furthest, out) < 0 ? -1 : 0;
      break;
  }
  if (rc < 0) out->n = n0;
  return rc;
}

void rvg_parse_write(const rvg_parser *p, const rvg_sentence *s, FILE *f)
{
  rvg_buf out = { NULL, 0, 0 };
  if (rvg_parse_append(p, s, &out) < 0) fputs("out of memory", f);
  else fwrite(out.b, 1, out.n, f);
  free(out.b);
}

size_t rvg_parse_result(const rvg_parser *p, const rvg_sentence *s, char *buf,
                        size_t size)
{
  rvg_buf out = { NULL, 0, 0 };
  if (rvg_parse_append(p, s, &out) < 0) { snprintf(buf, size, "out of memory"); return 0; }
  if (size) {
    size_t k = out.n < size ? out.n : size - 1;
    if (k) memcpy(buf, out.b, k);
    buf[k] = '\0';
  }
  free(out.b);
  return out.n;
}

/* -------------------------------------------------------- shared helpers */

int rvg_parse_init(rvg_parser *p, const rvg_grammar *g, const rvg_lexicon *x,
                   int strategy)
{
  memset(p, 0, sizeof *p);
  p->g = g;
  p->x = x;
  p->strategy = strategy;
  p->budget = 2000000;
  p->arena = calloc(1, sizeof *p->arena);
  p->scratch[0] = calloc(1, sizeof *p->arena);
  p->scratch[1] = calloc(1, sizeof *p->arena);
  size_t np = g->nprod > 0 ? (size_t)g->nprod : 1;
  p->plen = malloc(sizeof(int) * np);
  p->psem = malloc(np);
  size_t tot = 0;
  for (int i = 0; x && i < x->n; i++) tot += (size_t)x->e[i].nprod;
  p->same = malloc(sizeof(int) * (tot ? tot : 1));
  p->sameat = malloc(sizeof(int) * (size_t)(x && x->n > 0 ? x->n : 1));
  p->econd = malloc(sizeof(rvg_word) * 2 * (size_t)g->nw * (tot ? tot : 1));
  if (!p->arena || !p->scratch[0] || !p->scratch[1] || !p->plen || !p->psem ||
      !p->same || !p->sameat || !p->econd) { rvg_parse_free(p); return -1; }
  tot = 0;
  for (int i = 0; x && i < x->n; i++) {
    const rvg_entry *e = &x->e[i];
    p->sameat[i] = (int)tot;
    for (int k = 0; k < e->nprod; k++) {
      int j = k - 1;
      while (j >= 0 && e->prod[j] != e->prod[k]) j--;
      p->same[tot + (size_t)k] = j;
      rvg_vec_copy(p->econd + (tot + (size_t)k) * 2 * (size_t)g->nw, g->prod[e->prod[k]].cond, g->nw);
    }
    tot += (size_t)e->nprod;
  }
  p->lw = 1;
  for (int i = 0; x && i < x->n; i++)
    if ((x->e[i].nprod + 63) / 64 > p->lw) p->lw = (x->e[i].nprod + 63) / 64;
  p->bstore = malloc(sizeof(rvg_word) * (2 * (size_t)g->nw + (size_t)p->lw) * (size_t)(g->nbound + 1));
  if (!p->bstore) { rvg_parse_free(p); return -1; }
  for (int i = 0; i < g->nprod; i++) {
    const rvg_prod *q = &g->prod[i];
    p->plen[i] = (int)strlen(q->name);
    p->psem[i] = q->lexes != 0;
    for (int k = 0; k < q->nact && q->act[k].kind != RVG_ACT_LEX; k++)
      if (q->act[k].kind == RVG_ACT_OPEN) p->psem[i] = 0;
  }
  return 0;
}

void rvg_parse_free(rvg_parser *p)
{
  if (p->arena) { arena_free(p->arena); free(p->arena); }
  for (int i = 0; i < 2; i++)
    if (p->scratch[i]) { arena_free(p->scratch[i]); free(p->scratch[i]); p->scratch[i] = NULL; }
  free(p->plen);
  free(p->psem);
  free(p->resume);
  free(p->same);
  free(p->sameat);
  free(p->econd);
  free(p->bstore);
  p->econd = NULL;
  p->bstore = NULL;
  p->same = p->sameat = NULL;
  p->arena = NULL;
  p->plen = NULL;
  p->psem = NULL;
  p->resume = NULL;
  p->capres = 0;
}

static rvg_word *vdup_in(rvg_arena *a, const rvg_word *v, int nw)
{
  rvg_word *c = arena_alloc(a, sizeof(rvg_word) * 2 * (size_t)nw);
  if (c) rvg_vec_copy(c, v, nw);
  return c;
}

static rvg_word *vdup(rvg_parser *p, const rvg_word *v, int nw)
{
  return vdup_in(p->arena, v, nw);
}

/* Does production pr, lexing entry en, pass its semantic test on a path
** whose current frame has semantics fsem?  A production that opens a
** frame before it lexes starts from an all-? frame and always passes. */
static inline int sem_ok(const rvg_parser *p, int pr, int en, const rvg_word *fsem)
{
  const rvg_entry *e = &p->x->e[en];
  if (!p->psem[pr] || !e->sem || !fsem) return 1;
  return rvg_vec_match(fsem, e->sem, p->x->snw);
}

/* The frame semantics after lexing entry en into a frame with fsem. */
static const rvg_word *sem_merge(rvg_parser *p, const rvg_entry *e, const rvg_word *fsem)
{
  rvg_word *v = arena_alloc(p->arena, sizeof(rvg_word) * 2 * (size_t)p->x->snw);
  if (!v) return NULL;
  if (fsem) rvg_vec_copy(v, fsem, p->x->snw);
  else rvg_vec_clear(v, p->x->snw);
  rvg_vec_change(v, e->sem, p->x->snw);
  return v;
}

/* (Inline: most entries have no semantics.) */
static inline const rvg_word *sem_after(rvg_parser *p, int en, const rvg_word *fsem)
{
  const rvg_entry *e = &p->x->e[en];
  return e->sem ? sem_merge(p, e, fsem) : fsem;
}

static void trace_print(rvg_parser *p, const rvg_sentence *s, const char *what,
                        const char *name, const char *word, const rvg_word *cssr,
                        const rvg_event *ev)
{
  char vec[2048];
  rvg_vec_format(cssr, p->g->nw, p->g->nfeat, p->g->feat, 0, vec, sizeof vec);
  fprintf(p->trace, "  %-5s %s%s%s\n        CSSR: %s\n", what, name, word ? ":" : "", word ? word : "", vec);
  /* the CPSR's current frame: its role, its words, its semantic vector */
  const char *words[16];
  int n = 0, role = -1;
  const rvg_word *fsem = ev ? ev->fsem : NULL;
  for (const rvg_event *e = ev; e && e->kind != RVG_EV_START; e = e->prev) {
    if (e->kind == RVG_EV_OPEN) { role = e->prod; break; }
    if (e->kind == RVG_EV_FIRE && e->word >= 0 && n < 16) words[n++] = s->word[e->word];
  }
  if (role < 0 && n == 0) return;
  fprintf(p->trace, "        CPSR: %s[", role >= 0 ? p->g->role[role] : "-");
  for (int i = n - 1; i >= 0; i--) fprintf(p->trace, "%s%s", words[i], i ? " " : "");
  fprintf(p->trace, "]");
  if (fsem && p->x->nsem) {
    rvg_vec_format(fsem, p->x->snw, p->x->nsem, p->x->sem, 0, vec, sizeof vec);
    fprintf(p->trace, " sem: %s", vec);
  }
  fprintf(p->trace, "\n");
}

/* --trace: the step, the CSSR after it and the CPSR's current frame (a
** call only when tracing). */
static inline void trace_line(rvg_parser *p, const rvg_sentence *s, const char *what,
                              const char *name, const char *word, const rvg_word *cssr,
                              const rvg_event *ev)
{
  if (p->trace) trace_print(p, s, what, name, word, cssr, ev);
}

/* -------------------------------------------------- backtracking strategy */

typedef struct bstate {
  rvg_word *vec;                     /* the CSSR (this state's own buffer) */
  int word;                          /* current token */
  int entry;                         /* which of its lexicon entries */
  const int *list;                   /* that entry's productions (the
                                        lexicon's own list, not a copy) */
  rvg_word *left;                    /* which of them remain: bit i for
                                        list[i] (p->lw words, own buffer) */
  int nlist;                         /* list's length */
  int scan;                          /* the next position looked at */
  const rvg_event *ev;               /* trace and CPSR so far */
} bstate;

/* The first position from `from` on whose production remains, or -1.
** Removing a fired production clears its bit, so the ones left keep
** their order, as the reference's list copy with the fired one cut out. */
static inline int next_left(const bstate *st, int from)
{
  if (from >= st->nlist) return -1;
  if (st->nlist <= 64) {             /* one word: every robot entry */
    rvg_word m = st->left[0] & (~(rvg_word)0 << from);
    return m ? __builtin_ctzll(m) : -1;
  }
  for (int w = from >> 6; w << 6 < st->nlist; w++) {
    rvg_word m = st->left[w];
    if (w == from >> 6) m &= ~(rvg_word)0 << (from & 63);
    if (m) return (w << 6) + __builtin_ctzll(m);
  }
  return -1;
}

/* Start on the current entry's productions, all of them left. */
static inline void load_list(rvg_parser *p, const rvg_sentence *s, bstate *st)
{
  const rvg_entry *e = &p->x->e[s->lk[st->word].idx[st->entry]];
  st->list = e->prod;
  st->nlist = e->nprod;
  st->scan = 0;
  int w = 0;
  for (; (w + 1) << 6 <= e->nprod; w++) st->left[w] = ~(rvg_word)0;
  if (e->nprod & 63) st->left[w++] = ((rvg_word)1 << (e->nprod & 63)) - 1;
  for (; w < p->lw; w++) st->left[w] = 0;
}

/* Give state i (0 the live one, 1 + b register b) its own buffers (a
** CSSR and a mask of productions left), kept by the parser. */
static void state_init(rvg_parser *p, bstate *st, int i)
{
  size_t each = 2 * (size_t)p->g->nw + (size_t)p->lw;
  st->vec = p->bstore + (size_t)i * each;
  st->left = st->vec + 2 * (size_t)p->g->nw;
  st->list = NULL;
  st->nlist = 0;
  st->scan = 0;
}

/* Copy a state into dst's own buffers. */
static void copy_state(rvg_parser *p, bstate *dst, const bstate *src)
{
  rvg_word *vec = dst->vec, *left = dst->left;
  *dst = *src;
  dst->vec = vec;
  dst->left = left;
  rvg_vec_copy(vec, src->vec, p->g->nw);
  for (int w = 0; w < p->lw; w++) left[w] = src->left[w];
}

/* The first position from st->scan on whose production fires: its
** condition matches the CSSR and, when the entry and the path's frame
** have semantics, its semantic test passes; -1 if none, -2 when the
** budget of tests ran out (*steps counts them, as the reference's scan
** did one at a time).  One mask word and a one-word CSSR (the robot's)
** are kept in registers. */
static inline int scan_match(rvg_parser *p, bstate *st, int en, long *steps, long budget)
{
  const int nw = p->g->nw;
  const rvg_word *cond = p->econd + (size_t)p->sameat[en] * 2 * (size_t)nw;
  const int semchk = p->x->e[en].sem && st->ev->fsem;
  if (st->nlist <= 64 && nw == 1 && !semchk) {
    if (st->scan >= st->nlist) return -1;
    rvg_word m = st->left[0] & (~(rvg_word)0 << st->scan), hi = st->vec[0], lo = st->vec[1];
    long n = *steps;
    for (; m; m &= m - 1) {
      int at = __builtin_ctzll(m);
      if (++n > budget) { *steps = n; return -2; }
      const rvg_word *c = cond + 2 * at;
      if (((hi & c[1]) | (lo & c[0])) == 0) { *steps = n; return at; }
    }
    *steps = n;
    return -1;
  }
  int at;
  while ((at = next_left(st, st->scan)) >= 0) {
    if (++*steps > budget) return -2;
    if (rvg_vec_match(st->vec, cond + (size_t)at * 2 * (size_t)nw, nw) &&
        sem_ok(p, st->list[at], en, st->ev->fsem)) return at;
    st->scan = at + 1;
  }
  return -1;
}

static int run_backtrack(rvg_parser *p, const rvg_sentence *s)
{
  const rvg_grammar *g = p->g;
  int nw = g->nw, nb = g->nbound;
  bstate st, *reg = NULL;
  int nres = 0;
  rvg_word *stm = vdup(p, g->init, nw);      /* RelClauseReg */
  if (!stm) return RVG_NOMEM;
  state_init(p, &st, 0);
  rvg_vec_copy(st.vec, g->init, nw);
  rvg_vec_clear(stm, nw);
  if (nb && !(reg = arena_alloc(p->arena, sizeof *reg * (size_t)nb))) return RVG_NOMEM;
  for (int b = 0; b < nb; b++)
    state_init(p, &reg[b], 1 + b);
  st.word = 0;
  st.entry = 0;
  st.ev = &start_event;
  p->furthest = &start_event;
  if (s->lk[0].n == 0) { p->unknown = 0; return RVG_UNKNOWN; }
  int first = 1, status = RVG_FAIL;
  long steps = p->steps, budget = p->budget;   /* in registers */
  while (first || nres > 0) {
    if (!first) {                      /* resume the most recent register */
      int b = p->resume[--nres];
      copy_state(p, &st, &reg[b]);
      if (p->trace) fprintf(p->trace, "  backtrack from %s\n", g->bound[b]);
    }
    first = 0;
    const rvg_lookup *lk = &s->lk[st.word];
    while (st.entry < lk->n || next_left(&st, st.scan) >= 0) {
      if (next_left(&st, st.scan) < 0) load_list(p, s, &st);
      int at;
      while ((at = scan_match(p, &st, lk->idx[st.entry], &steps, budget)) >= 0) {
        int pr = st.list[at];
        int en = lk->idx[st.entry];
        const rvg_prod *q = &g->prod[pr];
        st.left[at >> 6] &= ~((rvg_word)1 << (at & 63));
        st.scan = 0;
        int lexed = 0;
        for (int k = 0; k < q->nact && !lexed; k++) {
          const rvg_action *a = &q->act[k];
          const rvg_event *ne = NULL;
          switch (a->kind) {
            case RVG_ACT_SAVE:
              copy_state(p, &reg[a->arg], &st);
              if (nres == p->capres) {    /* kept from sentence to sentence */
                int nc = p->capres ? p->capres * 2 : 16;
                int *nr = realloc(p->resume, sizeof(int) * (size_t)nc);
                if (!nr) { status = RVG_NOMEM; goto done; }
                p->resume = nr;
                p->capres = nc;
              }
              p->resume[nres++] = a->arg;
              if (p->trace) fprintf(p->trace, "  save:%s\n", g->bound[a->arg]);
              break;
            case RVG_ACT_STOREREL:
              rvg_vec_change(stm, st.vec, nw);
              ne = ev_push(p, s, st.ev, RVG_EV_STORE, -1, -1, -1, st.ev->fsem);
              break;
            case RVG_ACT_RESTOREREL:
              rvg_vec_clear(st.vec, nw);
              rvg_vec_change(st.vec, stm, nw);
              ne = ev_push(p, s, st.ev, RVG_EV_RESTORE, -1, -1, -1, st.ev->fsem);
              break;
            case RVG_ACT_OPEN:
              ne = ev_push(p, s, st.ev, RVG_EV_OPEN, a->arg, -1, -1, NULL);
              break;
            case RVG_ACT_LEX: {
              const rvg_word *fs = sem_after(p, en, st.ev->fsem);
              if (p->x->e[en].sem && !fs) { status = RVG_NOMEM; goto done; }
              ne = ev_push(p, s, st.ev, RVG_EV_FIRE, pr, st.word, en, fs);
              lexed = 1;
              break;
            }
          }
          if (a->kind != RVG_ACT_SAVE) {
            if (!ne) { status = RVG_NOMEM; goto done; }
            st.ev = ne;
          }
          if (lexed) {
            if (p->trace) {              /* show the CSSR after the change */
              rvg_word *after = vdup(p, st.vec, nw);
              if (after) rvg_vec_change(after, q->change, nw);
              trace_line(p, s, "lex", q->name, s->word[st.word], after ? after : st.vec, st.ev);
            }
            st.word++;
            if (st.word == s->n) {
              if (rvg_vec_match(st.vec, g->prod[g->initfinal].cond, nw)) {
                p->path = st.ev;
                status = RVG_OK;
              } else status = RVG_ENDFAIL;
              goto done;
            }
            if (s->lk[st.word].n == 0) { p->unknown = st.word; status = RVG_UNKNOWN; goto done; }
            st.entry = 0;
            load_list(p, s, &st);
            lk = &s->lk[st.word];
          }
        }
        rvg_vec_change(st.vec, q->change, nw);
        if (!lexed) {
          const rvg_event *ne = ev_push(p, s, st.ev, RVG_EV_FIRE, pr, -1, -1, st.ev->fsem);
          if (!ne) { status = RVG_NOMEM; goto done; }
          st.ev = ne;
          trace_line(p, s, "fire", q->name, NULL, st.vec, st.ev);
        }
      }
      if (at == -2) { p->exhausted = 1; status = RVG_FAIL; goto done; }
      st.entry++;
      st.scan = 0;
      st.nlist = 0;                  /* nothing left: the next entry loads */
    }
    if (st.ev->tlen > p->furthest->tlen) p->furthest = st.ev;
  }
done:
  p->steps = steps;
  return status;
}

/* -------------------------------------------------------- queue strategy */

typedef struct qpath {
  rvg_word *vec;                     /* this copy of the CSSR */
  const rvg_word *stm;               /* its short-term memory register
                                        (shared by paths until one changes it) */
  const rvg_event *ev;               /* its trace and CPSR */
  const unsigned char *left;         /* productions left (explored set) */
  int nleft;                         /* length of left, 0 in queues */
} qpath;

typedef struct qset {                /* a queue with duplicate merging */
  qpath *v;                          /* paths in arrival order */
  int n, cap;                        /* count and capacity */
  uint64_t *hash;                    /* open addressing: a path's hash << 32
                                        | its v index + 1 (0: free) */
  int hcap;                          /* table size (power of two) */
} qset;

/* A path's hash: its CSSR, memory and productions left (those eight
** bytes at a time, the last eight overlapping: no byte outside them). */
static unsigned vhash(const qpath *x, int nw)
{
  unsigned long long h = 1469598103934665603ull;
  for (int i = 0; i < 2 * nw; i++) { h ^= x->vec[i]; h *= 1099511628211ull; }
  for (int i = 0; i < 2 * nw; i++) { h ^= x->stm[i]; h *= 1099511628211ull; }
  int n = x->nleft;
  if (n >= 8) {
    uint64_t v;
    for (int i = 0; i + 8 <= n; i += 8) { memcpy(&v, x->left + i, 8); h ^= v; h *= 1099511628211ull; }
    if (n & 7) { memcpy(&v, x->left + n - 8, 8); h ^= v; h *= 1099511628211ull; }
  } else
    for (int i = 0; i < n; i++) { h ^= x->left[i]; h *= 1099511628211ull; }
  return (unsigned)(h ^ (h >> 32));
}

static int same_path(const qpath *a, const qpath *b, int nw)
{
  return rvg_vec_equal(a->vec, b->vec, nw) && rvg_vec_equal(a->stm, b->stm, nw) &&
         a->nleft == b->nleft && (a->nleft == 0 || memcmp(a->left, b->left, (size_t)a->nleft) == 0);
}

/* Add a path unless an equal one (same CSSR, memory and, for explored
** sets, productions left) is there; 1 if added, 0 if merged, -1 when out
** of memory. */
static int qset_add(rvg_parser *p, rvg_arena *a, qset *q, const qpath *x)
{
  int nw = p->g->nw;
  if (q->n * 2 >= q->hcap) {
    int nc = q->hcap ? q->hcap * 2 : 16;   /* most queues hold a few states */
    uint64_t *nh = arena_alloc(a, sizeof(uint64_t) * (size_t)nc);
    if (!nh) return -1;
    memset(nh, 0, sizeof(uint64_t) * (size_t)nc);
    for (int i = 0; i < q->hcap; i++) {   /* the kept hashes: none recomputed */
      if (!q->hash[i]) continue;
      unsigned k = (unsigned)(q->hash[i] >> 32) & (unsigned)(nc - 1);
      while (nh[k]) k = (k + 1) & (unsigned)(nc - 1);
      nh[k] = q->hash[i];
    }
    q->hash = nh;
    q->hcap = nc;
  }
  unsigned hx = vhash(x, nw), k = hx & (unsigned)(q->hcap - 1);
  while (q->hash[k]) {
    if ((unsigned)(q->hash[k] >> 32) == hx &&
        same_path(&q->v[(unsigned)q->hash[k] - 1], x, nw)) return 0;
    k = (k + 1) & (unsigned)(q->hcap - 1);
  }
  if (q->n == q->cap) {
    int nc = q->cap ? q->cap * 2 : 16;
    qpath *nv = arena_alloc(a, sizeof(qpath) * (size_t)nc);
    if (!nv) return -1;
    if (q->n) memcpy(nv, q->v, sizeof(qpath) * (size_t)q->n);
    q->v = nv;
    q->cap = nc;
  }
  q->v[q->n] = *x;
  q->hash[k] = (uint64_t)hx << 32 | (unsigned)++q->n;
  return 1;
}

/* Empty q, keeping its memory (only a table that holds paths is cleared). */
static void qset_clear(qset *q)
{
  if (q->n) memset(q->hash, 0, sizeof(uint64_t) * (size_t)q->hcap);
  q->n = 0;
}

typedef struct qctx {
  rvg_parser *p;                     /* the parser */
  const rvg_sentence *s;             /* the sentence */
  int word;                          /* current token */
  int en;                            /* lexicon entry being explored */
  qset *next;                        /* queue for the next word */
  rvg_arena *tmp;                    /* this word's scratch memory */
  qset seen;                         /* states already explored here */
  int status;                        /* RVG_OK once accepted */
  int reached_end;                   /* a path lexed the last word */
} qctx;

/* Explore every order of firing the remaining productions of one entry
** from path x; lexing copies go to the next word's queue. */
static int explore(qctx *c, const qpath *x, const unsigned char *left, int nleft)
{
  rvg_parser *p = c->p;
  const rvg_grammar *g = p->g;
  const rvg_entry *e = &p->x->e[c->en];
  const int *same = p->same + p->sameat[c->en];
  int nw = g->nw;
  const rvg_word *cond = p->econd + (size_t)p->sameat[c->en] * 2 * (size_t)nw;
  const int semchk = e->sem && x->ev->fsem;   /* else every semantic test passes */
  for (int i = 0; i < e->nprod && c->status != RVG_OK; i++) {
    if (!left[i]) continue;
    int pr = e->prod[i], dup = 0;
    for (int j = same[i]; j >= 0 && !dup; j = same[j])  /* an earlier copy */
      dup = left[j];                 /* still left does the same: fire the first only */
    if (dup) continue;
    if (++p->steps > p->budget) { p->exhausted = 1; return 0; }
    if (!rvg_vec_match(x->vec, cond + (size_t)i * 2 * (size_t)nw, nw) ||
        (semchk && !sem_ok(p, pr, c->en, x->ev->fsem))) continue;
    const rvg_prod *q = &g->prod[pr];
    qpath y;
    y.vec = vdup_in(c->tmp, x->vec, nw);
    y.stm = x->stm;                  /* shared until storeRel changes it */
    y.ev = x->ev;
    y.left = NULL;
    y.nleft = 0;
    if (!y.vec) return -1;
    int lexed = 0;
    for (int k = 0; k < q->nact && !lexed; k++) {
      const rvg_action *a = &q->act[k];
      const rvg_event *ne = NULL;
      switch (a->kind) {
        case RVG_ACT_SAVE: continue;       /* every path is kept anyway */
        case RVG_ACT_STOREREL: {
          rvg_word *m = vdup(p, y.stm, nw);
          if (!m) return -1;
          rvg_vec_change(m, y.vec, nw);
          y.stm = m;
          ne = ev_push(p, c->s, y.ev, RVG_EV_STORE, -1, -1, -1, y.ev->fsem);
          break;
        }
        case RVG_ACT_RESTOREREL:
          rvg_vec_clear(y.vec, nw);
          rvg_vec_change(y.vec, y.stm, nw);
          ne = ev_push(p, c->s, y.ev, RVG_EV_RESTORE, -1, -1, -1, y.ev->fsem);
          break;
        case RVG_ACT_OPEN:
          ne = ev_push(p, c->s, y.ev, RVG_EV_OPEN, a->arg, -1, -1, NULL);
          break;
        case RVG_ACT_LEX: {
          const rvg_word *fs = sem_after(p, c->en, y.ev->fsem);
          if (e->sem && !fs) return -1;
          ne = ev_push(p, c->s, y.ev, RVG_EV_FIRE, pr, c->word, c->en, fs);
          lexed = 1;
          break;
        }
      }
      if (!ne) return -1;
      y.ev = ne;
    }
    if (y.ev->tlen > p->furthest->tlen) p->furthest = y.ev;
    if (lexed) {
      if (c->word + 1 == c->s->n) {
        trace_line(p, c->s, "lex", q->name, c->s->word[c->word], y.vec, y.ev);
        c->reached_end = 1;
        if (rvg_vec_match(y.vec, g->prod[g->initfinal].cond, nw)) {
          p->path = y.ev;
          c->status = RVG_OK;
          return 0;
        }
        continue;
      }
      rvg_vec_change(y.vec, q->change, nw);
      trace_line(p, c->s, "lex", q->name, c->s->word[c->word], y.vec, y.ev);
      if (qset_add(p, c->tmp, c->next, &y) < 0) return -1;
      continue;
    }
    rvg_vec_change(y.vec, q->change, nw);
    const rvg_event *ne = ev_push(p, c->s, y.ev, RVG_EV_FIRE, pr, -1, -1, y.ev->fsem);
    if (!ne) return -1;
    y.ev = ne;
    if (y.ev->tlen > p->furthest->tlen) p->furthest = y.ev;
    trace_line(p, c->s, "fire", q->name, NULL, y.vec, y.ev);
    /* merge states already explored for this word and entry: the same
    ** CSSR and memory with the same productions left behave the same
    ** (the productions left are copied only here: a lexing path needs
    ** none) */
    unsigned char *l2 = arena_alloc(c->tmp, (size_t)e->nprod + 1);
    if (!l2) return -1;
    if (e->nprod) memcpy(l2, left, (size_t)e->nprod);
    l2[i] = 0;
    y.left = l2;
    y.nleft = e->nprod;
    int added = qset_add(p, c->tmp, &c->seen, &y);
    y.left = NULL;
    y.nleft = 0;
    if (added < 0) return -1;
    if (added == 0) continue;
    if (explore(c, &y, l2, nleft - 1) < 0) return -1;
  }
  return 0;
}

static int run_queue(rvg_parser *p, const rvg_sentence *s)
{
  int nw = p->g->nw;
  qset cur = { 0 }, nxt = { 0 };
  qpath x;
  rvg_word *stm = vdup(p, p->g->init, nw);
  x.vec = vdup(p, p->g->init, nw);
  if (!x.vec || !stm) return RVG_NOMEM;
  rvg_vec_clear(stm, nw);
  x.stm = stm;
  x.ev = &start_event;
  x.left = NULL;
  x.nleft = 0;
  p->furthest = &start_event;
  if (qset_add(p, p->arena, &cur, &x) < 0) return RVG_NOMEM;
  int reached_end = 0;
  qctx c;                            /* its seen set kept from word to word */
  memset(&c, 0, sizeof c);
  for (int w = 0; w < s->n; w++) {
    if (s->lk[w].n == 0) { p->unknown = w; return RVG_UNKNOWN; }
    /* the queue and copies made for word w-2 are dead: its scratch is w's */
    rvg_arena *tmp = p->scratch[w & 1];
    p->scratch_used += tmp->total;
    arena_reset(tmp);
    memset(&nxt, 0, sizeof nxt);
    memset(&c.seen, 0, sizeof c.seen);
    c.tmp = tmp;
    c.p = p;
    c.s = s;
    c.word = w;
    c.next = &nxt;
    c.status = RVG_FAIL;
    c.reached_end = 0;
    for (int i = 0; i < cur.n && c.status != RVG_OK; i++) {
      for (int k = 0; k < s->lk[w].n && c.status != RVG_OK; k++) {
        c.en = s->lk[w].idx[k];
        const rvg_entry *e = &p->x->e[c.en];
        unsigned char *left = arena_alloc(tmp, (size_t)e->nprod + 1);
        if (!left) return RVG_NOMEM;
        memset(left, 1, (size_t)e->nprod);
        qset_clear(&c.seen);
        if (explore(&c, &cur.v[i], left, e->nprod) < 0) return RVG_NOMEM;
        if (p->exhausted) return RVG_FAIL;
      }
    }
    if (c.reached_end) reached_end = 1;
    if (c.status == RVG_OK) return RVG_OK;
    if (p->trace) fprintf(p->trace, "  queue for word %d: %d CSSR copies\n", w + 1, nxt.n);
    if (nxt.n == 0) break;
    cur = nxt;
  }
  return reached_end ? RVG_ENDFAIL : RVG_FAIL;
}

int rvg_parse_run(rvg_parser *p, const rvg_sentence *s)
{
  arena_reset(p->arena);
  arena_reset(p->scratch[0]);
  arena_reset(p->scratch[1]);
  p->scratch_used = 0;
  p->path = NULL;
  p->furthest = &start_event;
  p->unknown = -1;
  p->steps = 0;
  p->exhausted = 0;
  if (s->n == 0) { p->status = RVG_FAIL; p->mem = 0; return p->status; }
  p->status = p->strategy == RVG_QUEUE ? run_queue(p, s) : run_backtrack(p, s);
  /* A sentence that fails with a word only the `new` class took (a word
  ** no entry spells) fails on that word: "fly to the moon" is "fly is not
  ** in lexicon", as without the class. */
  if ((p->status == RVG_FAIL || p->status == RVG_ENDFAIL) && !p->exhausted)
    for (int w = 0; w < s->n; w++)
      if (s->lk[w].n > 0 && p->x->e[s->lk[w].idx[0]].cls == RVG_CLASS_NEW) {
        p->unknown = w;
        p->status = RVG_UNKNOWN;
        break;
      }
  p->mem = p->arena->total + p->scratch_used + p->scratch[0]->total + p->scratch[1]->total;
  return p->status;
}
