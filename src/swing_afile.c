/* swing_afile.c - atomic file replacement (temp + fsync + rename), shared by the header writer
 * and the report writers so a reader never sees half a file and a failure destroys nothing. */
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "swing_afile.h"
#include "swing_status.h"

static void say(char *msg, size_t cap, const char *what, const char *path, const char *why)
{
    if (msg && cap)
        snprintf(msg, cap, "%s '%s'%s%s", what, path, why[0] ? ": " : "", why);
}

int swing_afile_open(swing_afile *a, const char *path, char *msg, size_t cap)
{
    size_t len;
    int fd;
    a->f = 0;
    a->path = path;
    if (!path || !*path) {
        if (msg && cap)
            snprintf(msg, cap, "no output path given");
        return SWING_STATUS_EINVAL;
    }
    len = strlen(path);
    if (len >= SWING_AFILE_MAX_PATH) {
        if (msg && cap)
            snprintf(msg, cap, "output path longer than %d bytes", SWING_AFILE_MAX_PATH - 1);
        return SWING_STATUS_EIO;
    }
    memcpy(a->tmp, path, len);
    memcpy(a->tmp + len, ".tmpXXXXXX", 11);
    fd = mkstemp(a->tmp);
    if (fd < 0) {
        char why[300];
        snprintf(why, sizeof(why), "cannot create a temporary file beside it: %s",
                 strerror(errno));
        say(msg, cap, "cannot write", path, why);
        return SWING_STATUS_EIO;
    }
    (void)fchmod(fd, 0644); /* mkstemp makes 0600; outputs are meant to be read */
    a->f = fdopen(fd, "w");
    if (!a->f) {
        const int e = errno;
        close(fd);
        unlink(a->tmp);
        say(msg, cap, "cannot write", path, strerror(e));
        return SWING_STATUS_EIO;
    }
    return SWING_STATUS_OK;
}

/* Best effort: make the rename itself durable. */
static void sync_dir_of(const char *path)
{
    char dir[SWING_AFILE_MAX_PATH];
    const char *slash = strrchr(path, '/');
    int fd;
    if (!slash) {
        dir[0] = '.';
        dir[1] = '\0';
    } else if (slash == path) {
        dir[0] = '/';
        dir[1] = '\0';
    } else {
        const size_t n = (size_t)(slash - path);
        memcpy(dir, path, n);
        dir[n] = '\0';
    }
    fd = open(dir, O_RDONLY);
    if (fd >= 0) {
        (void)fsync(fd);
        close(fd);
    }
}

int swing_afile_commit(swing_afile *a, int write_errno, char *msg, size_t cap)
{
    int err = write_errno;
    if (!a->f)
        return SWING_STATUS_EINVAL;
    if (!err && ferror(a->f))
        err = EIO;
    if (!err && fflush(a->f) != 0)
        err = errno;
    if (!err && fsync(fileno(a->f)) != 0)
        err = errno;
    if (fclose(a->f) != 0 && !err)
        err = errno;
    a->f = 0;
    if (err) {
        unlink(a->tmp);
        if (msg && cap)
            snprintf(msg, cap, "cannot write '%s' (left unchanged): %s", a->path, strerror(err));
        return SWING_STATUS_EIO;
    }
    if (rename(a->tmp, a->path) != 0) {
        const int e = errno;
        unlink(a->tmp);
        if (msg && cap)
            snprintf(msg, cap, "cannot replace '%s' (left unchanged): %s", a->path, strerror(e));
        return SWING_STATUS_EIO;
    }
    sync_dir_of(a->path);
    return SWING_STATUS_OK;
}
