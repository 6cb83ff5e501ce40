/*
 * signal_mat.c - MATLAB .mat files (v4, v5, v7.3 through libmatio), with
 * CWRU's variable naming (see signal_reader.h).
 */
#include "io/signal_source.h"
#include "io/signal_mat_screen.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <matio.h>

/* libmatio reports problems on stderr by default; ours say it better. */
static void quiet_log(int level, char *message)
{
	(void)level;
	(void)message;
}

static int ends_with(const char *s, const char *tail)
{
	size_t n = strlen(s), t = strlen(tail);
	return n >= t && strcmp(s + n - t, tail) == 0;
}

static int is_numeric_class(enum matio_classes c)
{
	return c >= MAT_C_DOUBLE && c <= MAT_C_UINT64;
}

/* Elements of v; 0 when its dimensions are missing or their product overflows. */
static size_t numel(const matvar_t *v)
{
	size_t n = 1;
	if (v->rank <= 0 || !v->dims)
		return 0;
	for (int i = 0; i < v->rank; i++) {
		if (v->dims[i] && n > SIZE_MAX / v->dims[i])
			return 0;
		n *= v->dims[i];
	}
	return n;
}

/* The element type a numeric class's data must be stored as. */
static enum matio_types class_data_type(enum matio_classes c)
{
	switch (c) {
	case MAT_C_DOUBLE: return MAT_T_DOUBLE;
	case MAT_C_SINGLE: return MAT_T_SINGLE;
	case MAT_C_INT8: return MAT_T_INT8;
	case MAT_C_UINT8: return MAT_T_UINT8;
	case MAT_C_INT16: return MAT_T_INT16;
	case MAT_C_UINT16: return MAT_T_UINT16;
	case MAT_C_INT32: return MAT_T_INT32;
	case MAT_C_UINT32: return MAT_T_UINT32;
	case MAT_C_INT64: return MAT_T_INT64;
	case MAT_C_UINT64: return MAT_T_UINT64;
	default: return MAT_T_UNKNOWN;
	}
}

/* A real numeric vector (one dimension > 1, the others 1). */
static int is_vector(const matvar_t *v)
{
	if (!is_numeric_class(v->class_type) || v->isComplex || v->rank != 2)
		return 0;
	return (v->dims[0] == 1 || v->dims[1] == 1) && numel(v) > 1;
}

static int is_scalar(const matvar_t *v)
{
	return is_numeric_class(v->class_type) && !v->isComplex && numel(v) == 1;
}

/* Element i of a numeric variable's data as a double. */
static double element(const matvar_t *v, size_t i)
{
	const void *d = v->data;
	switch (v->class_type) {
	case MAT_C_DOUBLE: return ((const double *)d)[i];
	case MAT_C_SINGLE: return ((const float *)d)[i];
	case MAT_C_INT8: return ((const int8_t *)d)[i];
	case MAT_C_UINT8: return ((const uint8_t *)d)[i];
	case MAT_C_INT16: return ((const int16_t *)d)[i];
	case MAT_C_UINT16: return ((const uint16_t *)d)[i];
	case MAT_C_INT32: return ((const int32_t *)d)[i];
	case MAT_C_UINT32: return ((const uint32_t *)d)[i];
	case MAT_C_INT64: return (double)((const int64_t *)d)[i];
	case MAT_C_UINT64: return (double)((const uint64_t *)d)[i];
	default: return NAN;
	}
}

static const char *version_name(enum mat_ft v)
{
	return v == MAT_FT_MAT73 ? "MAT v7.3" : v == MAT_FT_MAT5 ? "MAT v5" :
	       v == MAT_FT_MAT4 ? "MAT v4" : "MAT";
}

/* Read a variable fully; NULL when libmatio cannot (damaged or truncated). */
static matvar_t *read_var(mat_t *mat, const char *name)
{
	matvar_t *v = Mat_VarRead(mat, name);
	/* A damaged file can leave a variable whose element type, element size
	 * or byte count disagree with its class and dimensions (a fuzzer found
	 * a "double" scalar backed by 1 byte): element() trusts all three. */
	size_t size = v ? (size_t)Mat_SizeOfClass(v->class_type) : 0;
	if (v && (!v->data || !is_numeric_class(v->class_type) || numel(v) == 0 ||
		  v->data_type != class_data_type(v->class_type) ||
		  (size_t)v->data_size != size || size == 0 || numel(v) > v->nbytes / size)) {
		Mat_VarFree(v);
		return NULL;
	}
	return v;
}

int bs_signal_open_mat(const char *path, const bs_signal_request *req, bs_signal_reader **out,
		       bs_signal_info *info, bs_error *err)
{
	/* libmatio allocates whatever sizes the file declares: check them first. */
	int screened = bs_mat_screen(path, req->max_bytes ? req->max_bytes : BS_SIGNAL_MAX_BYTES,
				     err);
	if (screened)
		return screened;
	Mat_LogInitFunc("bearingsim", quiet_log);
	mat_t *mat = Mat_Open(path, MAT_ACC_RDONLY);
	if (!mat)
		return bs_error_set(err, BS_ERR_PARSE, "", "not a MATLAB file libmatio can read "
				    "(expected a .mat of version 4, 5 or 7.3)");
	snprintf(info->format, sizeof info->format, "%s", version_name(Mat_GetVersion(mat)));
	/* One walk over the headers: candidates, RPM and rate variables. */
	char names[4096] = "", chosen[128] = "", only[128] = "", rate_name[64] = "";
	int vectors = 0, rc = BS_OK;
	const char *want = req->channel;
	char suffix[16] = "";
	if (!want || strcmp(want, "DE") == 0 || strcmp(want, "FE") == 0 || strcmp(want, "BA") == 0)
		snprintf(suffix, sizeof suffix, "_%s_time", want ? want : "DE");
	matvar_t *v;
	while ((v = Mat_VarReadNextInfo(mat)) != NULL) {
		const char *name = v->name ? v->name : "";
		if (is_vector(v)) {
			vectors++;
			snprintf(only, sizeof only, "%s", name);
			size_t used = strlen(names);
			snprintf(names + used, sizeof names - used, "%s%s", used ? ", " : "", name);
			if (!chosen[0] && (suffix[0] ? ends_with(name, suffix) : strcmp(name, want) == 0))
				snprintf(chosen, sizeof chosen, "%s", name);
		} else if (is_scalar(v) && ends_with(name, "RPM") && !info->rpm_variable[0]) {
			snprintf(info->rpm_variable, sizeof info->rpm_variable, "%s", name);
		} else if (is_scalar(v) && (strcmp(name, "fs") == 0 || strcmp(name, "Fs") == 0 ||
					    strcmp(name, "sample_rate") == 0)) {
			snprintf(rate_name, sizeof rate_name, "%s", name);
		}
		Mat_VarFree(v);
	}
	if (!chosen[0] && !req->channel && vectors == 1)
		snprintf(chosen, sizeof chosen, "%s", only);
	if (!chosen[0]) {
		if (vectors == 0)
			rc = bs_error_set(err, BS_ERR_TYPE, "channel", "no numeric vector in the file; "
					  "expected a real vector variable such as X130_DE_time");
		else if (req->channel && suffix[0])
			rc = bs_error_set(err, BS_ERR_UNKNOWN_KEY, "channel", "no CWRU variable *%s; "
					  "the numeric vectors are: %s", suffix, names);
		else if (req->channel)
			rc = bs_error_set(err, BS_ERR_UNKNOWN_KEY, "channel", "no numeric vector \"%s\"; "
					  "the numeric vectors are: %s", req->channel, names);
		else
			rc = bs_error_set(err, BS_ERR_UNKNOWN_KEY, "channel", "no drive-end (*_DE_time) "
					  "variable and %d vectors: pick one with --channel "
					  "(available: %s)", vectors, names);
		Mat_Close(mat);
		return rc;
	}
	snprintf(info->channel, sizeof info->channel, "%s", chosen);

	if (info->rpm_variable[0]) {
		matvar_t *r = read_var(mat, info->rpm_variable);
		info->rpm = r ? element(r, 0) : NAN;
		Mat_VarFree(r);
		if (!(info->rpm > 0 && info->rpm < 1e6)) { /* a junk RPM is as good as none */
			info->rpm = NAN;
			info->rpm_variable[0] = '\0';
		}
	}
	double fs = req->fs;
	if (fs == 0 && rate_name[0]) {
		matvar_t *r = read_var(mat, rate_name);
		fs = r ? element(r, 0) : NAN;
		Mat_VarFree(r);
		char what[96];
		snprintf(what, sizeof what, "variable \"%s\":", rate_name);
		if (bs_signal_check_rate(fs, what, err)) {
			Mat_Close(mat);
			return BS_ERR_RANGE;
		}
	}
	if (fs == 0) {
		Mat_Close(mat);
		return bs_error_set(err, BS_ERR_RANGE, "fs", "variable \"%s\": the file holds no sample "
				    "rate (no fs variable); give --fs HZ (CWRU records are 12000 or "
				    "48000 Hz)", chosen);
	}
	info->fs = fs;

	matvar_t *data = read_var(mat, chosen);
	Mat_Close(mat);
	if (!data)
		return bs_error_set(err, BS_ERR_IO, "", "variable \"%s\": truncated or damaged data",
				    chosen);
	size_t n = numel(data);
	double *x = malloc(n * sizeof *x);
	if (!x) {
		Mat_VarFree(data);
		return bs_error_set(err, BS_ERR_NOMEM, "", "variable \"%s\": %zu samples do not fit "
				    "in memory", chosen, n);
	}
	for (size_t i = 0; i < n; i++)
		x[i] = element(data, i);
	Mat_VarFree(data);
	info->frames = n;
	*out = bs_signal_reader_of_array(x, n, fs);
	return *out ? BS_OK : bs_error_set(err, BS_ERR_NOMEM, "", "out of memory");
}
