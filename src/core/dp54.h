/*
 * dp54.h - the adaptive Dormand-Prince 5(4) stepper (private to the core).
 */
#ifndef BS_DP54_H
#define BS_DP54_H

#include "sim_internal.h"

/* Set up the method state in sim (tolerances, first step). */
int bs_dp54_init(struct bs_sim *sim, bs_error *err);

/* One accepted step, landing exactly on defect edges; fills sim->last. */
int bs_dp54_step(struct bs_sim *sim, bs_error *err);

#endif /* BS_DP54_H */
