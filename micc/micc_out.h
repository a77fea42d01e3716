/*
** micc_out.h: micc's output files, replaced whole and only where they
** should be.
**
** micc_out_open() decides, before anything is compiled, where an output
** goes and whether it may: "-" is standard output; a symbolic link is
** followed to the file it names, which is replaced while the link stays
** a link (as cp does); the file replaced must be a regular file or not
** exist yet -- never a device, a FIFO, a directory or a socket, never
** the input, never the other output.  It then creates the temporary
** file beside the target (mkstemp, TARGET.XXXXXX), so an unwritable
** directory is found before any work is done.  micc_out_commit() writes
** the data into the temporary, gives it the replaced file's permission
** bits (and owner, where allowed), syncs it and renames it over the
** target; micc_out_close() removes a temporary that was not renamed.
** While a temporary exists, SIGHUP, SIGINT, SIGTERM and SIGPIPE remove it
** before micc dies of the signal (micc_out_signals), so no exit path but
** SIGKILL leaves one behind.
*/
#ifndef micc_out_h
#define micc_out_h

#include <stddef.h>
#include <sys/stat.h>
#include <sys/types.h>

typedef struct micc_out {
  const char *what;     /* "listing", "opcodes" or "page", in messages */
  const char *name;     /* the target as given; "-" = standard output */
  char *path;           /* the file replaced: name with every link resolved */
  char *tmp;            /* the temporary beside path; NULL once renamed or removed */
  int fd;               /* tmp's descriptor, or -1 */
  int slot;             /* tmp's place in the signal handler's list, or -1 */
  int exists;           /* path exists (and is then a regular file) */
  struct stat st;       /* path's status when it exists: mode, owner, identity */
} micc_out;

/* An output with nothing open, safe to pass to micc_out_close. */
#define MICC_OUT_INIT { .fd = -1, .slot = -1 }

/* Remove live temporaries on SIGHUP, SIGINT, SIGTERM, SIGPIPE, then die of
** the signal; a signal ignored when micc started stays ignored. */
void micc_out_signals(void);

/* Check the target NAME of output WHAT and create its temporary.  INPUT
** is the input file's status (the output may not be that file); OTHERS,
** if not NULL, a NULL-terminated list of outputs already opened that
** this one may not share a file with.  Returns 0, or -1 after a message
** naming the file. */
int micc_out_open(micc_out *o, const char *what, const char *name,
                  const struct stat *input, const micc_out *const *others);

/* Write DATA into the temporary and rename it over the target (or write
** it to standard output).  Returns 0, or -1 after a message; the target
** is then as it was. */
int micc_out_commit(micc_out *o, const char *data, size_t len);

/* Remove the temporary if it is still there; release the output. */
void micc_out_close(micc_out *o);

/* "a FIFO", "a directory", ... for a file that is not a regular file. */
const char *micc_out_kind(mode_t mode);

#endif
