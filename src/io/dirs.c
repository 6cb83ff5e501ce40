/* dirs.c - mkdir -p. */
#include "io/dirs.h"

#include <errno.h>
#include <string.h>
#include <sys/stat.h>

int bs_make_dirs(const char *dir, bs_error *err)
{
	char path[4096];
	size_t n = strlen(dir);
	if (n == 0 || n >= sizeof path)
		return bs_error_set(err, BS_ERR_IO, "", "folder \"%s\" is not usable", dir);
	memcpy(path, dir, n + 1);
	for (size_t i = 1; i <= n; i++) {
		if (path[i] != '/' && path[i] != '\0')
			continue;
		char c = path[i];
		path[i] = '\0';
		if (mkdir(path, 0777) && errno != EEXIST)
			return bs_error_set(err, BS_ERR_IO, "", "cannot create folder %s: %s", path,
					    strerror(errno));
		path[i] = c;
	}
	struct stat sb;
	if (stat(dir, &sb) || !S_ISDIR(sb.st_mode))
		return bs_error_set(err, BS_ERR_IO, "", "%s is not a folder", dir);
	return BS_OK;
}
