/*
 * bigbuf.h - large working buffers (traces, FFT workspaces) in memory the
 * kernel may back with transparent huge pages (private to the core).
 *
 * Why: every fresh 4 KiB page costs a page fault when first touched.  The
 * paper case's trace and FFT workspace are about 1,200 of them; on the
 * virtual machines we measure on, a fault costs about 8 us, which was more
 * than a third of the whole run (README.md, "Speed").  A mapping aligned to 2 MiB
 * and marked MADV_HUGEPAGE faults once per 2 MiB instead.  Where the kernel
 * offers no huge pages the mapping is ordinary memory, faulted page by page
 * as before.  Small requests, and every request under AddressSanitizer
 * (which must see the bounds), come from calloc.
 */
#ifndef BS_BIGBUF_H
#define BS_BIGBUF_H

#include <stddef.h>

/* From this size on a request gets its own huge-page mapping, which is
 * then at least half used.  Smaller ones would be cheaper on huge pages
 * too (one 2 MiB fault, about 0.1 ms, against 32 small ones, 0.25 ms), but
 * each would hold 2 MiB resident: the 32 members of an ensemble, with
 * their 140 KB spectra, took 63 MB instead of 25 MB. */
#define BS_BIGBUF_MIN_BYTES ((size_t)1 << 20)

/*
 * bytes of zeroed memory aligned to 64 bytes (FFTW's SIMD needs 32), or
 * NULL when out of memory or bytes is 0.  Release with bs_bigbuf_free and
 * nothing else.  Thread-safe: each thread keeps a few of the mappings it
 * released for its next requests of the same size (freed when it ends).
 */
void *bs_bigbuf_alloc(size_t bytes);

/* Release p from bs_bigbuf_alloc; NULL is allowed. */
void bs_bigbuf_free(void *p);

#endif /* BS_BIGBUF_H */
