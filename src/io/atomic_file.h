/*
 * atomic_file.h - write a file so that readers see either the old file or
 * the complete new one, never a half-written one: write to a temporary file
 * in the same directory, then rename it over the target.
 */
#ifndef BS_ATOMIC_FILE_H
#define BS_ATOMIC_FILE_H

#include <stdio.h>
#include "bearingsim/status.h"

typedef struct bs_atomic_file {
	FILE *fp;           /* write here */
	char *path;         /* final path, owned */
	char *tmp_path;     /* temporary path, owned */
} bs_atomic_file;

/*
 * Create a temporary file beside path for writing.  Returns BS_OK, or
 * BS_ERR_IO with err naming the path and the system's reason (missing or
 * read-only directory, ...).
 */
int bs_atomic_open(bs_atomic_file *af, const char *path, bs_error *err);

/*
 * Flush, close and rename the temporary file over path.  On any write error
 * the temporary file is removed, path is untouched and BS_ERR_IO returned.
 * af is released in both cases.
 */
int bs_atomic_commit(bs_atomic_file *af, bs_error *err);

/* Close and remove the temporary file; path is untouched.  Safe to repeat. */
void bs_atomic_abort(bs_atomic_file *af);

#endif /* BS_ATOMIC_FILE_H */
