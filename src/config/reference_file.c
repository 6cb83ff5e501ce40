/* reference_file.c - the `reference` group of a scenario file. */
#include "config/reference_file.h"

#include <libconfig.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bearingsim/metric_table.h"

int bs_reference_load(const char *path, bs_reference *ref, bs_error *err)
{
	static _Thread_local char source[64];
	size_t n;
	const bs_metric_def *defs = bs_metric_defs(&n);
	ref->source = NULL;
	for (size_t i = 0; i < sizeof ref->value / sizeof ref->value[0]; i++)
		ref->value[i] = NAN;

	config_t cfg;
	int rc = BS_OK;
	config_init(&cfg);
	if (config_read_file(&cfg, path) != CONFIG_TRUE) {
		rc = bs_error_set(err, BS_ERR_PARSE, "", "%s:%d: %s", path,
				  config_error_line(&cfg), config_error_text(&cfg));
		goto out;
	}
	config_setting_t *g = config_lookup(&cfg, "reference");
	if (!g)
		goto out;
	for (int i = 0; i < config_setting_length(g); i++) {
		config_setting_t *s = config_setting_get_elem(g, (unsigned)i);
		const char *name = config_setting_name(s);
		int line = config_setting_source_line(s);
		int type = config_setting_type(s);
		if (strcmp(name, "source") == 0 && type == CONFIG_TYPE_STRING) {
			snprintf(source, sizeof source, "%s", config_setting_get_string(s));
			continue;
		}
		const bs_metric_def *m = bs_metric_find(name);
		if (!m) {
			rc = bs_error_set(err, BS_ERR_UNKNOWN_KEY, name,
					  "%s:%d: reference.%s is not a metric", path, line, name);
			goto out;
		}
		if (type != CONFIG_TYPE_FLOAT && type != CONFIG_TYPE_INT && type != CONFIG_TYPE_INT64) {
			rc = bs_error_set(err, BS_ERR_TYPE, name,
					  "%s:%d: reference.%s takes a number (SI units)", path, line, name);
			goto out;
		}
		ref->value[m - defs] = config_setting_get_float(s);
		if (type != CONFIG_TYPE_FLOAT)
			ref->value[m - defs] = (double)config_setting_get_int64(s);
	}
	ref->source = source[0] ? source : "reference";
out:
	config_destroy(&cfg);
	return rc;
}
