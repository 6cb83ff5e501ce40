/*
 * sim_internal.h - the inside of bs_sim (sim.c), for white-box tests only.
 */
#ifndef BS_SIM_INTERNAL_H
#define BS_SIM_INTERNAL_H

#include <math.h>

#include "bearingsim/solver.h"
#include "bearingsim/stepper.h"
#include "system_bearing.h"

/* A state this far from the centre (m) has left the model's validity. */
#define BS_DIVERGED_DISPLACEMENT 0.1

struct bs_sim {
	bs_scenario sc;
	bs_derived d;
	bs_bearing_system bearing; /* the system's context */
	bs_system sys;
	bs_stepper *st;            /* the chosen method over sys */

	bs_trace tr;
	size_t k;             /* next trace sample to fill */
	double sample_tol;    /* s: a sample this close to a step end is that end */
	double sample_dt;     /* s, 1 / sample rate */
	int generic_only;     /* tests: never the fused rk4 kernel (bearing_rk4.h) */
	int lanes_isa;        /* tests: the lanes kernel's instruction set, as
			       * bs_lanes_isa (0 = auto); read from a group's first */
};

/* 1 when the shaft's state s = {x, y, vx, vy} is not finite or has left
 * the model's validity (BS_DIVERGED_DISPLACEMENT). */
static inline int bs_sim_diverged(const double *s)
{
	return !(isfinite(s[0]) && isfinite(s[1]) && isfinite(s[2]) && isfinite(s[3])) ||
	       fabs(s[0]) > BS_DIVERGED_DISPLACEMENT || fabs(s[1]) > BS_DIVERGED_DISPLACEMENT;
}

/*
 * bs_sim_advance for sim[0 .. n-1] (at most BS_LANES_MAX, bearing_rk4_lanes.h),
 * all started at the same time: side by side in the lanes kernel when they
 * are compatible, else one after the other.  On failure *failed is the
 * lowest member that fails (err[*failed] says why), as separate advances
 * would find it.  Each member ends bit-identical to its own bs_sim_advance.
 */
int bs_sim_advance_group(bs_sim *const *sim, int n, double t_stop, int *failed, bs_error *err);

/* Fills err for a solution that diverged at t (s); returns BS_ERR_DIVERGED. */
int bs_sim_diverged_error(double t, bs_error *err);

/* Trace sample k: the shaft's state s and derivative f (acceleration f[2], f[3]). */
static inline void bs_sim_store_shaft(bs_trace *tr, size_t k, const double *s, const double *f)
{
	tr->x[k] = s[0];
	tr->y[k] = s[1];
	tr->vx[k] = s[2];
	tr->vy[k] = s[3];
	tr->ax[k] = f[2];
	tr->ay[k] = f[3];
}

#endif /* BS_SIM_INTERNAL_H */
