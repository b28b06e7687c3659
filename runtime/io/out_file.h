/* out_file.h: the files a run writes, checked and opened as a set.
 *
 * Each output must be a regular file, or a character device (/dev/null, a
 * terminal), or a name not yet made in an existing folder: a FIFO would
 * block the run until someone reads it, a directory or socket cannot take
 * rows. No two outputs, and no output and the input file, may be one file:
 * existing files are compared by device and inode, new ones by the
 * resolved path of their folder and their name, so "F" and "./F" or a
 * symbolic link to F are one. Opening takes two steps, so that a refused
 * run truncates and leaves nothing: every file is opened (made if need be,
 * without blocking) before any is truncated, and a failure closes them all
 * and removes the ones it made. */
#ifndef WS_OUT_FILE_H
#define WS_OUT_FILE_H

#include <stddef.h>
#include <stdio.h>

typedef struct ws_out_file {
    const char *option;        /* "--out", ..., for messages */
    const char *path;
    int fd;                    /* -1 until opened */
    int made;                  /* the open made the file */
    int regular;               /* a regular file (else a character device) */
    unsigned long long dev, ino;
    int exists;
    int through_link;          /* a dangling symbolic link: made at its target */
    char resolved[4096];       /* a new file's folder, resolved, and its name */
} ws_out_file;

/* Set up f for path, named by option in messages. */
void ws_out_file_init(ws_out_file *f, const char *option, const char *path);

/* Check out[n] as above, and against the file that input_option reads
 * (input NULL: none). Returns 0, or -1 with a message in err. */
int ws_out_file_check(ws_out_file out[], int n, const char *input_option, const char *input,
                      char *err, size_t errlen);

/* Open out[n] for writing without truncating any. Returns 0, or -1 with a
 * message in err, none left open and the files made removed. */
int ws_out_file_open(ws_out_file out[], int n, char *err, size_t errlen);

/* Truncate f (if regular) and give it a stream. Returns NULL with errno
 * set on failure; the stream then is not made, f->fd stays open. */
FILE *ws_out_file_stream(ws_out_file *f);

/* Remove f's file if ws_out_file_open made it: the run was refused after
 * the open. */
void ws_out_file_discard(const ws_out_file *f);

/* After a failed write, once f's stream is closed. A regular file is made
 * whole again, so that whatever it holds can be read as it says:
 *   ws_out_file_trim, for text: cut after its last whole line, or removed
 *     when it holds none (not even its header). Returns 1 cut, 0 removed,
 *     -1 on a failure of its own (errno);
 *   ws_out_file_reopen, for a binary format: a descriptor (O_RDWR) to
 *     repair the file through, or -1 (a character device, or errno).
 * ws_out_file_remove removes a regular file; returns 1 if it did. */
int ws_out_file_trim(const ws_out_file *f);
int ws_out_file_reopen(const ws_out_file *f);
int ws_out_file_remove(const ws_out_file *f);

#endif
