/*
** edit.c -- the Editor subsystem: change a grammar and lexicon, try, save.
**
** The thesis's Editor (4.1.2) lets the grammar writer add and delete
** syntactic productions and lexical entries, add or delete a feature
** column throughout the grammar and lexicon, try the result on
** sentences with the Parser, and save it or not.  This editor keeps the
** grammar and lexicon as canonical text (one production or entry per
** line, every vector item spelled out, macros expanded, the comment lines
** before each production, entry and section kept), applies each
** command to the text and reloads both files through the ordinary
** loaders, so an edit that would leave a broken grammar is refused with
** the loader's own file:line:column message and nothing changes.
*/
#include <ctype.h>
#include <stdio.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <editline/readline.h>
#include "parse.h"
#include "shell.h"

typedef struct editor {
  char *syn;                         /* canonical grammar text */
  char *lex;                         /* canonical lexicon text */
  rvg_grammar *g;                    /* loaded from syn */
  rvg_lexicon *x;                    /* loaded from lex */
  const char *synpath, *lexpath;     /* where save writes */
  int strategy;                      /* for try */
  int modified;                      /* unsaved changes */
  int tty;                           /* prompts go to a terminal */
} editor;

static char *print_syn(const rvg_grammar *g)
{
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  if (!f) return NULL;
  rvg_syn_print(g, f);
  fclose(f);
  return buf;
}

static char *print_lex(const rvg_lexicon *x)
{
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  if (!f) return NULL;
  rvg_lex_print(x, f);
  fclose(f);
  return buf;
}

/* Load new texts; on success they replace the editor's (taking
** ownership), else a message is printed and the old state stays. */
static int commit(editor *E, char *syn, char *lex)
{
  char err[1024];
  rvg_grammar *g = rvg_syn_parse("grammar", syn, strlen(syn), err, sizeof err);
  if (!g) { printf("refused: %s\n", err); free(syn); free(lex); return -1; }
  rvg_lexicon *x = rvg_lex_parse(g, "lexicon", lex, strlen(lex), err, sizeof err);
  if (!x) { printf("refused: %s\n", err); rvg_syn_free(g); free(syn); free(lex); return -1; }
  rvg_lex_free(E->x);
  rvg_syn_free(E->g);
  free(E->syn);
  free(E->lex);
  E->g = g; E->x = x;
  /* store the canonical form of what loaded */
  E->syn = print_syn(g);
  E->lex = print_lex(x);
  free(syn);
  free(lex);
  return 0;
}

/* Apply fn to every line of text; fn returns a malloc'd replacement line
** (without newline), NULL to drop the line. */
static char *map_lines(const char *text, char *(*fn)(const char *line, const char *arg, const char *arg2),
                       const char *arg, const char *arg2)
{
  char *out = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&out, &len);
  if (!f) return NULL;
  const char *p = text;
  while (*p) {
    const char *nl = strchr(p, '\n');
    size_t n = nl ? (size_t)(nl - p) : strlen(p);
    char *line = strndup(p, n);
    char *r = !line ? NULL : line[0] == '%' ? strdup(line) : fn(line, arg, arg2);   /* comments stay */
    if (r) { fprintf(f, "%s\n", r); free(r); }
    free(line);
    p += n + (nl ? 1 : 0);
  }
  fclose(f);
  return out;
}

/* Remove whole tokens t (+t, -t, ?t when sign is set) from a line. */
static char *drop_tokens(const char *line, const char *t, int signs)
{
  char *out = malloc(strlen(line) + 1), *o = out;
  const char *p = line;
  if (!out) return NULL;
  while (*p) {
    while (*p == ' ') p++;
    const char *s = p;
    while (*p && *p != ' ') p++;
    size_t n = (size_t)(p - s);
    if (!n) break;
    int drop = 0;
    if (n == strlen(t) && !strncmp(s, t, n) && !signs) drop = 1;
    if (signs && n == strlen(t) + 1 && strchr("+-?", s[0]) && !strncmp(s + 1, t, n - 1)) drop = 1;
    if (!drop) { if (o != out) *o++ = ' '; memcpy(o, s, n); o += n; }
  }
  *o = '\0';
  return out;
}

static char *first_word_is(const char *line, const char *w)
{
  size_t n = strlen(w);
  return !strncmp(line, w, n) && (line[n] == ' ' || !line[n]) ? (char *)line : NULL;
}

/* line filters */
static char *f_del_feature(const char *line, const char *feat, const char *kw)
{
  if (first_word_is(line, kw)) return drop_tokens(line, feat, 0);
  return drop_tokens(line, feat, 1);
}

static char *f_add_feature(const char *line, const char *feat, const char *kw)
{
  if (!first_word_is(line, kw)) return strdup(line);
  size_t n = strlen(line) + strlen(feat) + 2;
  char *r = malloc(n);
  if (r) snprintf(r, n, "%s %s", line, feat);
  return r;
}

static char *f_del_prod(const char *line, const char *name, const char *unused)
{
  (void)unused;
  char pre[160];
  snprintf(pre, sizeof pre, "p %s ", name);
  if (!strncmp(line, pre, strlen(pre))) return NULL;
  return strdup(line);
}

static char *f_lex_drop_prod(const char *line, const char *name, const char *unused)
{
  (void)unused;
  if (strncmp(line, "e ", 2) && strncmp(line, "class ", 6)) return strdup(line);
  /* drop the item NAME after "cat" and before sem/attr/morph */
  char *r = malloc(strlen(line) + 1), *o = r;
  if (!r) return NULL;
  const char *p = line;
  int tok = 0, items = 0;
  while (*p) {
    while (*p == ' ') p++;
    const char *s = p;
    while (*p && *p != ' ') p++;
    size_t n = (size_t)(p - s);
    if (!n) break;
    tok++;
    if (items && (!strncmp(s, "sem", n) || !strncmp(s, "attr", n) || !strncmp(s, "morph", n))) items = 0;
    int drop = items && n == strlen(name) && !strncmp(s, name, n);
    if (!strncmp(s, "cat", n) && n == 3) items = 1;
    if (!drop) { if (o != r) *o++ = ' '; memcpy(o, s, n); o += n; }
  }
  *o = '\0';
  return r;
}

static char *f_del_entry(const char *line, const char *word, const char *nth)
{
  static int count;
  if (!line) { count = 0; return NULL; }
  char pre[160];
  snprintf(pre, sizeof pre, "e %s ", word);
  if (!strncmp(line, pre, strlen(pre))) {
    count++;
    if (!nth || atoi(nth) == count) return NULL;
  }
  return strdup(line);
}

static char *insert_before(const char *text, const char *marker, const char *add)
{
  const char *at = strstr(text, marker);
  size_t n = strlen(text) + strlen(add) + 2;
  char *r = malloc(n);
  if (!r) return NULL;
  if (!at) { snprintf(r, n, "%s%s\n", text, add); return r; }
  snprintf(r, n, "%.*s%s\n%s", (int)(at - text), text, add, at);
  return r;
}

static void help(void)
{
  printf("commands:\n"
         "  productions                 list the productions\n"
         "  entries [WORD]              list lexical entries (of WORD)\n"
         "  features                    list the syntactic and semantic features\n"
         "  add p NAME cond ... change ... [action ...]   add a production\n"
         "  delete p NAME               delete a production (and its uses)\n"
         "  add e WORD cat ITEM ...     add a lexical entry\n"
         "  delete e WORD [N]           delete WORD's entries (or the Nth)\n"
         "  add feature NAME            add a syntactic feature column (all ?)\n"
         "  delete feature NAME         delete it from every vector\n"
         "  add semantic NAME           add a semantic feature column\n"
         "  delete semantic NAME        delete it from every entry\n"
         "  try SENTENCE                parse with the edited grammar\n"
         "  save [G.syn G.lex]          write the files\n"
         "  quit                        leave (asks to save changes)\n");
}

static void list_grep(const char *text, const char *prefix)
{
  size_t n = strlen(prefix);
  for (const char *p = text; *p;) {
    const char *nl = strchr(p, '\n');
    size_t len = nl ? (size_t)(nl - p) : strlen(p);
    if (!strncmp(p, prefix, n)) printf("%.*s\n", (int)len, p);
    p += len + (nl ? 1 : 0);
  }
}

static int save(editor *E, const char *syn, const char *lex)
{
  char err[PATH_MAX + 256];
  if (rvg_syn_write(E->g, syn, err, sizeof err) < 0 || rvg_lex_write(E->x, lex, err, sizeof err) < 0) {
    printf("cannot save: %s\n", err);
    return -1;
  }
  printf("saved %s and %s\n", syn, lex);
  E->modified = 0;
  return 0;
}

static void try_sentence(editor *E, const char *text)
{
  rvg_parser p;
  rvg_sentence s;
  if (rvg_parse_init(&p, E->g, E->x, E->strategy) < 0) return;
  if (rvg_sentence_split(&s, E->x, text) == 0) {
    rvg_parse_run(&p, &s);
    rvg_parse_write(&p, &s, stdout);
    putchar('\n');
  }
  rvg_sentence_free(&s);
  rvg_parse_free(&p);
}

static void command(editor *E, char *line)
{
  char *c = line;
  while (isspace((unsigned char)*c)) c++;
  char *end = c + strlen(c);
  while (end > c && isspace((unsigned char)end[-1])) *--end = '\0';
  if (!*c) return;
  char w1[64] = "", w2[64] = "", w3[64] = "", w4[64] = "";
  sscanf(c, "%63s %63s %63s %63s", w1, w2, w3, w4);
  if (!strcmp(w1, "help") || !strcmp(w1, "?")) { help(); return; }
  if (!strcmp(w1, "productions")) { list_grep(E->syn, "p "); return; }
  if (!strcmp(w1, "entries")) {
    if (w2[0]) { char pre[80]; snprintf(pre, sizeof pre, "e %s ", w2); list_grep(E->lex, pre); }
    else { list_grep(E->lex, "e "); list_grep(E->lex, "class "); }
    return;
  }
  if (!strcmp(w1, "features")) { list_grep(E->syn, "ordering_features"); list_grep(E->lex, "semantic_features"); return; }
  if (!strcmp(w1, "try")) { try_sentence(E, c + 3); return; }
  if (!strcmp(w1, "save")) {
    if (w2[0] && w3[0]) save(E, w2, w3); else save(E, E->synpath, E->lexpath);
    return;
  }
  char *ns = NULL, *nl = NULL;
  if (!strcmp(w1, "add") && !strcmp(w2, "p")) {
    ns = insert_before(E->syn, "initfinal ", c + 4);
    nl = strdup(E->lex);
  } else if (!strcmp(w1, "add") && !strcmp(w2, "e")) {
    ns = strdup(E->syn);
    size_t n = strlen(E->lex) + strlen(c) + 2;
    nl = malloc(n);
    if (nl) snprintf(nl, n, "%s%s\n", E->lex, c + 4);
  } else if (!strcmp(w1, "delete") && !strcmp(w2, "p") && w3[0]) {
    if (rvg_syn_find(E->g, w3) < 0) { printf("no production %s\n", w3); return; }
    ns = map_lines(E->syn, f_del_prod, w3, NULL);
    nl = map_lines(E->lex, f_lex_drop_prod, w3, NULL);
  } else if (!strcmp(w1, "delete") && !strcmp(w2, "e") && w3[0]) {
    f_del_entry(NULL, NULL, NULL);
    ns = strdup(E->syn);
    nl = map_lines(E->lex, f_del_entry, w3, w4[0] ? w4 : NULL);
  } else if ((!strcmp(w1, "add") || !strcmp(w1, "delete")) && (!strcmp(w2, "feature") || !strcmp(w2, "semantic")) && w3[0]) {
    int sem = !strcmp(w2, "semantic");
    const char *kw = sem ? "semantic_features" : "ordering_features";
    int known = -1;
    if (sem) { for (int i = 0; i < E->x->nsem; i++) if (!strcmp(E->x->sem[i], w3)) known = i; }
    else known = rvg_syn_feature(E->g, w3);
    if (!strcmp(w1, "delete") && known < 0) { printf("no %s feature %s\n", sem ? "semantic" : "syntactic", w3); return; }
    if (!strcmp(w1, "add") && known >= 0) { printf("feature %s exists already\n", w3); return; }
    const char *text = sem ? E->lex : E->syn;
    if (sem && !strstr(E->lex, "semantic_features") && !strcmp(w1, "add")) {
      size_t n = strlen(E->lex) + strlen(w3) + 32;
      char *t = malloc(n);
      if (t) snprintf(t, n, "semantic_features %s\n%s", w3, E->lex);
      ns = strdup(E->syn);
      nl = t;
    } else {
      char *r = map_lines(text, !strcmp(w1, "add") ? f_add_feature : f_del_feature, w3, kw);
      if (sem) { ns = strdup(E->syn); nl = r; }
      else { ns = r; nl = strdup(E->lex); }
    }
  } else {
    printf("unknown command (try help)\n");
    return;
  }
  if (!ns || !nl) { free(ns); free(nl); printf("out of memory\n"); return; }
  if (commit(E, ns, nl) == 0) { E->modified = 1; printf("ok\n"); }
}

int rvg_shell_edit(const rvg_options *o)
{
  editor E;
  char gb[4096], lb[4096], err[1024];
  memset(&E, 0, sizeof E);
  E.synpath = o->grammar ? o->grammar : rvg_shell_datafile(o->argv0, "lexicon/robot.syn", gb, sizeof gb);
  E.lexpath = o->lexicon ? o->lexicon : rvg_shell_datafile(o->argv0, "lexicon/robot.lex", lb, sizeof lb);
  E.strategy = o->strategy;
  E.tty = isatty(0);
  E.g = rvg_syn_load(E.synpath, err, sizeof err);
  if (!E.g) { fprintf(stderr, "rvg edit: %s\n", err); return 1; }
  E.x = rvg_lex_load(E.g, E.lexpath, err, sizeof err);
  if (!E.x) { fprintf(stderr, "rvg edit: %s\n", err); rvg_syn_free(E.g); return 1; }
  E.syn = print_syn(E.g);
  E.lex = print_lex(E.x);
  printf("RVG Editor: %s, %s (%d productions, %d entries). Type help.\n",
         E.synpath, E.lexpath, E.g->nprod, E.x->n);
  for (;;) {
    char *line = NULL;
    if (E.tty) line = readline("edit> ");
    else {
      size_t cap = 0;
      if (getline(&line, &cap, stdin) < 0) { free(line); line = NULL; }
    }
    if (!line) break;
    if (E.tty && *line) add_history(line);
    char w[16] = "";
    sscanf(line, "%15s", w);
    if (!strcmp(w, "quit") || !strcmp(w, "exit")) { free(line); break; }
    command(&E, line);
    free(line);
    fflush(stdout);
  }
  if (E.modified) {
    printf("Save the changes to %s and %s (y or n)? ", E.synpath, E.lexpath);
    fflush(stdout);
    char *ans = NULL;
    size_t cap = 0;
    if (E.tty) ans = readline("");
    else if (getline(&ans, &cap, stdin) < 0) { free(ans); ans = NULL; }
    if (ans && (ans[0] == 'y' || ans[0] == 'Y')) save(&E, E.synpath, E.lexpath);
    else printf("\nchanges not saved\n");
    free(ans);
  }
  rvg_lex_free(E.x);
  rvg_syn_free(E.g);
  free(E.syn);
  free(E.lex);
  return 0;
}
