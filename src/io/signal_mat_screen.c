/*
 * signal_mat_screen.c - a MATLAB file's declared sizes against what the
 * file can hold, before libmatio allocates them (see signal_mat_screen.h).
 * Layout reference: MathWorks, "MAT-File Format" (v4 and v5 sections).
 */
#include "io/signal_mat_screen.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include <zlib.h>

/* v5 data types (the tag's first word) and array classes the screen knows. */
enum {
	MI_INT8 = 1, MI_INT32 = 5, MI_UINT32 = 6, MI_MATRIX = 14, MI_COMPRESSED = 15,
	MX_CELL = 1, MX_STRUCT = 2, MX_CHAR = 4, MX_DOUBLE = 6, MX_UINT64 = 15, MX_FUNCTION = 16,
};

/* Bytes of a matrix's headers read (and, compressed, inflated): array flags,
 * dimensions and name take 40 bytes for a 2-D array with a short name; this
 * leaves room for about 110 dimensions and any name MATLAB writes (63). */
#define HEAD_MAX 512
/* Compressed input read to inflate HEAD_MAX bytes; a stream needing more is
 * not pathological enough to refuse, the screen just sees fewer headers. */
#define INFLATE_INPUT_MAX 65536

typedef unsigned long long ull; /* for printf of 64-bit counts */

typedef struct screen {
	FILE *fp;
	uint64_t size;   /* the file's bytes */
	int big_endian;  /* v5: the header said "MI"; v4: MOPT's M was 1 */
	size_t cap;      /* most bytes one numeric variable may take in memory */
	bs_error *err;
} screen;

/* One v5 tag: the packed "small data element" form when the first word's
 * upper half is non-zero (up to 4 bytes of data inside the tag itself). */
typedef struct tag {
	uint32_t type;
	uint64_t bytes;  /* declared data bytes */
	size_t head;     /* 4 (small form) or 8 */
} tag;

static uint32_t get32(const uint8_t *p, int big_endian)
{
	return big_endian ? (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3]
			  : (uint32_t)p[3] << 24 | (uint32_t)p[2] << 16 | (uint32_t)p[1] << 8 | p[0];
}

/* n rounded up to a multiple of 8: v5 elements and sub-elements are aligned. */
static uint64_t pad8(uint64_t n)
{
	return (n + 7) & ~(uint64_t)7;
}

/* a * b into *r; 0 when it overflows. */
static int mul_ok(uint64_t a, uint64_t b, uint64_t *r)
{
	if (b && a > UINT64_MAX / b)
		return 0;
	*r = a * b;
	return 1;
}

/* The tag at p; 0 when fewer than 8 bytes are there. */
static int read_tag(const uint8_t *p, size_t avail, int big_endian, tag *t)
{
	if (avail < 8)
		return 0;
	uint32_t w = get32(p, big_endian);
	if (w >> 16) {
		t->type = w & 0xffff;
		t->bytes = w >> 16;
		t->head = 4;
	} else {
		t->type = w;
		t->bytes = get32(p + 4, big_endian);
		t->head = 8;
	}
	return 1;
}

/* Bytes per element of a v5 data type; 0 for types that hold no numbers. */
static unsigned type_size(uint32_t type)
{
	static const unsigned size[] = { [1] = 1, [2] = 1, [3] = 2, [4] = 2, [5] = 4, [6] = 4,
					 [7] = 4, [9] = 8, [12] = 8, [13] = 8, [16] = 1, [17] = 2,
					 [18] = 4 };
	return type < sizeof size / sizeof size[0] ? size[type] : 0;
}

/* Bytes per element of a numeric class in memory (what libmatio allocates). */
static unsigned class_size(unsigned cls)
{
	static const unsigned size[] = { [6] = 8, [7] = 4, [8] = 1, [9] = 1, [10] = 2, [11] = 2,
					 [12] = 4, [13] = 4, [14] = 8, [15] = 8 };
	return cls < sizeof size / sizeof size[0] ? size[cls] : 0;
}

/* n bytes of the file at offset into buf; how many were read. */
static size_t read_at(screen *sc, uint64_t offset, void *buf, size_t n)
{
	if (fseeko(sc->fp, (off_t)offset, SEEK_SET) != 0)
		return 0;
	return fread(buf, 1, n, sc->fp);
}

/*
 * The first bytes that in_bytes of compressed data at offset inflate to,
 * up to out_max, into out; *out_len receives how many.  BS_OK, or BS_ERR_IO
 * when zlib finds the stream damaged (BS_ERR_NOMEM if it cannot start).
 */
static int inflate_head(screen *sc, uint64_t offset, uint64_t in_bytes, uint8_t *out,
			size_t out_max, size_t *out_len, const char *where)
{
	uint8_t in[4096];
	z_stream z;
	memset(&z, 0, sizeof z);
	*out_len = 0;
	if (inflateInit(&z) != Z_OK)
		return bs_error_set(sc->err, BS_ERR_NOMEM, "", "%s: cannot start zlib", where);
	z.next_out = out;
	z.avail_out = (uInt)out_max;
	uint64_t used = 0;
	int rc = Z_OK;
	while (z.avail_out > 0 && used < in_bytes && used < INFLATE_INPUT_MAX && rc == Z_OK) {
		size_t want = in_bytes - used < sizeof in ? (size_t)(in_bytes - used) : sizeof in;
		size_t got = read_at(sc, offset + used, in, want);
		if (got == 0)
			break;
		used += got;
		z.next_in = in;
		z.avail_in = (uInt)got;
		while (z.avail_in > 0 && z.avail_out > 0 && rc == Z_OK)
			rc = inflate(&z, Z_NO_FLUSH);
	}
	*out_len = out_max - z.avail_out;
	const char *why = z.msg ? z.msg : "bad stream";
	inflateEnd(&z);
	if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR)
		return bs_error_set(sc->err, BS_ERR_IO, "", "%s: compressed data damaged (zlib: %s)",
				    where, why);
	return BS_OK;
}

/* "1x12000" from n dimensions at p (the first 4, then "x..."). */
static void dims_text(const uint8_t *p, size_t n, int big_endian, char *out, size_t size)
{
	size_t used = 0;
	out[0] = '\0';
	for (size_t i = 0; i < n && used < size; i++) {
		if (i == 4) {
			snprintf(out + used, size - used, "x...");
			break;
		}
		used += (size_t)snprintf(out + used, size - used, "%s%lu", i ? "x" : "",
					 (unsigned long)get32(p + 4 * i, big_endian));
	}
}

/*
 * Where libmatio finds a matrix's parts (mat5.c, Mat_VarReadNextInfo5),
 * offsets from the end of its miMATRIX tag: the array flags always take 16
 * bytes (a class only when tagged miUINT32 or miINT32); the dimensions tag
 * follows at 16, its numbers (padded to 8 bytes) only when tagged miINT32;
 * then the name's tag, miINT8 with the name padded to 8 bytes after it, or
 * 8 bytes in all (a name of up to 4 characters packed in, or none).
 */
typedef struct layout {
	unsigned cls;        /* the array class; 0 when libmatio reads none */
	uint64_t rank;       /* dimensions, at offset 24 */
	uint64_t name_tag;   /* offset of the name's tag */
	uint64_t name_at, name_len; /* where the name's characters are, how many */
	uint64_t end;        /* after the name: the data's tag, a cell's first element */
} layout;

/* The layout of the matrix whose first bytes are p[0..n); 0 if n < 24. */
static int matrix_layout(const uint8_t *p, size_t n, int be, layout *l)
{
	if (n < 24)
		return 0;
	uint32_t flags_type = get32(p, be);
	l->cls = flags_type == MI_UINT32 || flags_type == MI_INT32 ? (get32(p + 8, be) & 0xff) : 0;
	l->rank = get32(p + 16, be) == MI_INT32 ? get32(p + 20, be) / 4 : 0;
	l->name_tag = 24 + pad8(4 * l->rank);
	l->name_at = l->name_len = 0;
	l->end = l->name_tag + 8;
	if (l->name_tag + 8 <= n) {
		uint32_t w = get32(p + l->name_tag, be);
		if (w == MI_INT8) {
			l->name_at = l->name_tag + 8;
			l->name_len = get32(p + l->name_tag + 4, be);
			l->end = l->name_at + pad8(l->name_len);
		} else if ((w & 0xffff) == MI_INT8 && w >> 16 >= 1 && w >> 16 <= 4) {
			l->name_at = l->name_tag + 4;
			l->name_len = w >> 16;
		}
	}
	return 1;
}

/* The name as text (printable characters only), "" if not within p[0..n). */
static void name_text(const uint8_t *p, size_t n, int be, char *out, size_t size)
{
	layout l;
	out[0] = '\0';
	if (!matrix_layout(p, n, be, &l) || !l.name_len || l.name_at + l.name_len > n)
		return;
	size_t len = l.name_len < size - 1 ? (size_t)l.name_len : size - 1;
	for (size_t i = 0; i < len; i++) {
		unsigned char c = p[l.name_at + i];
		out[i] = c >= 0x20 && c < 0x7f && c != '"' ? (char)c : '?';
	}
	out[len] = '\0';
}

/* A part of a matrix ending at offset end past what it may take (room) or
 * past the bytes read (n, more bytes existing when more): the message. */
static int past(screen *sc, uint64_t end, size_t n, uint64_t room, int more, const char *part,
		const char *room_text, const char *where)
{
	if (end > room || (end > n && !more))
		return bs_error_set(sc->err, BS_ERR_IO, "", "%s: its %s run%s past %s; truncated or "
				    "damaged", where, part, strcmp(part, "name") ? "" : "s",
				    room_text);
	if (end > n) /* MATLAB writes at most 63-character names and few dimensions */
		return bs_error_set(sc->err, BS_ERR_PARSE, "", "%s: its %s take more than the %d "
				    "bytes of headers the reader accepts", where, part, HEAD_MAX);
	return BS_OK;
}

/*
 * A matrix's headers: p[0..n) are the first bytes after its miMATRIX tag
 * (more when bytes after them exist), room the bytes its content may take
 * (what the element declares, and for a compressed one no more than the
 * compressed bytes can inflate to, as room_text says).  Dimensions and name
 * must fit in room, and the data the dimensions claim in what follows.
 */
static int screen_matrix(screen *sc, const uint8_t *p, size_t n, int more, uint64_t room,
			 const char *room_text, const char *where)
{
	int be = sc->big_endian;
	layout l;
	if (!matrix_layout(p, n, be, &l))
		return BS_OK; /* fewer bytes than libmatio's fixed headers: it reads nothing */
	int rc = past(sc, l.name_tag + 8, n, room, more, "dimensions", room_text, where);
	if (rc)
		return rc;
	uint64_t numel = 1;
	char shape[64];
	dims_text(p + 24, (size_t)l.rank, be, shape, sizeof shape);
	for (uint64_t i = 0; i < l.rank; i++)
		if (!mul_ok(numel, get32(p + 24 + 4 * i, be), &numel))
			return bs_error_set(sc->err, BS_ERR_IO, "", "%s: dimensions %s overflow; "
					    "damaged", where, shape);
	rc = past(sc, l.end, n, room, more, "name", room_text, where);
	if (rc)
		return rc;

	uint64_t at = l.end, need = 0, have = room - at;
	const char *unit = "";
	if (l.cls == MX_CELL || l.cls == MX_FUNCTION) { /* each an element: 8 bytes or more */
		if (!mul_ok(numel, 8, &need))
			need = UINT64_MAX;
		unit = "cells of at least 8 bytes";
	} else if (l.cls == MX_STRUCT) { /* the field name length, the names, an element each */
		if (at + 16 > n || (get32(p + at, be) & 0xffff) != MI_INT32 || !get32(p + at + 4, be))
			return BS_OK; /* libmatio reads no fields */
		uint32_t name_len = get32(p + at + 4, be), w = get32(p + at + 8, be);
		uint64_t names = w == MI_INT8 ? get32(p + at + 12, be) : w >> 16;
		at += 16 + (w == MI_INT8 ? pad8(names) : 0);
		if (at > room)
			return bs_error_set(sc->err, BS_ERR_IO, "", "%s: its field names run past %s; "
					    "truncated or damaged", where, room_text);
		have = room - at;
		if (!mul_ok(numel, names / name_len, &need) || !mul_ok(need, 8, &need))
			need = UINT64_MAX;
		unit = "struct fields of at least 8 bytes";
	} else if (l.cls == MX_CHAR || (l.cls >= MX_DOUBLE && l.cls <= MX_UINT64)) {
		/* MATLAB may store numbers in a narrower type than their class
		 * (small integers of a double array as uint8): the stored type's
		 * size is what the file must hold. */
		tag data;
		unsigned size = 1;
		if (at < n && read_tag(p + at, n - at, be, &data)) {
			if (data.head + data.bytes > have)
				return bs_error_set(sc->err, BS_ERR_IO, "", "%s: its data declares %llu "
						    "bytes, past %s; truncated or damaged", where,
						    (ull)data.bytes, room_text);
			have = data.bytes;
			size = type_size(data.type) ? type_size(data.type) : 1;
		}
		if (!mul_ok(numel, size, &need))
			need = UINT64_MAX;
		unit = size == 1 ? "elements of 1 byte" : size == 2 ? "elements of 2 bytes" :
		       size == 4 ? "elements of 4 bytes" : "elements of 8 bytes";
		uint64_t mem = UINT64_MAX;
		if (class_size(l.cls) && need <= have &&
		    (!mul_ok(numel, class_size(l.cls), &mem) || mem > sc->cap))
			return bs_error_set(sc->err, BS_ERR_RANGE, "", "%s: %s elements need %llu MiB "
					    "in memory, more than the %llu MiB read whole", where,
					    shape, (ull)(mem >> 20), (ull)(sc->cap >> 20));
	} else {
		return BS_OK; /* sparse, objects: the reader reads only their headers */
	}
	if (need > have)
		return bs_error_set(sc->err, BS_ERR_IO, "", "%s: dimensions %s claim %llu bytes (%s) "
				    "but it holds %llu (%s); truncated or damaged", where, shape,
				    (ull)need, unit, (ull)have, room_text);
	return BS_OK;
}

/* One top-level v5 element at offset (the index-th); *next is the following one. */
static int screen_element(screen *sc, uint64_t offset, int index, uint64_t *next)
{
	uint8_t buf[8 + HEAD_MAX];
	size_t got = read_at(sc, offset, buf, sizeof buf);
	char where[160];
	snprintf(where, sizeof where, "element %d at byte %llu", index, (ull)offset);
	if (got < 8) {
		size_t zeros = 0;
		while (zeros < got && buf[zeros] == 0)
			zeros++;
		if (zeros == got) { /* padding to a multiple of 8 after a compressed element */
			*next = sc->size;
			return BS_OK;
		}
		return bs_error_set(sc->err, BS_ERR_IO, "", "%s: truncated tag (%zu of 8 bytes; the "
				    "file is %llu bytes)", where, got, (ull)sc->size);
	}
	/* Top-level tags and a compressed element's first tag are two whole
	 * words for libmatio, never the packed form. */
	uint32_t type = get32(buf, sc->big_endian);
	uint64_t bytes = get32(buf + 4, sc->big_endian), left = sc->size - offset - 8;
	uint64_t present = bytes < left ? bytes : left;
	uint8_t inner[HEAD_MAX];
	const uint8_t *head = buf + 8;
	size_t head_len = got - 8 < present ? got - 8 : (size_t)present;
	uint64_t inner_bytes = 0;
	if (type == MI_COMPRESSED) {
		int rc = inflate_head(sc, offset + 8, present, inner, sizeof inner, &head_len, where);
		if (rc)
			return rc;
		if (head_len >= 8 && get32(inner, sc->big_endian) == MI_MATRIX) {
			inner_bytes = get32(inner + 4, sc->big_endian);
			head = inner + 8;
			head_len -= 8;
		} else {
			head_len = 0; /* libmatio stops at anything but a matrix inside */
		}
	}
	/* Name the variable in messages when its headers can be read. */
	char name[64] = "";
	name_text(head, head_len, sc->big_endian, name, sizeof name);
	if (name[0])
		snprintf(where, sizeof where, "variable \"%s\" (element %d at byte %llu)", name,
			 index, (ull)offset);

	if (bytes > left)
		return bs_error_set(sc->err, BS_ERR_IO, "", "%s: declares %llu bytes, but %llu follow "
				    "its tag (the file is %llu bytes); truncated or damaged", where,
				    (ull)bytes, (ull)left, (ull)sc->size);
	char room_text[128];
	if (type == MI_MATRIX) {
		*next = offset + 8 + pad8(bytes);
		snprintf(room_text, sizeof room_text, "the %llu bytes of its element", (ull)bytes);
		return screen_matrix(sc, head, head_len, bytes > head_len, bytes, room_text, where);
	}
	if (type == MI_COMPRESSED && head_len > 0) {
		*next = offset + 8 + bytes;
		uint64_t most = bytes * BS_MAT_DEFLATE_MAX_RATIO;
		if (inner_bytes <= most)
			snprintf(room_text, sizeof room_text, "the %llu bytes its compressed element "
				 "declares", (ull)inner_bytes);
		else
			snprintf(room_text, sizeof room_text, "the %llu bytes that %llu compressed "
				 "bytes can inflate to", (ull)most, (ull)bytes);
		return screen_matrix(sc, head, head_len, head_len == sizeof inner - 8,
				     inner_bytes < most ? inner_bytes : most, room_text, where);
	}
	*next = sc->size; /* libmatio stops reading at any other element */
	return BS_OK;
}

static int screen_v5(screen *sc)
{
	uint64_t offset = 128;
	for (int index = 1; offset < sc->size; index++) {
		int rc = screen_element(sc, offset, index, &offset);
		if (rc)
			return rc;
	}
	return BS_OK;
}

/* Bytes per number of a v4 precision digit P; 0 if unknown. */
static unsigned v4_precision_size(unsigned p)
{
	static const unsigned size[] = { 8, 4, 4, 2, 2, 1 };
	return p < 6 ? size[p] : 0;
}

/*
 * A v4 type word MOPT as libmatio reads it: in either byte order (swapped
 * when the host's order gives a value outside 0..4052), M the byte order
 * of the rest (0 little-, 1 big-endian), O 0, P a known precision, T <= 2.
 * *big_endian receives M; 0 when the word is no v4 type.
 */
static int v4_type(const uint8_t *p, int *big_endian, uint32_t *mopt)
{
	uint32_t v = get32(p, 0);
	if (v > 4052)
		v = get32(p, 1);
	*mopt = v;
	if (v > 4052 || v / 1000 > 1 || v / 100 % 10 != 0 || !v4_precision_size(v / 10 % 10) ||
	    v % 10 > 2)
		return 0;
	*big_endian = v / 1000 == 1;
	return 1;
}

/* v4: 20-byte headers (type, rows, columns, imaginary flag, name length),
 * the name and the numbers.  Not a v4 file: BS_OK, libmatio decides. */
static int screen_v4(screen *sc)
{
	uint64_t offset = 0;
	for (int index = 1; offset < sc->size; index++) {
		uint8_t h[20 + 64];
		size_t got = read_at(sc, offset, h, sizeof h);
		uint32_t mopt;
		int be = 0;
		if (got < 4 || !v4_type(h, &be, &mopt))
			return BS_OK; /* libmatio stops reading here, or (first) tries HDF5 */
		sc->big_endian = be;
		char where[160];
		snprintf(where, sizeof where, "matrix %d at byte %llu", index, (ull)offset);
		if (got < 20)
			return bs_error_set(sc->err, BS_ERR_IO, "", "%s: truncated header (%zu of 20 "
					    "bytes; the file is %llu bytes)", where, got,
					    (ull)sc->size);
		uint32_t rows = get32(h + 4, be), cols = get32(h + 8, be);
		uint32_t imag = get32(h + 12, be), name_len = get32(h + 16, be);
		if (name_len > 1 && name_len <= got - 20 && name_len <= 64) {
			char name[64];
			for (uint32_t i = 0; i + 1 < name_len; i++) {
				unsigned char c = h[20 + i];
				name[i] = c >= 0x20 && c < 0x7f && c != '"' ? (char)c : '?';
			}
			name[name_len - 1] = '\0';
			snprintf(where, sizeof where, "variable \"%s\" (matrix %d at byte %llu)", name,
				 index, (ull)offset);
		}
		uint64_t need;
		if (!mul_ok(rows, cols, &need) ||
		    !mul_ok(need, v4_precision_size(mopt / 10 % 10) * (imag ? 2u : 1u), &need) ||
		    need > UINT64_MAX - name_len)
			need = UINT64_MAX;
		else
			need += name_len;
		uint64_t left = sc->size - offset - 20;
		if (need > left)
			return bs_error_set(sc->err, BS_ERR_IO, "", "%s: %lux%lu%s with its name need "
					    "%llu bytes, but %llu follow its header (the file is %llu "
					    "bytes); truncated or damaged", where, (unsigned long)rows,
					    (unsigned long)cols, imag ? " complex" : "", (ull)need,
					    (ull)left, (ull)sc->size);
		offset += 20 + need;
	}
	return BS_OK;
}

int bs_mat_screen(const char *path, size_t max_bytes, bs_error *err)
{
	screen sc = { .cap = max_bytes, .err = err };
	sc.fp = fopen(path, "rb");
	struct stat st;
	if (!sc.fp || fstat(fileno(sc.fp), &st) != 0) {
		int e = errno;
		if (sc.fp)
			fclose(sc.fp);
		return bs_error_set(err, BS_ERR_IO, "", "cannot open: %s", strerror(e));
	}
	sc.size = (uint64_t)st.st_size;
	uint8_t h[128];
	size_t got = read_at(&sc, 0, h, sizeof h);
	int rc = BS_OK;
	if (got == 128 && h[126] == 'I' && h[127] == 'M' && h[124] == 0x00 && h[125] == 0x01) {
		rc = screen_v5(&sc);
	} else if (got == 128 && h[126] == 'M' && h[127] == 'I' && h[124] == 0x01 &&
		   h[125] == 0x00) {
		sc.big_endian = 1;
		rc = screen_v5(&sc);
	} else if (got == 128 && (h[126] == 'I' || h[126] == 'M') && (h[127] == 'M' || h[127] == 'I') &&
		   (h[124] == 0x02 || h[125] == 0x02)) {
		rc = BS_OK; /* v7.3: HDF5 behind a v5-style header */
	} else {
		rc = screen_v4(&sc);
	}
	fclose(sc.fp);
	return rc;
}
