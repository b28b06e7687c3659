/* row_file.h: an output file of rows, opened with a stdio buffer large
 * enough that its write calls cost little per row.
 *
 * stdio's default buffer is the file system's block size, 4 KiB here: a
 * write call every ten CSV rows of a three-wheel robot, and one write call
 * costs more than formatting a row. 16 KiB makes that one every 40 rows;
 * 64 KiB measured slower on a 601-row run, its first use costing page
 * faults.
 * The caller's fflush (wheelsim's, at least every 0.1 s of wall time) still
 * decides how late a row may reach the file. npy records go through this
 * buffer; CSV rows are collected in one of the same size of their own
 * (ws_csv_rows, csv.h), which skips stdio's call and copy per row. */
#ifndef WS_ROW_FILE_H
#define WS_ROW_FILE_H

#include <stdio.h>

#define WS_ROW_FILE_BUF 16384

typedef struct ws_row_file {
    FILE *f;
    char *buf;   /* the stream's buffer, or NULL: stdio's own */
} ws_row_file;

/* Open path for writing (truncated, as fopen's "w"). Without memory for the
 * buffer the stream keeps stdio's own. Returns rf->f, or NULL with errno
 * set when the file cannot be opened. */
FILE *ws_row_file_open(ws_row_file *rf, const char *path);

/* The same for a stream just opened, before any output; returns f. */
FILE *ws_row_file_adopt(ws_row_file *rf, FILE *f);

/* Close the stream, then free its buffer. Returns fclose's value: EOF when
 * the last write or the close failed (errno says why). */
int ws_row_file_close(ws_row_file *rf);

#endif
