/* atomic_file.c - temporary file + rename (see atomic_file.h). */
#include "io/atomic_file.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int bs_atomic_open(bs_atomic_file *af, const char *path, bs_error *err)
{
	memset(af, 0, sizeof *af);
	size_t len = strlen(path);
	af->path = strdup(path);
	af->tmp_path = malloc(len + 16);
	if (!af->path || !af->tmp_path) {
		bs_atomic_abort(af);
		return bs_error_set(err, BS_ERR_NOMEM, "", "%s: out of memory", path);
	}
	snprintf(af->tmp_path, len + 16, "%s.tmpXXXXXX", path);
	int fd = mkstemp(af->tmp_path);
	if (fd < 0) {
		int e = errno;
		free(af->tmp_path);
		af->tmp_path = NULL;
		bs_atomic_abort(af);
		return bs_error_set(err, BS_ERR_IO, "", "%s: cannot create: %s", path, strerror(e));
	}
	/* mkstemp makes the file 0600; give it the usual umask-governed mode. */
	mode_t mask = umask(0);
	umask(mask);
	fchmod(fd, 0666 & ~mask);
	af->fp = fdopen(fd, "wb");
	if (!af->fp) {
		int e = errno;
		close(fd);
		bs_atomic_abort(af);
		return bs_error_set(err, BS_ERR_IO, "", "%s: cannot open: %s", path, strerror(e));
	}
	return BS_OK;
}

int bs_atomic_commit(bs_atomic_file *af, bs_error *err)
{
	int bad = ferror(af->fp);
	int e = bad ? EIO : 0;
	if (fflush(af->fp) != 0 && !e)
		e = errno;
	if (fsync(fileno(af->fp)) != 0 && !e && errno != EINVAL)
		e = errno;
	if (fclose(af->fp) != 0 && !e)
		e = errno;
	af->fp = NULL;
	if (!e && rename(af->tmp_path, af->path) != 0)
		e = errno;
	if (e) {
		char path[1024];
		snprintf(path, sizeof path, "%s", af->path);
		bs_atomic_abort(af);
		return bs_error_set(err, BS_ERR_IO, "", "%s: cannot write: %s", path, strerror(e));
	}
	free(af->tmp_path);
	free(af->path);
	memset(af, 0, sizeof *af);
	return BS_OK;
}

void bs_atomic_abort(bs_atomic_file *af)
{
	if (af->fp)
		fclose(af->fp);
	if (af->tmp_path)
		unlink(af->tmp_path);
	free(af->tmp_path);
	free(af->path);
	memset(af, 0, sizeof *af);
}
