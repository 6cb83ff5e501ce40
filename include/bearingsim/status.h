/*
 * status.h - one status enum for the whole library, and the error record
 * that carries a readable message from the core up to a front-end.
 *
 * The core never prints: it fills a bs_error and returns a bs_status.
 * Front-ends prefix the location they know (file:line, "--set") and print.
 */
#ifndef BS_STATUS_H
#define BS_STATUS_H

#include <stddef.h>

typedef enum bs_status {
	BS_OK = 0,
	BS_ERR_NOMEM,       /* an allocation failed */
	BS_ERR_UNKNOWN_KEY, /* parameter name not in the table */
	BS_ERR_TYPE,        /* value of the wrong type (text for a number, ...) */
	BS_ERR_RANGE,       /* value outside the parameter's allowed range */
	BS_ERR_PARSE,       /* malformed text: config syntax, number, list */
	BS_ERR_INVALID,     /* values fine one by one but inconsistent together */
	BS_ERR_IO,          /* a file could not be read or written */
	BS_ERR_CANCELLED,   /* the caller asked the computation to stop */
	BS_ERR_DIVERGED,    /* the solution became non-finite or the step underflowed */
	BS_ERR_FFT,         /* FFTW could not make a plan */
	BS_ERR_MISMATCH,    /* parts that should agree do not (merge, shards) */
	BS_STATUS_COUNT
} bs_status;

/* Size of the message buffer in bs_error, including the terminating NUL. */
#define BS_ERROR_MSG_MAX 512

/*
 * An error record owned by the caller (usually on its stack).
 * key:  the parameter involved, or "" when none is.
 * msg:  one human sentence, without location prefix and without newline.
 */
typedef struct bs_error {
	bs_status status;
	char key[96];
	char msg[BS_ERROR_MSG_MAX];
} bs_error;

/* Short, static, never-NULL description of a status ("out of range"). */
const char *bs_strerror(int status);

/* Clear an error record to BS_OK with empty strings. NULL is allowed. */
void bs_error_clear(bs_error *err);

/*
 * Fill err (if non-NULL) with status, key and a printf-style message, and
 * return status, so that callers can write `return bs_error_set(...)`.
 */
int bs_error_set(bs_error *err, int status, const char *key,
		 const char *fmt, ...)
	__attribute__((format(printf, 4, 5)));

#endif /* BS_STATUS_H */
