/* status.c - status strings and the error record. */
#include "bearingsim/status.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static const char *const status_text[BS_STATUS_COUNT] = {
	[BS_OK] = "success",
	[BS_ERR_NOMEM] = "out of memory",
	[BS_ERR_UNKNOWN_KEY] = "unknown parameter",
	[BS_ERR_TYPE] = "wrong type",
	[BS_ERR_RANGE] = "out of range",
	[BS_ERR_PARSE] = "malformed input",
	[BS_ERR_INVALID] = "inconsistent parameters",
	[BS_ERR_IO] = "input/output error",
	[BS_ERR_CANCELLED] = "cancelled",
	[BS_ERR_DIVERGED] = "solution diverged",
	[BS_ERR_FFT] = "FFT planning failed",
	[BS_ERR_MISMATCH] = "parts do not match",
};

const char *bs_strerror(int status)
{
	if (status < 0 || status >= BS_STATUS_COUNT || !status_text[status])
		return "unknown error";
	return status_text[status];
}

void bs_error_clear(bs_error *err)
{
	if (!err)
		return;
	err->status = BS_OK;
	err->key[0] = '\0';
	err->msg[0] = '\0';
}

int bs_error_set(bs_error *err, int status, const char *key, const char *fmt, ...)
{
	if (!err)
		return status;
	err->status = (bs_status)status;
	snprintf(err->key, sizeof err->key, "%s", key ? key : "");
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(err->msg, sizeof err->msg, fmt, ap);
	va_end(ap);
	return status;
}
