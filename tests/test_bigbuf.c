/*
 * test_bigbuf.c - large buffers (core/bigbuf.h): zeroed (reused ones too),
 * aligned, writable to their last byte, released by either path, and
 * refused when too large.
 */
#include "bs_test.h"

#include <stdint.h>
#include <string.h>

#include "core/bigbuf.h"

static void check_buffer(size_t bytes)
{
	unsigned char *p = bs_bigbuf_alloc(bytes);
	assert_non_null(p);
	assert_int_equal((uintptr_t)p % 64, 0);
	for (size_t i = 0; i < bytes; i += 4093)
		assert_int_equal(p[i], 0);
	assert_int_equal(p[bytes - 1], 0);
	memset(p, 0xa5, bytes); /* every byte is ours */
	bs_bigbuf_free(p);
}

/* Both sides of the threshold, a huge page exactly, and across it. */
static void buffers_are_zeroed_aligned_and_whole(void **state)
{
	(void)state;
	size_t sizes[] = { 1, 8, 4096, BS_BIGBUF_MIN_BYTES - 1, BS_BIGBUF_MIN_BYTES,
			   (size_t)2 << 20, ((size_t)2 << 20) - 64, ((size_t)2 << 20) + 1,
			   (size_t)5 << 20 };
	for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++)
		check_buffer(sizes[i]);
}

/* A released buffer comes back for the next request of its size (bigbuf.c
 * keeps it): written all over before, it must be zero again. */
static void reused_buffers_are_zeroed(void **state)
{
	(void)state;
	size_t bytes = (size_t)3 << 20;
	for (int round = 0; round < 3; round++) {
		unsigned char *p = bs_bigbuf_alloc(bytes);
		assert_non_null(p);
		for (size_t i = 0; i < bytes; i += 1000)
			assert_int_equal(p[i], 0);
		assert_int_equal(p[bytes - 1], 0);
		memset(p, 0xff, bytes);
		bs_bigbuf_free(p);
	}
}

/* Many alive at once do not overlap, whatever order they are freed in. */
static void buffers_do_not_overlap(void **state)
{
	(void)state;
	enum { N = 12 };
	unsigned char *p[N];
	size_t size[N];
	for (int i = 0; i < N; i++) {
		size[i] = i % 2 ? (size_t)300 << 10 : (size_t)(1000 + 37 * i);
		assert_non_null(p[i] = bs_bigbuf_alloc(size[i]));
		memset(p[i], i + 1, size[i]);
	}
	for (int i = 0; i < N; i++)
		for (size_t k = 0; k < size[i]; k += 511)
			assert_int_equal(p[i][k], i + 1);
	for (int i = N - 1; i >= 0; i -= 2)
		bs_bigbuf_free(p[i]);
	for (int i = 0; i < N; i += 2)
		bs_bigbuf_free(p[i]);
}

/* A big buffer starts 64 bytes into a 2 MiB boundary, where the kernel can
 * back it with huge pages (not under AddressSanitizer: calloc then). */
static void big_buffers_start_on_a_huge_page(void **state)
{
	(void)state;
#if defined(__SANITIZE_ADDRESS__)
	skip();
#else
	unsigned char *p = bs_bigbuf_alloc(BS_BIGBUF_MIN_BYTES);
	assert_non_null(p);
	assert_int_equal(((uintptr_t)p - 64) % ((uintptr_t)2 << 20), 0);
	bs_bigbuf_free(p);
#endif
}

static void nothing_and_too_much_are_refused(void **state)
{
	(void)state;
	assert_null(bs_bigbuf_alloc(0));
	assert_null(bs_bigbuf_alloc(SIZE_MAX));
	assert_null(bs_bigbuf_alloc(SIZE_MAX - 100));
	bs_bigbuf_free(NULL);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(buffers_are_zeroed_aligned_and_whole),
		cmocka_unit_test(reused_buffers_are_zeroed),
		cmocka_unit_test(buffers_do_not_overlap),
		cmocka_unit_test(big_buffers_start_on_a_huge_page),
		cmocka_unit_test(nothing_and_too_much_are_refused),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
