/* out_file.c: see out_file.h. */
#define _XOPEN_SOURCE 700   /* realpath, fdopen, ftruncate */
#include "out_file.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "message.h"

void ws_out_file_init(ws_out_file *f, const char *option, const char *path)
{
    memset(f, 0, sizeof *f);
    f->option = option;
    f->path = path;
    f->fd = -1;
}

static const char *kind(mode_t mode)
{
    return S_ISDIR(mode) ? "a folder" : S_ISFIFO(mode) ? "a FIFO" : S_ISSOCK(mode) ? "a socket"
           : S_ISBLK(mode) ? "a block device" : "not a regular file";
}

/* A new file's resolved path: its folder's realpath and its name. */
static int resolve_new(ws_out_file *f, const char *path, char *err, size_t errlen)
{
    char folder[PATH_MAX], real[PATH_MAX];
    const char *slash = strrchr(path, '/'), *name = slash ? slash + 1 : path;
    if (*name == '\0' || (size_t)(name - path) >= sizeof folder)
        return ws_message(err, errlen, "%s %s: not a file name", f->option, f->path);
    if (slash == path)
        strcpy(folder, "/");
    else if (slash)
        memcpy(folder, path, (size_t)(slash - path)), folder[slash - path] = '\0';
    else
        strcpy(folder, ".");
    if (!realpath(folder, real))
        return ws_message(err, errlen, "%s %s: cannot open: %s (folder %s)", f->option, f->path,
                          strerror(errno), folder);
    if ((size_t)snprintf(f->resolved, sizeof f->resolved, "%s/%s", real, name) >= sizeof f->resolved)
        return ws_message(err, errlen, "%s %s: path too long", f->option, f->path);
    return 0;
}

/* What f names: its device and inode, or, for a file not yet made, its
 * resolved path (through a dangling symbolic link: its target's). */
static int identify(ws_out_file *f, char *err, size_t errlen)
{
    struct stat st;
    char link[PATH_MAX], target[2 * PATH_MAX];
    ssize_t k;
    if (stat(f->path, &st) == 0) {
        if (!S_ISREG(st.st_mode) && !S_ISCHR(st.st_mode))
            return ws_message(err, errlen, "%s %s: %s, not a file that can take rows", f->option, f->path,
                              kind(st.st_mode));
        f->exists = 1;
        f->regular = S_ISREG(st.st_mode);
        f->dev = (unsigned long long)st.st_dev;
        f->ino = (unsigned long long)st.st_ino;
        return 0;
    }
    if (errno != ENOENT)
        return ws_message(err, errlen, "%s %s: %s", f->option, f->path, strerror(errno));
    f->regular = 1;
    if (lstat(f->path, &st) || !S_ISLNK(st.st_mode))
        return resolve_new(f, f->path, err, errlen);
    /* One level of link: a chain of dangling links is not worth more. */
    k = readlink(f->path, link, sizeof link - 1);
    if (k <= 0)
        return ws_message(err, errlen, "%s %s: cannot open: %s", f->option, f->path, strerror(errno));
    link[k] = '\0';
    if (link[0] == '/' || !strrchr(f->path, '/'))
        memcpy(target, link, (size_t)k + 1);
    else if ((size_t)snprintf(target, sizeof target, "%.*s/%s", (int)(strrchr(f->path, '/') - f->path),
                              f->path, link) >= sizeof target)
        return ws_message(err, errlen, "%s %s: path too long", f->option, f->path);
    f->through_link = 1;
    return resolve_new(f, target, err, errlen);
}

/* Character devices (/dev/null) may take several outputs. */
static int same(const ws_out_file *a, const ws_out_file *b)
{
    if (a->exists != b->exists)
        return 0;
    if (a->exists)
        return a->regular && a->dev == b->dev && a->ino == b->ino;
    return strcmp(a->resolved, b->resolved) == 0;
}

int ws_out_file_check(ws_out_file out[], int n, const char *input_option, const char *input,
                      char *err, size_t errlen)
{
    struct stat st;
    int i, j;
    for (i = 0; i < n; i++) {
        if (identify(&out[i], err, errlen))
            return -1;
        for (j = 0; j < i; j++)
            if (same(&out[i], &out[j]))
                return ws_message(err, errlen, "%s %s: the same file as %s %s", out[i].option, out[i].path,
                                  out[j].option, out[j].path);
        if (input && out[i].exists && stat(input, &st) == 0 &&
            (unsigned long long)st.st_dev == out[i].dev && (unsigned long long)st.st_ino == out[i].ino)
            return ws_message(err, errlen, "%s %s: the same file as %s %s", out[i].option, out[i].path,
                              input_option, input);
    }
    return 0;
}

static void close_all(ws_out_file out[], int n)
{
    int i;
    for (i = 0; i < n; i++) {
        if (out[i].fd >= 0)
            close(out[i].fd);
        if (out[i].made)
            unlink(out[i].through_link ? out[i].resolved : out[i].path);
        out[i].fd = -1;
        out[i].made = 0;
    }
}

int ws_out_file_open(ws_out_file out[], int n, char *err, size_t errlen)
{
    int i;
    for (i = 0; i < n; i++) {
        ws_out_file *f = &out[i];
        struct stat st;
        /* O_NONBLOCK: a FIFO put in place since the check fails (ENXIO)
         * instead of waiting for a reader. */
        f->fd = open(f->path, O_WRONLY | O_NOCTTY | O_NONBLOCK | (f->exists ? 0 : f->through_link ? O_CREAT : O_CREAT | O_EXCL), 0666);
        if (f->fd < 0) {
            const int e = errno;
            close_all(out, n);
            return ws_message(err, errlen, "%s %s: cannot open: %s", f->option, f->path, strerror(e));
        }
        f->made = !f->exists;
        if (fstat(f->fd, &st) || (!S_ISREG(st.st_mode) && !S_ISCHR(st.st_mode)) ||
            fcntl(f->fd, F_SETFL, fcntl(f->fd, F_GETFL) & ~O_NONBLOCK) == -1) {
            close_all(out, n);
            return ws_message(err, errlen, "%s %s: changed while being opened", f->option, f->path);
        }
    }
    return 0;
}

FILE *ws_out_file_stream(ws_out_file *f)
{
    FILE *s;
    if (f->regular && ftruncate(f->fd, 0) == -1)
        return NULL;
    s = fdopen(f->fd, "w");
    if (s)
        f->fd = -1;   /* the stream's now */
    return s;
}

int ws_out_file_remove(const ws_out_file *f)
{
    return f->regular && unlink(f->path) == 0;
}

void ws_out_file_discard(const ws_out_file *f)
{
    if (f->made)
        unlink(f->through_link ? f->resolved : f->path);
}

int ws_out_file_reopen(const ws_out_file *f)
{
    return f->regular ? open(f->path, O_RDWR | O_NOCTTY | O_NONBLOCK) : -1;
}

/* The offset just past the last newline of fd's size bytes, or 0. */
static off_t past_last_newline(int fd, off_t size)
{
    char b[4096];
    off_t end = size;
    while (end > 0) {
        const off_t from = end > (off_t)sizeof b ? end - (off_t)sizeof b : 0;
        const ssize_t k = pread(fd, b, (size_t)(end - from), from);
        ssize_t i;
        if (k <= 0)
            return 0;
        for (i = k - 1; i >= 0; i--)
            if (b[i] == '\n')
                return from + i + 1;
        end = from;
    }
    return 0;
}

int ws_out_file_trim(const ws_out_file *f)
{
    struct stat st;
    off_t keep;
    const int fd = ws_out_file_reopen(f);
    int status;
    if (fd < 0)
        return -1;
    if (fstat(fd, &st)) {
        close(fd);
        return -1;
    }
    keep = past_last_newline(fd, st.st_size);
    status = keep > 0 ? (ftruncate(fd, keep) == 0 ? 1 : -1) : 0;
    close(fd);
    if (status == 0 && unlink(f->path))
        status = -1;
    return status;
}
