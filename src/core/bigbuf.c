/* bigbuf.c - large buffers on huge pages where the kernel offers them (bigbuf.h). */
#include "bigbuf.h"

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
/* A mapping whose first byte is on a huge-page boundary: the kernel can
 * only use huge pages for the aligned 2 MiB pieces of a mapping. */
static void *from_mapping(size_t bytes)
{
	size_t length = round_up(bytes + ALIGN, HUGE_PAGE);
	if (length < bytes)
		return NULL;
	char *raw = mmap(NULL, length + HUGE_PAGE, PROT_READ | PROT_WRITE,
			 MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
	if (raw == MAP_FAILED)
		return NULL;
	char *start = (char *)round_up((uintptr_t)raw, HUGE_PAGE);
	if (start > raw)
		munmap(raw, (size_t)(start - raw));
	size_t tail = (size_t)(raw + length + HUGE_PAGE - (start + length));
	if (tail)
		munmap(start + length, tail);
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
	if (h.length)
		munmap(h.base, h.length);
	else
		free(h.base);
}
