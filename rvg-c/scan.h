/*
** scan.h -- token scanner for .syn and .lex files.
**
** Both file formats share one token language: names
** [A-Za-z_][A-Za-z0-9_]*, numbers, single punctuation characters
** (+ - ? . # and, in extended lexicons, any other), and comments from %
** to the end of the line.  The scanner remembers line and column of each
** token so loaders can report "file:line:column: message".
*/
#ifndef rvg_scan_h
#define rvg_scan_h

#include <stddef.h>
#include <stdio.h>

enum rvg_tok_kind {
  RVG_TOK_EOF,                       /* end of input */
  RVG_TOK_NAME,                      /* identifier */
  RVG_TOK_NUMBER,                    /* run of digits (with . or -) */
  RVG_TOK_PUNCT                      /* one punctuation character */
};

typedef struct rvg_scan {
  const char *file;                  /* file name for messages */
  const char *src;                   /* the whole text */
  size_t len;                        /* its length */
  size_t pos;                        /* next unread byte */
  int line, col;                     /* position of pos (1-based) */
  /* the current token */
  enum rvg_tok_kind kind;            /* its kind */
  char text[128];                    /* its text, truncated to fit */
  int tline, tcol;                   /* where it starts */
  char *err;                         /* error buffer */
  size_t errsize;                    /* its size */
  int failed;                        /* an error was reported */
  size_t cstart, cend;               /* the comments just before the token */
} rvg_scan;

/* Start scanning src (len bytes); errors go to err. */
void rvg_scan_init(rvg_scan *s, const char *file, const char *src,
                   size_t len, char *err, size_t errsize);
/* Advance to the next token; returns its kind. */
enum rvg_tok_kind rvg_scan_next(rvg_scan *s);
/* True if the current token is the name or punctuation text t. */
int rvg_scan_is(const rvg_scan *s, const char *t);
/* Report "file:line:col: message" at the current token (first error
** wins); returns 0 so callers can write `return rvg_scan_error(...)`. */
int rvg_scan_error(rvg_scan *s, const char *fmt, ...)
  __attribute__((format(printf, 2, 3)));
/* The comment lines just before the current token (from its first % to
** the end of its last comment line, blank lines kept), malloc'd, or NULL
** when there are none; the loaders keep them so that a save keeps them. */
char *rvg_scan_lead(const rvg_scan *s);
/* Append a kept comment block (and a newline) to f, if there is one. */
void rvg_scan_put_lead(FILE *f, const char *lead);
/* A printable rendering of the current token for messages. */
const char *rvg_scan_what(const rvg_scan *s);
/* Read a whole regular file (bounded, never blocking: file.h) into a
** malloc'd NUL-terminated buffer. */
char *rvg_scan_slurp(const char *path, size_t *len, char *err,
                     size_t errsize);

#endif
