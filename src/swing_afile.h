/* swing_afile.h - write a file atomically: a temporary file beside the target (mkstemp), then
 * flush, fsync, close and rename over the target, then fsync the folder. On any failure the
 * temporary file is removed and the target is left exactly as it was. Host library (POSIX). */
#ifndef SWING_AFILE_H
#define SWING_AFILE_H

#include <stddef.h>
#include <stdio.h>

#define SWING_AFILE_MAX_PATH 4096

typedef struct swing_afile {
    FILE *f;                                 /* write here between open and commit */
    const char *path;                        /* the target (caller's string, must outlive) */
    char tmp[SWING_AFILE_MAX_PATH + 16];     /* <path>.tmpXXXXXX */
} swing_afile;

/* Create the temporary file (mode 0644). Returns OK, EINVAL (no path) or EIO, msg filled. */
int swing_afile_open(swing_afile *a, const char *path, char *msg, size_t cap);

/* Finish: write_errno != 0 reports a write error the caller saw (its errno); otherwise the
 * stream's error flag, flush, fsync and close are checked. Then rename over the target.
 * Returns OK or EIO with msg "cannot write '<path>' (left unchanged): <reason>" or, when only
 * the rename failed, "cannot replace '<path>' (left unchanged): <reason>". */
int swing_afile_commit(swing_afile *a, int write_errno, char *msg, size_t cap);

#endif
