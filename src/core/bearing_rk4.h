/*
 * bearing_rk4.h - the fused fixed-step RK4 kernel: the bearing system's
 * fast path for the paper's scheme (solver.method = rk4), private to the
 * core.
 *
 * bs_sim_advance (sim.c) steps any method over any system through the
 * stepper's method table: a function-pointer call per stage, a table
 * lookup by time per evaluation, the step copied out for the sampler, the
 * sampler deciding per sample.  For rk4 over the bearing without the path
 * to the sensor this kernel does the same arithmetic in one loop: the state
 * in locals, eq. (7) inlined (model_deriv.h), the ball tables made where
 * the system makes them (turned by the half-step rotation, exact every
 * BS_BEARING_RESYNC_STEPS steps or under slip) but without their defect
 * tests when the closed form of the ball angles shows no ball near an
 * outer-race defect, each sample on a step end written straight into the
 * trace.  Every number is bit-identical to the
 * generic path (tests/test_bearing_rk4.c compares whole traces).
 */
#ifndef BS_BEARING_RK4_H
#define BS_BEARING_RK4_H

#include "bearingsim/status.h"

struct bs_sim;

/* 1 when the kernel serves sim (method rk4, the bearing without the path). */
int bs_bearing_rk4_serves(const struct bs_sim *sim);

/*
 * Advance sim by full grid steps while its time is below stop (s) and the
 * next step is not the grid's last, leaving the stepper, the system's
 * tables and the trace exactly as the generic path would.  Takes no step
 * (returns BS_OK) when it cannot start here: the derivative at the start
 * is not known or its ball table is not kept; the caller then takes a
 * generic step.  Returns BS_OK, or BS_ERR_DIVERGED with err as
 * bs_sim_advance words it.
 */
int bs_bearing_rk4_advance(struct bs_sim *sim, double stop, bs_error *err);

/*
 * The kernel's parts that the lanes kernel (bearing_rk4_lanes.h) shares, so
 * that both make the same tables by the same arithmetic.
 */
#include "bearingsim/model.h"
#include "bearingsim/stepper.h"
#include "model_deriv.h"
#include "system_bearing.h"

/* The table that the system's table_at would find for t without making
 * one, or NULL. */
const bs_balls *bs_bearing_rk4_kept_table(const bs_bearing_system *bs, double t);

/* The tables at the middle (tm) and end (t1) of grid step n from b0, the
 * one at its start, as the system would make them. */
void bs_bearing_rk4_step_tables(const bs_bearing_system *bs, long n, const bs_balls *b0,
				double tm, double t1, bs_balls *bm, bs_balls *b1);

/* The step record that the sampler's dense output reads (stepper.h). */
void bs_bearing_rk4_set_last(bs_step *ls, double t0, double t1, const double *s0,
			     const double *f0, const double *s1, const double *f1);

#endif /* BS_BEARING_RK4_H */
