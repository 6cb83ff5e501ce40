/* dirs.h - output folders. */
#ifndef BS_DIRS_H
#define BS_DIRS_H

#include "bearingsim/status.h"

/*
 * Create the folder path and any missing parents (mkdir -p), mode 0777
 * less the umask.  BS_OK when it exists as a folder afterwards, else
 * BS_ERR_IO with err naming the part that failed and why.
 */
int bs_make_dirs(const char *path, bs_error *err);

#endif /* BS_DIRS_H */
