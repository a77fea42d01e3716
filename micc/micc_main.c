/*
** micc_main.c: the micc command: options, files, exit status.
**
**   micc [-v] [-l LISTING] [-o OPCODES] [--download PORT] FILE.mic
**   micc --help | --version
**
** Everything that touches the file system lives here and in micc_out.c;
** compiling is micc_compile()'s job.  The outputs are checked and their
** temporary files created before the input is compiled (micc_out.h):
** nothing but a regular file (or a new one) is ever replaced, never the
** input, and each output is written whole or not at all.  The options
** are a table for getopt_long so that later commands (micc --download
** PORT, the CALC issue) add one row and one case.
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
#include "rvg_cli.h"
#include "micc_out.h"

#define MAX_SOURCE (64L * 1024 * 1024)   /* refuse larger inputs */

typedef struct micc_opts {
  const char *input;      /* FILE.mic */
  const char *listing;    /* -l: listing path, "-" = stdout, NULL = default */
  const char *opcodes;    /* -o: opcode path, "-" = stdout, NULL = default */
  int verbose;            /* -v: a summary line on success */
  const char *download;   /* --download: port to write the program to, or NULL */
} micc_opts;

#ifndef RVG_VERSION
#error "RVG_VERSION is the release (VERSION in the top-level Makefile): build with make"
#endif

static const char *const progname = "micc";   /* in every message */

enum { OPT_DOWNLOAD = 256 };   /* long-only options: above every char */

static void usage(FILE *f)
{
  fprintf(f,
    "usage: %s [-v] [-l LISTING] [-o OPCODES] [--download=PORT] FILE.mic\n"
    "       %s --help | --version\n"
    "Compile a MIC program for the Microbot TeachMover.\n"
    "  -l, --listing=FILE  write the listing to FILE (default FILE.lst; - = stdout)\n"
    "  -o, --opcodes=FILE  write the opcodes to FILE (default FILE.opc; - = stdout)\n"
    "  -v, --verbose       say what was written when the program compiles\n"
    "      --download=PORT write the program into the TeachMover on PORT\n"
    "                      (@QWRITE, then @QDUMP to verify; exit 3 if that fails)\n"
    "  -h, --help          show this help\n"
    "  -V, --version       show the version\n"
    "Exit status: 0 compiled, 1 errors in the program (listing written,\n"
    "no opcode file), 2 bad usage, a file that cannot be read or written, or\n"
    "an output refused: not a regular file, the input, or the other output;\n"
    "3 compiled, but the download failed.  See micc(1) and mic(5).\n",
    progname, progname);
}

static int parse_options(int argc, char **argv, micc_opts *o)
{
  static const struct option longopts[] = {
    { "listing", required_argument, NULL, 'l' },
    { "opcodes", required_argument, NULL, 'o' },
    { "verbose", no_argument,       NULL, 'v' },
    { "download", required_argument, NULL, OPT_DOWNLOAD },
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
    case 'h': usage(stdout); return MICC_EXIT_OK;
    case 'V': printf("%s (RVG System) %s\n", progname, RVG_VERSION); return MICC_EXIT_OK;
    default:
      return rvg_cli_bad_option(progname, c, argv, longopts);
    }
  }
  if (optind != argc - 1)
    return rvg_cli_usage_error(progname, "%s", optind >= argc ? "no input file" : "more than one input file");
  o->input = argv[optind];
  if (o->input[0] == '\0') {
    fprintf(stderr, "%s: empty file name\n", progname);
    return MICC_EXIT_USAGE;
  }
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

int main(int argc, char **argv)
{
  micc_opts o;
  micc_result r;
  micc_out lo = MICC_OUT_INIT, oo = MICC_OUT_INIT;
  struct stat in;
  char *src = NULL, *lst = NULL, *opc = NULL;
  size_t len;
  int st, compiled = 0;
  if ((st = parse_options(argc, argv, &o)) >= 0)
    return st;
  if (stat(o.input, &in) != 0) {
    fprintf(stderr, "%s: cannot open %s: %s\n", progname, o.input, strerror(errno));
    return MICC_EXIT_USAGE;
  }
  /* default names go beside the input: only beside a regular file */
  if ((!o.listing || !o.opcodes) && !S_ISREG(in.st_mode)) {
    fprintf(stderr, "%s: %s is %s, not a regular file: name the outputs with -l and -o"
            " rather than writing beside it\n", progname, o.input, micc_out_kind(in.st_mode));
    return MICC_EXIT_USAGE;
  }
  lst = o.listing ? NULL : default_name(o.input, ".lst", ".LST");
  opc = o.opcodes ? NULL : default_name(o.input, ".opc", ".OPC");
  st = MICC_EXIT_USAGE;
  micc_out_signals();
  if ((!o.listing && !lst) || (!o.opcodes && !opc))
    fprintf(stderr, "%s: out of memory\n", progname);
  else if (micc_out_open(&lo, "listing", o.listing ? o.listing : lst, &in, NULL) == 0 &&
           micc_out_open(&oo, "opcodes", o.opcodes ? o.opcodes : opc, &in, &lo) == 0 &&
           (src = read_file(o.input, &len)) != NULL) {
    st = micc_compile(src, len, &r);
    compiled = 1;
    print_diags(o.input, &r.diags);
    if (micc_out_commit(&lo, r.listing.p ? r.listing.p : "", r.listing.n) != 0)
      st = MICC_EXIT_USAGE;
    else if (r.status == MICC_EXIT_OK && micc_out_commit(&oo, r.opcodes.p, r.opcodes.n) != 0)
      st = MICC_EXIT_USAGE;
  }
  micc_out_close(&lo);
  micc_out_close(&oo);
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
  if (st == MICC_EXIT_ERRORS)
    fprintf(stderr, "%s: %s: %d error%s; listing written, no opcode file\n", progname,
            o.input, r.diags.total, r.diags.total == 1 ? "" : "s");
  else if (st == MICC_EXIT_OK && o.verbose)
    fprintf(stderr, "%s: %s: %zu steps; wrote %s and %s\n", progname, o.input,
            r.nsteps, o.listing ? o.listing : lst, o.opcodes ? o.opcodes : opc);
  if (compiled)
    micc_result_free(&r);
  free(src);
  free(lst);
  free(opc);
  return st;
}
