/* dp54.c - placeholder until the adaptive stepper lands (issue 3). */
#include "dp54.h"

int bs_dp54_init(struct bs_sim *sim, bs_error *err)
{
	(void)sim;
	return bs_error_set(err, BS_ERR_INVALID, "solver.method",
			    "solver.method = \"dp54\" is not available in this build");
}

int bs_dp54_step(struct bs_sim *sim, bs_error *err)
{
	return bs_dp54_init(sim, err);
}
