/*
 * trace.h - the sampled analysis window of one run.
 *
 * Samples are uniform: t_k = t0 + k / fs for k = 0 .. n-1.  Accelerations
 * come from the equations of motion (eq. 7) at the sampled state, never from
 * differentiating samples.
 */
#ifndef BS_TRACE_H
#define BS_TRACE_H

#include <stddef.h>

typedef struct bs_trace {
	size_t n;        /* number of samples */
	double t0;       /* time of sample 0, s */
	double fs;       /* sample rate, Hz */
	double *x, *y;   /* displacement, m */
	double *vx, *vy; /* velocity, m/s */
	double *ax, *ay; /* acceleration, m/s^2 */
	/* With the path to the sensor (else NULL): vertical displacement and
	 * acceleration of the housing and of the sensor's resonator. */
	double *housing_y, *housing_a;  /* m, m/s^2 */
	double *sensor_y, *sensor_a;    /* m, m/s^2 */
} bs_trace;

/*
 * Allocate room for n samples (all six channels in one block, zeroed).
 * Returns BS_OK or BS_ERR_NOMEM (tr is then empty).  The channels belong to
 * tr: release them with bs_trace_done, never free().
 */
int bs_trace_init(bs_trace *tr, size_t n, double t0, double fs);

/*
 * Add the four path channels (one block) to an initialised trace.
 * Returns BS_OK or BS_ERR_NOMEM (the trace is then unchanged).
 */
int bs_trace_add_path(bs_trace *tr);

/*
 * The displacement and acceleration channels of output (bs_output): the
 * shaft's y, ay, or the housing's or sensor's when the trace has them
 * (the shaft's otherwise).  The pointers are owned by tr.
 */
void bs_trace_output(const bs_trace *tr, int output, const double **y, const double **a);

/* Release the channels; tr becomes empty.  Safe on an empty or zeroed trace. */
void bs_trace_done(bs_trace *tr);

/* Time of sample k, s. */
static inline double bs_trace_time(const bs_trace *tr, size_t k)
{
	return tr->t0 + (double)k / tr->fs;
}

#endif /* BS_TRACE_H */
