/*
** file.h -- reading and replacing the grammar and lexicon files safely.
*/
#ifndef rvg_file_h
#define rvg_file_h

#include <stddef.h>
#include <stdio.h>

#define RVG_FILE_MAX (16u << 20)     /* largest .syn/.lex read: 16 MiB */

/* Read a regular file of at most RVG_FILE_MAX bytes into a malloc'd
** NUL-terminated buffer; NULL with "path: reason" in err (a FIFO, a
** device or a directory is refused without blocking). */
char *rvg_file_read(const char *path, size_t *len, char *err, size_t errsize);

/* Replace path with what write(f, ctx) prints, atomically: a temporary
** file beside the target (unique name), flushed and synced, given the
** target's permissions, renamed over it.  A symlinked target is written
** through (the link stays a link); a target that exists and is not a
** regular file is refused.  On any failure the target is untouched, the
** temporary is removed, and err says why; returns 0 or -1. */
int rvg_file_replace(const char *path, void (*write)(FILE *f, const void *ctx),
                     const void *ctx, char *err, size_t errsize);

#endif
