/*
** file.c -- reading and replacing the grammar and lexicon files safely.
**
** The loaders read whole files; a path that names a FIFO would block
** forever and /dev/zero would never end, so only regular files are read,
** up to a size limit that a message names.  The Editor's save used to
** truncate robot.syn in place: a full disk left it empty and rvg would not
** start.  Saving now writes a unique temporary file beside the target,
** syncs it and renames it over the target, so the old file stays whole
** until the new one is complete; a symlink stays a symlink (the file it
** points to is replaced, as cp does) and a device is never replaced.
*/
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "file.h"

char *rvg_file_read(const char *path, size_t *len, char *err, size_t errsize)
{
  int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) { snprintf(err, errsize, "%s: %s", path, strerror(errno)); return NULL; }
  struct stat st;
  if (fstat(fd, &st) < 0) {
    snprintf(err, errsize, "%s: %s", path, strerror(errno));
    close(fd);
    return NULL;
  }
  if (!S_ISREG(st.st_mode)) {
    snprintf(err, errsize, "%s: %s", path, S_ISDIR(st.st_mode) ? "is a directory" : "is not a regular file");
    close(fd);
    return NULL;
  }
  if ((unsigned long long)st.st_size > RVG_FILE_MAX) {
    snprintf(err, errsize, "%s: larger than %u MiB, the limit for grammar and lexicon files",
             path, RVG_FILE_MAX >> 20);
    close(fd);
    return NULL;
  }
  size_t cap = (size_t)st.st_size + 1, n = 0;
  char *buf = malloc(cap);
  if (!buf) { snprintf(err, errsize, "%s: out of memory", path); close(fd); return NULL; }
  for (;;) {                          /* the file may grow while we read */
    if (n + 1 >= cap) {
      if (cap > RVG_FILE_MAX) {
        snprintf(err, errsize, "%s: larger than %u MiB, the limit for grammar and lexicon files",
                 path, RVG_FILE_MAX >> 20);
        free(buf); close(fd);
        return NULL;
      }
      char *nb = realloc(buf, cap * 2);
      if (!nb) { snprintf(err, errsize, "%s: out of memory", path); free(buf); close(fd); return NULL; }
      buf = nb; cap *= 2;
    }
    ssize_t r = read(fd, buf + n, cap - n - 1);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) { snprintf(err, errsize, "%s: %s", path, strerror(errno)); free(buf); close(fd); return NULL; }
    if (r == 0) break;
    n += (size_t)r;
  }
  close(fd);
  buf[n] = '\0';
  *len = n;
  return buf;
}

int rvg_file_replace(const char *path, void (*write)(FILE *f, const void *ctx),
                     const void *ctx, char *err, size_t errsize)
{
  char target[PATH_MAX];
  struct stat st;
  mode_t mode = 0644;
  if (lstat(path, &st) == 0 && S_ISLNK(st.st_mode)) {     /* write through the link */
    if (!realpath(path, target)) {
      snprintf(err, errsize, "%s: a symlink to nowhere (%s)", path, strerror(errno));
      return -1;
    }
  } else if (snprintf(target, sizeof target, "%s", path) >= (int)sizeof target) {
    snprintf(err, errsize, "%s: path too long", path);
    return -1;
  }
  if (stat(target, &st) == 0) {
    if (!S_ISREG(st.st_mode)) {
      snprintf(err, errsize, "%s: %s; not replaced", path, S_ISDIR(st.st_mode) ? "is a directory" : "is not a regular file");
      return -1;
    }
    mode = st.st_mode & 07777;
  } else if (errno != ENOENT) {
    snprintf(err, errsize, "%s: %s", path, strerror(errno));
    return -1;
  }
  char tmp[PATH_MAX + 16];
  if (snprintf(tmp, sizeof tmp, "%s.XXXXXX", target) >= (int)sizeof tmp) {
    snprintf(err, errsize, "%s: path too long", path);
    return -1;
  }
  int fd = mkstemp(tmp);
  if (fd < 0) { snprintf(err, errsize, "%s: cannot create a temporary file beside it: %s", path, strerror(errno)); return -1; }
  FILE *f = fdopen(fd, "w");
  if (!f) { snprintf(err, errsize, "%s: %s", path, strerror(errno)); close(fd); unlink(tmp); return -1; }
  write(f, ctx);
  int bad = fflush(f) != 0 || ferror(f) || fsync(fd) != 0 || fchmod(fd, mode) != 0;
  int saved = errno;
  if (fclose(f) != 0 && !bad) { bad = 1; saved = errno; }
  if (!bad && rename(tmp, target) != 0) { bad = 1; saved = errno; }
  if (bad) {
    unlink(tmp);
    snprintf(err, errsize, "%s: %s; the file is unchanged", path, strerror(saved ? saved : EIO));
    return -1;
  }
  return 0;
}
