/* bigbuf.c - large buffers on huge pages where the kernel offers them (bigbuf.h). */
#include "bigbuf.h"

#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#if defined(__SANITIZE_ADDRESS__)
#define BIGBUF_MAPS 0 /* AddressSanitizer checks malloc's blocks, not our mappings */
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BIGBUF_MAPS 0
#endif
#endif
#ifndef BIGBUF_MAPS
#define BIGBUF_MAPS 1
#endif

#define HUGE_PAGE ((size_t)2 << 20)
#define ALIGN ((size_t)64)

/* Kept in the ALIGN bytes before the buffer: how to give it back. */
typedef struct header {
	void *base;    /* the mapping's start, or calloc's block */
	size_t length; /* the mapping's length; 0 for a calloc block */
} header;

_Static_assert(sizeof(header) <= ALIGN, "the header fits before the buffer");

static size_t round_up(size_t x, size_t to) { return (x + to - 1) / to * to; }

/* calloc's block with room for the header and the alignment in front. */
static void *from_calloc(size_t bytes)
{
	char *base = calloc(1, bytes + 2 * ALIGN);
	if (!base)
		return NULL;
	char *p = (char *)round_up((uintptr_t)base + ALIGN, ALIGN);
	((header *)(p - ALIGN))[0] = (header){ base, 0 };
	return p;
}

#if BIGBUF_MAPS
/*
 * Each thread keeps the last few mappings it released for its next
 * requests of the same size: run after run (ensembles, sweeps, the
 * workbench) then reuses pages already faulted, and clears only the bytes
 * asked for, instead of the kernel zeroing whole fresh huge pages.  A
 * thread's mappings are unmapped when it ends.
 */
#define KEEP 6
/* At most this much kept per thread: a thread that frees what others
 * allocated (the workbench's screen thread frees the worker's results)
 * holds no more than this idle. */
#define KEEP_BYTES ((size_t)32 << 20)

typedef struct kept_maps {
	int n;
	size_t bytes;
	char *start[KEEP];
	size_t length[KEEP];
} kept_maps;

static pthread_key_t kept_key;
static pthread_once_t kept_once = PTHREAD_ONCE_INIT;
static int kept_usable;

static void unmap_kept(void *p)
{
	kept_maps *k = p;
	for (int i = 0; i < k->n; i++)
		munmap(k->start[i], k->length[i]);
	free(k);
}

static void make_kept_key(void) { kept_usable = pthread_key_create(&kept_key, unmap_kept) == 0; }

/* The calling thread's kept mappings (made on first use), or NULL. */
static kept_maps *thread_kept(void)
{
	pthread_once(&kept_once, make_kept_key);
	if (!kept_usable)
		return NULL;
	kept_maps *k = pthread_getspecific(kept_key);
	if (!k && (k = calloc(1, sizeof *k)) && pthread_setspecific(kept_key, k)) {
		free(k);
		k = NULL;
	}
	return k;
}

/* A kept mapping of exactly length bytes, taken out of the list; NULL if none. */
static char *take_kept(size_t length)
{
	kept_maps *k = thread_kept();
	for (int i = 0; k && i < k->n; i++)
		if (k->length[i] == length) {
			char *start = k->start[i];
			k->bytes -= length;
			k->n--;
			k->start[i] = k->start[k->n];
			k->length[i] = k->length[k->n];
			return start;
		}
	return NULL;
}

/* 1 when the mapping was kept for reuse (else the caller unmaps it). */
static int keep_mapping(char *start, size_t length)
{
	kept_maps *k = thread_kept();
	if (!k || k->n == KEEP || length > KEEP_BYTES - k->bytes)
		return 0;
	k->start[k->n] = start;
	k->length[k->n] = length;
	k->bytes += length;
	k->n++;
	return 1;
}

/* A mapping whose first byte is on a huge-page boundary: the kernel can
 * only use huge pages for the aligned 2 MiB pieces of a mapping. */
static void *from_mapping(size_t bytes)
{
	size_t length = round_up(bytes + ALIGN, HUGE_PAGE); /* bs_bigbuf_alloc bounds bytes */
	char *reused = take_kept(length);
	if (reused) {
		memset(reused + ALIGN, 0, bytes);
		((header *)reused)[0] = (header){ reused, length };
		return reused + ALIGN;
	}
	char *raw = mmap(NULL, length + HUGE_PAGE, PROT_READ | PROT_WRITE,
			 MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
	if (raw == MAP_FAILED)
		return NULL;
	char *start = (char *)round_up((uintptr_t)raw, HUGE_PAGE);
	size_t head = (size_t)(start - raw); /* < HUGE_PAGE: the rest of the spare is after */
	if (head)
		munmap(raw, head);
	munmap(start + length, HUGE_PAGE - head);
#ifdef MADV_HUGEPAGE
	madvise(start, length, MADV_HUGEPAGE); /* advice: refused is fine */
#endif
	((header *)start)[0] = (header){ start, length };
	return start + ALIGN; /* an anonymous mapping is zero already */
}
#endif

void *bs_bigbuf_alloc(size_t bytes)
{
	if (!bytes || bytes > SIZE_MAX - 2 * HUGE_PAGE)
		return NULL;
#if BIGBUF_MAPS
	if (bytes >= BS_BIGBUF_MIN_BYTES) {
		void *p = from_mapping(bytes);
		if (p)
			return p;
	}
#endif
	return from_calloc(bytes);
}

void bs_bigbuf_free(void *p)
{
	if (!p)
		return;
	header h = ((header *)((char *)p - ALIGN))[0];
	if (!h.length)
		free(h.base);
#if BIGBUF_MAPS
	else if (!keep_mapping(h.base, h.length))
		munmap(h.base, h.length);
#endif
}
