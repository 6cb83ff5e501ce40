/*
 * sim_internal.h - the inside of bs_sim, shared by the steppers
 * (sim.c: rk4 and rk4-aligned; dp54.c) and nothing else.
 */
#ifndef BS_SIM_INTERNAL_H
#define BS_SIM_INTERNAL_H

#include "bearingsim/solver.h"

struct bs_sim;

/* The step just taken, [t0, t1]; what the sampler needs to fill the trace. */
typedef struct bs_step {
	double t0, t1;        /* s */
	double s0[4], f0[4];  /* state and derivative at t0 (the step's membership) */
	double s1[4], f1[4];  /* at t1 (left limit at an edge) */
	int f1_by_time;       /* f1 is also the by-time derivative at t1 */
	/* Continuous extension on [t0, t1]; NULL means cubic Hermite on s, f. */
	void (*dense)(const struct bs_sim *sim, double t, double s[4]);
} bs_step;

struct bs_sim {
	bs_scenario sc;
	bs_derived d;
	bs_model m;
	double h;             /* nominal step, s */
	double t_end;         /* end of the span, s */
	long n_grid;          /* steps of the uniform grid n*h (rk4, rk4-aligned) */

	double t;             /* current time, s */
	double s[4];          /* current state */
	long n;               /* grid index reached: t == n*h unless on an edge */
	double f[4];          /* derivative at (t, s) under f_mask, when f_valid */
	uint64_t f_mask;
	int f_valid;
	uint64_t mask;        /* defect membership of the current inter-edge interval */
	int mask_valid;
	bs_balls tables[3];   /* ball tables at a step's three distinct times, */
	bs_balls *b0, *bm, *b1; /* rotated by pointer: a table is 1 KiB */
	double rot_half[2];   /* cos, sin of the cage's turn in h/2 */

	bs_step last;
	bs_trace tr;
	size_t k;             /* next trace sample to fill */
	double sample_tol;    /* s: a sample this close to a step end is that end */
	double sample_dt;     /* s, 1 / sample rate */
	int trace_taken;
	bs_solver_stats stats;

	void *method_state;   /* per-method data (dp54) */
	void (*method_free)(void *state);
};

/* One step of each method: fills sim->last and moves sim->t, sim->s on. */
int bs_sim_step_rk4(struct bs_sim *sim, bs_error *err);
int bs_sim_step_rk4_aligned(struct bs_sim *sim, bs_error *err);

/* Grid time n*h, with the last grid point exactly at the end of the span. */
double bs_sim_grid_time(const struct bs_sim *sim, long n);

#endif /* BS_SIM_INTERNAL_H */
