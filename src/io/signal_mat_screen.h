/*
 * signal_mat_screen.h - a check of a MATLAB file's declared sizes before
 * libmatio reads it.  Private to src/io/signal_mat.c and its tests.
 *
 * libmatio trusts the byte counts and dimensions a file declares and
 * allocates what they claim (and touches it: a 3 KB file can make it fill
 * 2 GB).  The screen reads only headers and refuses any claim the file
 * cannot back:
 *
 *   v5 (128-byte header, version 0x0100, either byte order): every top-level
 *     element's byte count must fit in the bytes after its tag.  For a
 *     matrix, the dimensions times the size of the type its data is stored
 *     as must fit in its data sub-element (a cell or function-handle array
 *     needs an 8-byte tag per element, a struct one per field and element).
 *     The parts are found where libmatio looks for them (mat5.c).  A
 *     compressed element's first bytes are inflated to read the same
 *     headers; what they claim must fit in BS_MAT_DEFLATE_MAX_RATIO times the
 *     compressed size.  Every numeric matrix, once read as its class, must
 *     fit in max_bytes.
 *   v4: each matrix's rows x columns x precision must fit in the file.
 *   v7.3 (HDF5) and anything else: passed on unchecked (libhdf5 checks its
 *     own structure; libmatio refuses what it does not know).
 *
 * Nested elements (the cells of a cell array, the fields of a struct) are
 * not screened: the reader never reads their data, only top-level numeric
 * vectors and scalars.
 */
#ifndef BS_SIGNAL_MAT_SCREEN_H
#define BS_SIGNAL_MAT_SCREEN_H

#include <stddef.h>

#include "bearingsim/status.h"

/* Deflate's largest expansion (zlib's FAQ): a 258-byte match in 2 bits at best, 1032:1. */
#define BS_MAT_DEFLATE_MAX_RATIO 1032

/*
 * Screen the file at path.  max_bytes caps what one numeric variable may
 * need in memory as its class (the reader passes its whole-file cap).
 * BS_OK when nothing is claimed beyond what the file holds; otherwise
 * BS_ERR_IO (a size the file cannot hold: truncated or damaged, the
 * message names the element or variable, its declared size and the
 * file's), BS_ERR_RANGE (a variable over max_bytes), BS_ERR_PARSE (headers
 * longer than the screen reads: over 100 dimensions or a name of hundreds
 * of characters) or BS_ERR_NOMEM, with err filled.  Reads 520 bytes per
 * element (up to 64 KiB of a compressed one); allocates only zlib's state.
 */
int bs_mat_screen(const char *path, size_t max_bytes, bs_error *err);

#endif /* BS_SIGNAL_MAT_SCREEN_H */
