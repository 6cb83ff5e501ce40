/*
 * system_bearing.h - the 2-DOF bearing model (model.h) as a bs_system.
 *
 * State {x, y, vx, vy}; events are the defect edges; the piece of an
 * inter-edge interval is the defect membership mask of bs_model.  Ball
 * tables (cos, sin of every ball angle) depend on t alone, so the system
 * keeps the last few by time and the stages of a step that share a time
 * share them.  On full steps of a uniform grid it advances the cage angle
 * by a precomputed rotation instead of a sincos (resynchronised exactly
 * every BS_BEARING_RESYNC_STEPS steps), as the paper case has always done.
 */
#ifndef BS_SYSTEM_BEARING_H
#define BS_SYSTEM_BEARING_H

#include "bearingsim/model.h"
#include "bearingsim/system.h"
#include "model_deriv.h"

/*
 * Exact cage angles are recomputed every this many grid steps; in between,
 * the angle advances by rotating with the precomputed half-step rotation,
 * which replaces two sincos calls per step by eight multiplications.  The
 * round-off drift over one period stays below 1e-14 rad.  (The fused rk4
 * kernel, bearing_rk4.c, follows the same schedule.)
 */
#define BS_BEARING_RESYNC_STEPS 64

/* Exact tables kept for lookup by time besides the three of the grid fast
 * path (the last two made are looked up). */
#define BS_BEARING_RING 4

/*
 * State layout.  Without the path: {x, y, vx, vy} of the shaft.  With it,
 * 10 components: the shaft's absolute {x, y, vx, vy}, the housing's
 * {xp, yp, vxp, vyp}, the resonator's vertical {yr, vyr}.
 */
enum {
	BS_STATE_SHAFT = 0, BS_STATE_HOUSING = 4, BS_STATE_RESONATOR = 8,
	BS_STATE_DIM = 4, BS_STATE_DIM_PATH = 10
};

/* The path's constants, SI (see bs_path in scenario.h). */
typedef struct bs_path_model {
	int enabled;
	double shaft_mass, load;    /* M (kg), W (N) */
	double inv_housing_mass;    /* 1/Mp */
	double kp, cp;              /* housing to ground */
	double inv_resonator_mass;  /* 1/mr */
	double kr, cr;              /* resonator to housing */
} bs_path_model;

typedef struct bs_bearing_system {
	bs_model m;
	bs_model_shortcut shortcut;  /* exact tables without needless defect tests */
	bs_path_model path;
	double rot_half[2];          /* cos, sin of the cage's turn in h/2 */
	bs_balls grid[3];            /* the grid fast path's tables */
	bs_balls *b0, *bm, *b1;      /* tables at a grid step's t0, middle, t1 */
	bs_balls ring[BS_BEARING_RING]; /* exact tables, replaced round robin */
	int ring_next;
	bs_slip_schedule slip;       /* with slip; m.slip points here */
} bs_bearing_system;

/*
 * Build the bearing system of a validated scenario in *bs and the bs_system
 * that points at it in *sys (bs must outlive every use): dimension 4, or 10
 * with the path to the sensor.  h (s) is the uniform grid step the fast
 * path rotates by (solver.step_s).  With slip, draws the cage-speed
 * schedule over the span from random.seed (heap, freed by
 * bs_bearing_system_done).  Returns BS_OK or BS_ERR_NOMEM.
 */
int bs_bearing_system_init(bs_bearing_system *bs, const bs_scenario *sc, const bs_derived *d,
			   double h, bs_system *sys, bs_error *err);

/* Free what bs_bearing_system_init allocated; bs may be zeroed. */
void bs_bearing_system_done(bs_bearing_system *bs);

/*
 * Reference angular frequency (rad/s) that turns a displacement tolerance
 * into a velocity tolerance: sqrt(1.5 W / (delta_s M)) with
 * delta_s = (W/K)^(2/3), the natural frequency of one ball carrying the load.
 */
double bs_bearing_omega_ref(const bs_model *m);

/*
 * dp54 absolute tolerances of the dim components of the state: atol_m (m)
 * for displacements, atol_m * omega_ref (m/s) for velocities, so that both
 * are held to the same physical accuracy for an oscillation at omega_ref.
 */
void bs_bearing_atol(const bs_model *m, int dim, double atol_m, double *atol);

/*
 * The initial state of a scenario (dim values): the shaft at initial.*
 * relative to the housing, the housing and resonator at rest in their
 * static deflection under the load, -W / kp.
 */
void bs_bearing_initial_state(const bs_bearing_system *bs, const bs_scenario *sc, double *y0);

#endif /* BS_SYSTEM_BEARING_H */
