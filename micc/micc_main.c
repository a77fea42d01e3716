/*
** micc_main.c: the micc command: options, files, exit status.
**
**   micc [-v] [-l LISTING] [-o OPCODES] [--download PORT] FILE.mic
**   micc --html PAGE.html [--three DIR] [-l LISTING] [-o OPCODES] FILE.mic|FILE.opc
**   micc --help | --version
**
** Everything that touches the file system lives here and in micc_out.c;
** compiling is micc_compile()'s job.  The outputs are checked and their
** temporary files created before the input is compiled (micc_out.h):
** nothing but a regular file (or a new one) is ever replaced, never the
** input, and each output is written whole or not at all.  The options
** are a table for getopt_long so that later commands (micc --download
** PORT, the CALC issue) add one row and one case.  --html writes the
** replay page (micc_html.h) and only the other outputs named; from an
** opcode file (FILE.opc) it writes the page alone.
*/
#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include "download.h"
#include "micc.h"
#include "micc_html.h"
#include "micc_opc.h"
#include "rvg_cli.h"
#include "micc_out.h"

#define MAX_SOURCE (64L * 1024 * 1024)   /* refuse larger inputs */

typedef struct micc_opts {
  const char *input;      /* FILE.mic */
  const char *listing;    /* -l: listing path, "-" = stdout, NULL = default */
  const char *opcodes;    /* -o: opcode path, "-" = stdout, NULL = default */
  int verbose;            /* -v: a summary line on success */
  const char *download;   /* --download: port to write the program to, or NULL */
  const char *html;       /* --html: the replay page's path, or NULL */
  const char *three;      /* --three: libjs-three's directory */
} micc_opts;

#define THREE_DIR "/usr/share/javascript/three"   /* Debian's libjs-three */
#define THREE_MAIN "three.min.js"
#define THREE_ORBIT "examples/js/controls/OrbitControls.js"

#ifndef RVG_VERSION
#error "RVG_VERSION is the release (VERSION in the top-level Makefile): build with make"
#endif

static const char *const progname = "micc";   /* in every message */

enum { OPT_DOWNLOAD = 256, OPT_HTML, OPT_THREE };   /* long-only options: above every char */

static void usage(FILE *f)
{
  fprintf(f,
    "usage: %s [-v] [-l LISTING] [-o OPCODES] [--download=PORT] FILE.mic\n"
    "       %s --html=PAGE [--three=DIR] [-l LISTING] [-o OPCODES] FILE.mic|FILE.opc\n"
    "       %s --help | --version\n"
    "Compile a MIC program for the Microbot TeachMover.\n"
    "  -l, --listing=FILE  write the listing to FILE (default FILE.lst; - = stdout)\n"
    "  -o, --opcodes=FILE  write the opcodes to FILE (default FILE.opc; - = stdout)\n"
    "  -v, --verbose       say what was written when the program compiles\n"
    "      --download=PORT write the program into the TeachMover on PORT\n"
    "                      (@QWRITE, then @QDUMP to verify; exit 3 if that fails)\n"
    "      --html=PAGE     write PAGE, one HTML file that replays the steps on a\n"
    "                      3-D arm (rejected steps marked); only the listing and\n"
    "                      opcodes named by -l and -o are written beside it; the\n"
    "                      input may be an opcode file (FILE.opc)\n"
    "      --three=DIR     where three.min.js and examples/js/controls/\n"
    "                      OrbitControls.js are (default " THREE_DIR ")\n"
    "  -h, --help          show this help\n"
    "  -V, --version       show the version\n"
    "Exit status: 0 compiled, 1 errors in the program (listing written,\n"
    "no opcode file), 2 bad usage, a file that cannot be read or written, or\n"
    "an output refused: not a regular file, the input, or the other output;\n"
    "3 compiled, but the download failed.  With --html, a program whose steps\n"
    "the arm's limits reject exits 1 and its page is written, the steps marked.\n"
    "See micc(1) and mic(5).\n",
    progname, progname, progname);
}

/* FILE.opc (any case): an opcode file, for --html. */
static int is_opcode_file(const char *in)
{
  size_t n = strlen(in);
  return n >= 4 && strcasecmp(in + n - 4, ".opc") == 0;
}

static int parse_options(int argc, char **argv, micc_opts *o)
{
  static const struct option longopts[] = {
    { "listing", required_argument, NULL, 'l' },
    { "opcodes", required_argument, NULL, 'o' },
    { "verbose", no_argument,       NULL, 'v' },
    { "download", required_argument, NULL, OPT_DOWNLOAD },
    { "html",    required_argument, NULL, OPT_HTML },
    { "three",   required_argument, NULL, OPT_THREE },
    { "help",    no_argument,       NULL, 'h' },
    { "version", no_argument,       NULL, 'V' },
    { NULL, 0, NULL, 0 }
  };
  int c;
  memset(o, 0, sizeof *o);
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":l:o:vhV", longopts, NULL)) != -1) {
    switch (c) {
    case 'l': o->listing = optarg; break;
    case 'o': o->opcodes = optarg; break;
    case 'v': o->verbose = 1; break;
    case OPT_DOWNLOAD: o->download = optarg; break;
    case OPT_HTML: o->html = optarg; break;
    case OPT_THREE: o->three = optarg; break;
    case 'h': usage(stdout); return MICC_EXIT_OK;
    case 'V': printf("%s (RVG System) %s\n", progname, RVG_VERSION); return MICC_EXIT_OK;
    default:
      return rvg_cli_bad_option(progname, c, argv, longopts);
    }
  }
  if (optind != argc - 1)
    return rvg_cli_usage_error(progname, "%s", optind >= argc ? "no input file" : "more than one input file");
  o->input = argv[optind];
  if (o->input[0] == '\0' || (o->html && o->html[0] == '\0')) {
    fprintf(stderr, "%s: empty file name\n", progname);
    return MICC_EXIT_USAGE;
  }
  if (o->three && !o->html)
    return rvg_cli_usage_error(progname, "%s", "--three is for --html");
  if (o->three && o->three[0] == '\0') {
    fprintf(stderr, "%s: empty directory name for --three\n", progname);
    return MICC_EXIT_USAGE;
  }
  if (o->html && is_opcode_file(o->input) && (o->listing || o->opcodes || o->download))
    return rvg_cli_usage_error(progname, "%s", "an opcode file is only replayed: -l, -o and "
                               "--download need a MIC program");
  if (!o->three)
    o->three = THREE_DIR;
  return -1;
}

/* FILE.mic -> FILE.lst: the extension replaced (same case), or added. */
static char *default_name(const char *in, const char *ext_lower, const char *ext_upper)
{
  size_t n = strlen(in), base = n;
  const char *ext = ext_lower;
  char *out;
  if (n >= 4 && strcasecmp(in + n - 4, ".mic") == 0 && strchr(in + n - 4, '/') == NULL) {
    base = n - 4;
    if (strcmp(in + n - 3, "MIC") == 0)
      ext = ext_upper;
  }
  out = malloc(base + strlen(ext) + 1);
  if (out == NULL)
    return NULL;
  memcpy(out, in, base);
  strcpy(out + base, ext);
  return out;
}

/* Read a whole file; NULL (and a message) on failure. */
static char *read_file(const char *path, size_t *len)
{
  FILE *f = fopen(path, "rb");
  char *buf = NULL;
  size_t n = 0, cap = 0;
  if (f == NULL) {
    fprintf(stderr, "%s: cannot open %s: %s\n", progname, path, strerror(errno));
    return NULL;
  }
  for (;;) {
    size_t got;
    if (n == cap) {
      char *p;
      cap = cap ? cap * 2 : 65536;
      if ((long)cap > MAX_SOURCE + 1) {
        fprintf(stderr, "%s: %s: file too large (over %ld bytes)\n", progname, path,
                MAX_SOURCE);
        goto fail;
      }
      if ((p = realloc(buf, cap)) == NULL) {
        fprintf(stderr, "%s: %s: out of memory\n", progname, path);
        goto fail;
      }
      buf = p;
    }
    got = fread(buf + n, 1, cap - n, f);
    n += got;
    if (got == 0) {
      if (ferror(f)) {
        fprintf(stderr, "%s: cannot read %s: %s\n", progname, path, strerror(errno));
        goto fail;
      }
      break;
    }
  }
  fclose(f);
  *len = n;
  return buf;
fail:
  fclose(f);
  free(buf);
  return NULL;
}

/* Errors in line order, as the listing shows them. */
static void print_diags(const char *file, const micc_diags *ds)
{
  int i, order[MICC_DIAG_MAX + 1];
  micc_diag_order(ds, order);
  for (i = 0; i < ds->n; i++) {
    const micc_diag1 *d = &ds->d[order[i]];
    if (d->line > 0)
      fprintf(stderr, "%s:%d:%d: %s error: %s\n", file, d->line, d->col,
              micc_kind_name(d->kind), d->msg);
    else
      fprintf(stderr, "%s: %s error: %s\n", file, micc_kind_name(d->kind), d->msg);
  }
  if (ds->total > ds->n)
    fprintf(stderr, "%s: %d more errors not shown\n", file, ds->total - ds->n);
}

/* Read one of libjs-three's scripts for the page: DIR/REL.  NULL after a
** message naming the path and the package, or saying why it cannot be
** inlined. */
static char *read_three(const char *dir, const char *rel, size_t *len)
{
  size_t n = strlen(dir) + strlen(rel) + 2;
  char *path = malloc(n), *text = NULL;
  FILE *f;
  if (path == NULL) {
    fprintf(stderr, "%s: out of memory\n", progname);
    return NULL;
  }
  snprintf(path, n, "%s/%s", dir, rel);
  if ((f = fopen(path, "rb")) == NULL) {
    fprintf(stderr, "%s: cannot read %s: %s (three.js comes from Debian's libjs-three;"
            " or name its directory with --three=DIR)\n", progname, path, strerror(errno));
  } else {
    fclose(f);
    if ((text = read_file(path, len)) != NULL && !micc_html_inlinable(text, *len)) {
      fprintf(stderr, "%s: %s holds </script or <!--: it cannot be inlined in the page\n",
              progname, path);
      free(text);
      text = NULL;
    }
  }
  free(path);
  return text;
}

/* The replay page of the steps in *code with LISTING, into ho. */
static int write_page(const micc_opts *o, micc_out *ho, const char *kind, const char *listing,
                      size_t listing_len, int header, const micc_code *code,
                      const char *three, size_t three_len, const char *orbit, size_t orbit_len)
{
  micc_buf page;
  micc_html_in in;
  int rc = 0;
  in.source = o->input;
  in.kind = kind;
  in.version = RVG_VERSION;
  in.listing = listing;
  in.listing_len = listing_len;
  in.header = header;
  in.code = code;
  in.three = three;
  in.three_len = three_len;
  in.orbit = orbit;
  in.orbit_len = orbit_len;
  micc_buf_init(&page);
  if (code->n == 0) {
    fprintf(stderr, "%s: %s: no steps to replay; no page written\n", progname, o->input);
    rc = -1;
  } else if (micc_html_page(&in, &page) != 0) {
    fprintf(stderr, "%s: out of memory building the page\n", progname);
    rc = -1;
  } else if (micc_out_commit(ho, page.p, page.n) != 0) {
    rc = -1;
  }
  micc_buf_free(&page);
  return rc;
}

/* Count the steps the page marks as rejected. */
static size_t rejected(const micc_code *c)
{
  size_t i, k = 0;
  for (i = 0; i < c->n; i++)
    k += !c->s[i].placed || c->s[i].st != TM_OK || i >= TM_MEM_STEPS;
  return k;
}

int main(int argc, char **argv)
{
  micc_opts o;
  micc_result r;
  micc_out lo = MICC_OUT_INIT, oo = MICC_OUT_INIT, ho = MICC_OUT_INIT;
  const micc_out *others[3] = { NULL, NULL, NULL };
  struct stat in;
  char *src = NULL, *lst = NULL, *opc = NULL, *three = NULL, *orbit = NULL;
  size_t len, three_len = 0, orbit_len = 0;
  int st, compiled = 0, opc_in, want_lst, want_opc, ready = 1, page_ok = 0;
  if ((st = parse_options(argc, argv, &o)) >= 0)
    return st;
  if (stat(o.input, &in) != 0) {
    fprintf(stderr, "%s: cannot open %s: %s\n", progname, o.input, strerror(errno));
    return MICC_EXIT_USAGE;
  }
  opc_in = o.html && is_opcode_file(o.input);
  want_lst = !o.html || o.listing;
  want_opc = !opc_in && (!o.html || o.opcodes);
  /* default names go beside the input: only beside a regular file */
  if (((want_lst && !o.listing) || (want_opc && !o.opcodes)) && !S_ISREG(in.st_mode)) {
    fprintf(stderr, "%s: %s is %s, not a regular file: name the outputs with -l and -o"
            " rather than writing beside it\n", progname, o.input, micc_out_kind(in.st_mode));
    return MICC_EXIT_USAGE;
  }
  lst = want_lst && !o.listing ? default_name(o.input, ".lst", ".LST") : NULL;
  opc = want_opc && !o.opcodes ? default_name(o.input, ".opc", ".OPC") : NULL;
  st = MICC_EXIT_USAGE;
  micc_out_signals();
  if ((want_lst && !o.listing && !lst) || (want_opc && !o.opcodes && !opc)) {
    fprintf(stderr, "%s: out of memory\n", progname);
    ready = 0;
  }
  if (ready && want_lst) {
    ready = micc_out_open(&lo, "listing", o.listing ? o.listing : lst, &in, NULL) == 0;
    others[0] = &lo;
  }
  if (ready && want_opc) {
    ready = micc_out_open(&oo, "opcodes", o.opcodes ? o.opcodes : opc, &in, others) == 0;
    others[others[0] ? 1 : 0] = &oo;
  }
  if (ready && o.html)
    ready = micc_out_open(&ho, "page", o.html, &in, others) == 0 &&
            (three = read_three(o.three, THREE_MAIN, &three_len)) != NULL &&
            (orbit = read_three(o.three, THREE_ORBIT, &orbit_len)) != NULL;
  if (ready && (src = read_file(o.input, &len)) != NULL && opc_in) {
    micc_code code;
    micc_diags ds;
    micc_code_init(&code);
    micc_diag_init(&ds);
    micc_opc_read(src, len, &code, &ds);
    print_diags(o.input, &ds);
    if (ds.total > 0) {
      fprintf(stderr, "%s: %s: %d error%s in the opcode file; no page written\n", progname,
              o.input, ds.total, ds.total == 1 ? "" : "s");
      st = MICC_EXIT_ERRORS;
    } else if (write_page(&o, &ho, "opcodes", src, len, 0, &code, three, three_len, orbit,
                          orbit_len) == 0) {
      st = rejected(&code) ? MICC_EXIT_ERRORS : MICC_EXIT_OK;
      page_ok = 1;
      if (st == MICC_EXIT_ERRORS)
        fprintf(stderr, "%s: %s: %zu step%s the arm's limits reject; page written, the steps"
                " marked\n", progname, o.input, rejected(&code), rejected(&code) == 1 ? "" : "s");
      else if (o.verbose)
        fprintf(stderr, "%s: %s: %zu steps; wrote %s\n", progname, o.input, code.n, o.html);
    }
    micc_code_free(&code);
  } else if (src != NULL) {
    st = micc_compile(src, len, &r);
    compiled = 1;
    print_diags(o.input, &r.diags);
    if (want_lst && micc_out_commit(&lo, r.listing.p ? r.listing.p : "", r.listing.n) != 0)
      st = MICC_EXIT_USAGE;
    else if (want_opc && r.status == MICC_EXIT_OK &&
             micc_out_commit(&oo, r.opcodes.p, r.opcodes.n) != 0)
      st = MICC_EXIT_USAGE;
    else if (o.html) {
      if (write_page(&o, &ho, "mic", r.listing.p ? r.listing.p : "", r.listing.n, 1, &r.code,
                     three, three_len, orbit, orbit_len) == 0)
        page_ok = 1;
      else
        st = MICC_EXIT_USAGE;
    }
  }
  micc_out_close(&lo);
  micc_out_close(&oo);
  micc_out_close(&ho);
  if (st == MICC_EXIT_OK && o.download) {
    char err[512];
    if (micc_download(o.download, r.opcodes.p, r.opcodes.n, 1, err, sizeof err) < 0) {
      fprintf(stderr, "%s: download failed: %s\n", progname, err);
      st = MICC_EXIT_DOWNLOAD;
    } else {
      fprintf(stderr, "%s: %s: downloaded to %s and verified\n", progname, o.input,
              o.download);
    }
  }
  if (compiled && st == MICC_EXIT_ERRORS && page_ok)
    fprintf(stderr, "%s: %s: %d error%s; page written (%zu step%s marked rejected), no opcode"
            " file\n", progname, o.input, r.diags.total, r.diags.total == 1 ? "" : "s",
            rejected(&r.code), rejected(&r.code) == 1 ? "" : "s");
  else if (compiled && st == MICC_EXIT_ERRORS)
    fprintf(stderr, "%s: %s: %d error%s; listing written, no opcode file\n", progname,
            o.input, r.diags.total, r.diags.total == 1 ? "" : "s");
  else if (compiled && st == MICC_EXIT_OK && o.verbose && o.html)
    fprintf(stderr, "%s: %s: %zu steps; wrote %s\n", progname, o.input, r.nsteps, o.html);
  else if (compiled && st == MICC_EXIT_OK && o.verbose)
    fprintf(stderr, "%s: %s: %zu steps; wrote %s and %s\n", progname, o.input,
            r.nsteps, o.listing ? o.listing : lst, o.opcodes ? o.opcodes : opc);
  if (compiled)
    micc_result_free(&r);
  free(src);
  free(lst);
  free(opc);
  free(three);
  free(orbit);
  return st;
}
