/*
 * dp54.h - the adaptive Dormand-Prince 5(4) stepper (private to the core).
 *
 * Used through bs_sim (solver.method = "dp54"); see dp54.c for the method,
 * its references and how tolerances and defect edges are treated.
 */
#ifndef BS_DP54_H
#define BS_DP54_H

#include "sim_internal.h"

/* atol_m = 0 means rtol times this displacement (m). */
#define BS_DP54_AUTO_ATOL_SCALE 1e-5

/*
 * Set up the method state in sim: tolerances from sc.solver (rtol, atol_m;
 * atol_m = 0 means rtol * BS_DP54_AUTO_ATOL_SCALE; velocities get
 * atol * bs_dp54_omega_ref), largest step solver.step_s.
 * The first step is chosen on the first bs_dp54_step.  Returns BS_OK,
 * BS_ERR_RANGE for non-positive tolerances, BS_ERR_NOMEM.  The state is
 * owned by sim (freed by bs_sim_free).
 */
int bs_dp54_init(struct bs_sim *sim, bs_error *err);

/*
 * One accepted step (after any rejected trials), landing exactly on defect
 * edges and on the end of the span; fills sim->last with the step and its
 * continuous extension (sim->last.dense, 4th order, valid on [t0, t1] until
 * the next step).  Returns BS_OK, or BS_ERR_DIVERGED when the step size
 * falls below the resolution of t.
 */
int bs_dp54_step(struct bs_sim *sim, bs_error *err);

/*
 * Make the next trial step h (s), still bounded by solver.step_s, edges and
 * the end of the span (for tests that need a step of known size).
 */
void bs_dp54_set_next_step(struct bs_sim *sim, double h);

/*
 * Reference angular frequency (rad/s) that turns the displacement tolerance
 * into the velocity tolerance: sqrt(1.5 W / (delta_s M)) with
 * delta_s = (W/K)^(2/3), the natural frequency of one ball carrying the load.
 */
double bs_dp54_omega_ref(const bs_model *m);

#endif /* BS_DP54_H */
