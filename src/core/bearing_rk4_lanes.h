/*
 * bearing_rk4_lanes.h - the fused rk4 kernel (bearing_rk4.h) over several
 * simulations at once, private to the core.
 *
 * Ensemble members differ only in their initial state: their ball tables
 * at every time are the same, and their steps are independent.  This
 * kernel makes each step's two tables once and advances up to
 * BS_LANES_MAX members through the four stages side by side, one member per
 * lane of a vector (AVX2 where the processor has it, else a portable loop
 * doing the same operations).  One member's chain of stages is bound by the
 * latency of its square roots; several members fill those stalls.  Each
 * lane repeats, operation for operation and in the same order, what
 * bs_model_deriv_inline and the single kernel do, so every member's trace,
 * state and statistics are bit-identical to running it alone
 * (tests/test_bearing_rk4_lanes.c).
 */
#ifndef BS_BEARING_RK4_LANES_H
#define BS_BEARING_RK4_LANES_H

#include "bearingsim/status.h"

struct bs_sim;

#define BS_LANES_MAX 4

typedef enum bs_lanes_isa {
	BS_LANES_AUTO,      /* AVX2 when the processor has it, else portable */
	BS_LANES_PORTABLE,  /* plain C, one lane after the other */
	BS_LANES_AVX2
} bs_lanes_isa;

/* The instruction set BS_LANES_AUTO picks on this processor. */
bs_lanes_isa bs_lanes_isa_chosen(void);

/*
 * 1 when sim[0 .. n-1] (n <= BS_LANES_MAX) can share the kernel: each is
 * served by the single kernel, none has slip, each samples at every step
 * end, and their models, grids and windows are the same.
 */
int bs_bearing_rk4_lanes_compatible(struct bs_sim *const *sim, int n);

/*
 * Advance every sim of a compatible group by full grid steps while the
 * time is below stop (s) and the next step is not the grid's last, leaving
 * each exactly as bs_bearing_rk4_advance would.  The group must be at one
 * time and grid step.  Takes no step when one of them cannot start there
 * (the caller then takes a generic step for each) and stops before a step
 * that one of them would diverge in or that would need a sample inside it,
 * so that the caller's single path then says so.  Returns the steps taken.
 */
long bs_bearing_rk4_lanes_advance(struct bs_sim *const *sim, int n, double stop,
				  bs_lanes_isa isa);

#endif /* BS_BEARING_RK4_LANES_H */
