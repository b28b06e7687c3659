/* row_file.c: see row_file.h. */
#include "row_file.h"

#include <stdlib.h>

FILE *ws_row_file_open(ws_row_file *rf, const char *path)
{
    rf->buf = NULL;
    rf->f = fopen(path, "w");
    return rf->f ? ws_row_file_adopt(rf, rf->f) : NULL;
}

FILE *ws_row_file_adopt(ws_row_file *rf, FILE *f)
{
    rf->f = f;
    /* setvbuf must precede any output; stdio ignores a size without a
     * buffer, so it is allocated here and freed after fclose. */
    rf->buf = malloc(WS_ROW_FILE_BUF);
    if (rf->buf && setvbuf(rf->f, rf->buf, _IOFBF, WS_ROW_FILE_BUF) != 0) {
        free(rf->buf);
        rf->buf = NULL;
    }
    return rf->f;
}

int ws_row_file_close(ws_row_file *rf)
{
    const int status = fclose(rf->f);
    free(rf->buf);
    rf->f = NULL;
    rf->buf = NULL;
    return status;
}
