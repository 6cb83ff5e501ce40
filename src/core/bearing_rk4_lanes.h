/*
 * bearing_rk4_lanes.h - the fused rk4 kernel (bearing_rk4.h) over several
 * simulations at once, private to the core.
 *
 * Ensemble members differ only in their initial state: their ball tables
 * at every time are the same, and their steps are independent.  This
 * kernel makes each step's two tables once and advances its members through
 * the four stages side by side, one member per lane of a vector (AVX-512
 * or AVX2 where the processor has it, else a portable loop doing the same
 * operations).  One member's chain of stages is bound by the
 * latency of its square roots; several members fill those stalls.  AVX-512
 * takes 8 members a loop, AVX2 4, the portable loop 4; larger groups go
 * through in several such loops.  Each
 * lane repeats, operation for operation and in the same order, what
 * bs_model_deriv_inline and the single kernel do, so every member's trace,
 * state and statistics are bit-identical to running it alone
 * (tests/test_bearing_rk4_lanes.c).
 */
#ifndef BS_BEARING_RK4_LANES_H
#define BS_BEARING_RK4_LANES_H

#include "bearingsim/status.h"

struct bs_sim;

#define BS_LANES_MAX 8

typedef enum bs_lanes_isa {
	BS_LANES_AUTO,      /* the widest this processor has, else BS_LANES_SINGLE */
	BS_LANES_PORTABLE,  /* plain C, lane after lane: the loop's reference, on
			     * request only (tests), as it is slower than SINGLE */
	BS_LANES_AVX2,
	BS_LANES_AVX512,
	BS_LANES_SINGLE     /* no lanes: each member by the single kernel */
} bs_lanes_isa;

/* The instruction set BS_LANES_AUTO picks on this processor. */
bs_lanes_isa bs_lanes_isa_chosen(void);

/* 1 when this build and processor can run isa. */
int bs_lanes_isa_available(bs_lanes_isa isa);

/* Members one loop of isa advances (AUTO: of the chosen one; SINGLE: 1). */
int bs_lanes_width(bs_lanes_isa isa);

/* "avx512", "avx2", "portable" or "single" (static). */
const char *bs_lanes_isa_name(bs_lanes_isa isa);

/*
 * 1 when sim[0 .. n-1] (n <= BS_LANES_MAX) can share the kernel: each is
 * served by the single kernel, none has slip, each samples at every step
 * end, and their models, grids and windows are the same.
 */
int bs_bearing_rk4_lanes_compatible(struct bs_sim *const *sim, int n);

/*
 * Advance every sim of a compatible group of at most bs_lanes_width(isa)
 * members (isa must be available) by full grid steps while the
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
