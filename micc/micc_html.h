/*
** micc_html.h: the replay page of micc --html, built in memory.
**
** One self-contained HTML page that plays a program's steps on the 3-D
** TeachMover: three.js and its OrbitControls (read by the caller, from
** Debian's libjs-three), the renderer prolog/web/cell3d.js and the page
** template micc/replay.html (both built into micc by micc_embed), and the
** program as JSON: the listing, and for each step its pose, words, limit
** status and the arm's links along the motion (tm_links_along), so the
** page computes no kinematics.  The format of the data is in docs/mic.md
** ("The replay page").  No I/O here.
*/
#ifndef micc_html_h
#define micc_html_h

#include <stddef.h>

#include "micc_buf.h"
#include "micc_code.h"

#define MICC_HTML_FRAMES 12   /* frames per motion after its start */

typedef struct micc_html_in {
  const char *source;       /* the input's name, shown in the page */
  const char *kind;         /* "mic" or "opcodes": what the input was */
  const char *version;      /* micc's release */
  const char *listing;      /* the listing text, one row per line */
  size_t listing_len;       /* its length */
  int header;               /* the listing's first row is a header, not line 1 */
  const micc_code *code;    /* the steps */
  const char *three;        /* three.min.js */
  size_t three_len;         /* its length */
  const char *orbit;        /* OrbitControls.js */
  size_t orbit_len;         /* its length */
} micc_html_in;

/* 0 when a script's text cannot go into a <script> element as it is
** (it holds "</script" or "<!--"), else 1. */
int micc_html_inlinable(const char *s, size_t n);

/* Append the page to *out.  Returns 0, or -1 when memory ran out. */
int micc_html_page(const micc_html_in *in, micc_buf *out);

#endif
