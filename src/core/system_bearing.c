/*
 * system_bearing.c - the bearing model behind the bs_system interface:
 * right-hand side (eq. 7), events (defect edges), pieces (membership masks)
 * and the ball tables the stages share.
 */
#include "system_bearing.h"

#include "model_deriv.h"

#include <math.h>
#include <stdlib.h>

#include "rng.h"

double bs_bearing_omega_ref(const bs_model *m)
{
	double k = m->stiffness, w = m->load;
	double delta = w > 0 && k > 0 ? cbrt((w / k) * (w / k)) : 1e-6;
	double klin = 1.5 * k * sqrt(delta);
	return sqrt(klin * m->inv_mass);
}

void bs_bearing_atol(const bs_model *m, int dim, double atol_m, double *atol)
{
	double w = bs_bearing_omega_ref(m);
	/* Displacement, displacement, velocity, velocity per body; the
	 * resonator's pair is displacement, velocity. */
	static const int is_velocity[BS_STATE_DIM_PATH] = { 0, 0, 1, 1, 0, 0, 1, 1, 0, 1 };
	for (int j = 0; j < dim && j < BS_STATE_DIM_PATH; j++)
		atol[j] = is_velocity[j] ? atol_m * w : atol_m;
}

void bs_bearing_initial_state(const bs_bearing_system *bs, const bs_scenario *sc, double *y0)
{
	y0[0] = sc->initial.x;
	y0[1] = sc->initial.y;
	y0[2] = sc->initial.vx;
	y0[3] = sc->initial.vy;
	if (!bs->path.enabled)
		return;
	double yp = -bs->path.load / bs->path.kp;
	double h[6] = { 0, yp, 0, 0, yp, 0 }; /* xp, yp, vxp, vyp, yr, vyr */
	for (int j = 0; j < 6; j++)
		y0[BS_STATE_HOUSING + j] = h[j];
	y0[0] += h[0];
	y0[1] += h[1];
}

/*
 * table_at's slow path: the start table, the two tables made last (a dp54
 * step evaluates its end twice and starts where the last one ended), or a
 * new exact table.  A table is a function of t alone, so looking no further
 * costs a recomputation at worst, never a different number.
 */
static const bs_balls *table_lookup(bs_bearing_system *bs, double t)
{
	if (bs->b0->t == t)
		return bs->b0;
	int last = (bs->ring_next + BS_BEARING_RING - 1) % BS_BEARING_RING;
	if (bs->ring[last].t == t)
		return &bs->ring[last];
	int before = (last + BS_BEARING_RING - 1) % BS_BEARING_RING;
	if (bs->ring[before].t == t)
		return &bs->ring[before];
	bs_balls *b = &bs->ring[bs->ring_next];
	bs->ring_next = (bs->ring_next + 1) % BS_BEARING_RING;
	bs_model_balls_exact(&bs->m, &bs->shortcut, t, b);
	return b;
}

/* The table at time t: a kept one, or computed exactly into the ring.  The
 * stage tables are tested inline: this runs at every evaluation. */
static inline const bs_balls *table_at(bs_bearing_system *bs, double t)
{
	if (bs->bm->t == t)
		return bs->bm;
	if (bs->b1->t == t)
		return bs->b1;
	return table_lookup(bs, t);
}

static int rhs(void *ctx, double t, const double *y, uint64_t piece, double *dydt)
{
	bs_bearing_system *bs = ctx;
	bs_model_deriv_inline(&bs->m, table_at(bs, t), piece, y, dydt);
	return 0;
}

/*
 * With the path: the contacts act between shaft and housing, so eq. (7) is
 * evaluated on the relative motion (C is the bearing's, between the two),
 * and the housing carries the reaction on its support, plus the
 * resonator's pull (Sawalhi & Randall 2008, their pedestal and
 * high-frequency resonator):
 *   Mp xp'' = -Fx - kp xp - cp xp'
 *   Mp yp'' = -Fy - kp yp - cp yp' + kr (yr - yp) + cr (yr' - yp')
 *   mr yr'' = -kr (yr - yp) - cr (yr' - yp')
 * where (Fx, Fy) = M (x'', y'') + (0, W) is the bearing's force on the shaft.
 */
static int rhs_path(void *ctx, double t, const double *y, uint64_t piece, double *dydt)
{
	bs_bearing_system *bs = ctx;
	const bs_path_model *p = &bs->path;
	const double *h = y + BS_STATE_HOUSING, *r = y + BS_STATE_RESONATOR;
	double rel[4] = { y[0] - h[0], y[1] - h[1], y[2] - h[2], y[3] - h[3] }, d[4];
	bs_model_deriv(&bs->m, table_at(bs, t), piece, rel, d);
	dydt[0] = y[2];
	dydt[1] = y[3];
	dydt[2] = d[2];
	dydt[3] = d[3];
	double fx = p->shaft_mass * d[2], fy = p->shaft_mass * d[3] + p->load;
	double pull = p->kr * (r[0] - h[1]) + p->cr * (r[1] - h[3]);
	double *dh = dydt + BS_STATE_HOUSING, *dr = dydt + BS_STATE_RESONATOR;
	dh[0] = h[2];
	dh[1] = h[3];
	dh[2] = (-fx - p->kp * h[0] - p->cp * h[2]) * p->inv_housing_mass;
	dh[3] = (-fy - p->kp * h[1] - p->cp * h[3] + pull) * p->inv_housing_mass;
	dr[0] = r[1];
	dr[1] = -pull * p->inv_resonator_mass;
	return 0;
}

static double next_event(void *ctx, double t, double guard)
{
	const bs_bearing_system *bs = ctx;
	return bs_model_next_edge(&bs->m, t, guard);
}

static uint64_t piece(void *ctx, double t0, double t1)
{
	const bs_bearing_system *bs = ctx;
	return bs_model_membership(&bs->m, t0, t1);
}

/*
 * A full grid step: the tables at its middle and end are the start's cage
 * angle (ball 1's cos and sin, whatever the angle at t = 0) turned by h/2
 * and h (except every BS_BEARING_RESYNC_STEPS steps,
 * when they are left to table_at's exact sincos).
 */
static void begin_step(void *ctx, double t0, double t1, long grid_index)
{
	bs_bearing_system *bs = ctx;
	/* A slipping cage does not turn by a constant angle per step. */
	if (grid_index < 0 || grid_index % BS_BEARING_RESYNC_STEPS == 0 || bs->m.slip)
		return;
	const bs_balls *base = table_at(bs, t0);
	/* Two of the three grid tables that are not the base. */
	bs_balls *free_tab[2];
	int n = 0;
	for (int i = 0; i < 3 && n < 2; i++)
		if (&bs->grid[i] != base)
			free_tab[n++] = &bs->grid[i];
	bs->b0 = (bs_balls *)base;
	bs->bm = free_tab[0];
	bs->b1 = free_tab[1];
	double ch = bs->rot_half[0], sh = bs->rot_half[1];
	double c0 = base->c[0], s0 = base->s[0];
	double cm = c0 * ch - s0 * sh, sm = s0 * ch + c0 * sh;
	double tm = 0.5 * (t0 + t1);
	bs_model_balls_from(&bs->m, tm, bs_model_cage_angle(&bs->m, tm), cm, sm, bs->bm);
	bs_model_balls_from(&bs->m, t1, bs_model_cage_angle(&bs->m, t1), cm * ch - sm * sh,
			    sm * ch + cm * sh, bs->b1);
}

/*
 * The slip schedule (bs_slip): segments one ball pass long, cage speed
 * omega_c (1 - mean + jitter xi_k), xi_k standard normal from the seed
 * (stream 1; the noise draws stream 2), clipped at 4 sigma so the cage
 * never stops; the cage angle starts at initial.cage_deg.
 */
static int make_slip(bs_bearing_system *bs, const bs_scenario *sc, const bs_derived *d,
		     bs_error *err)
{
	bs_slip_schedule *sl = &bs->slip;
	sl->seg = 1 / d->freq.bpfo;
	sl->n = (size_t)ceil(bs_scenario_duration(sc) / sl->seg) + 2;
	sl->omega = malloc(2 * sl->n * sizeof *sl->omega);
	if (!sl->omega)
		return bs_error_set(err, BS_ERR_NOMEM, "slip.jitter_pct",
				    "cannot allocate the slip schedule");
	sl->phase = sl->omega + sl->n;
	bs_rng rng;
	bs_rng_init(&rng, (uint64_t)sc->random.seed, 1);
	double phase = bs->m.cage0;
	for (size_t k = 0; k < sl->n; k++) {
		double xi = fmax(-4, fmin(4, bs_rng_normal(&rng)));
		sl->omega[k] = d->omega_cage * (1 - sc->slip.mean + sc->slip.jitter * xi);
		sl->phase[k] = phase;
		phase += sl->omega[k] * sl->seg;
	}
	bs->m.slip = sl;
	return BS_OK;
}

void bs_bearing_system_done(bs_bearing_system *bs)
{
	free(bs->slip.omega);
	bs->slip.omega = bs->slip.phase = NULL;
	bs->m.slip = NULL;
}

int bs_bearing_system_init(bs_bearing_system *bs, const bs_scenario *sc, const bs_derived *d,
			   double h, bs_system *sys, bs_error *err)
{
	bs_model_init(&bs->m, sc, d);
	bs_model_shortcut_init(&bs->m, &bs->shortcut);
	bs->slip.omega = bs->slip.phase = NULL;
	if ((sc->slip.jitter > 0 || sc->slip.mean != 0) && make_slip(bs, sc, d, err))
		return BS_ERR_NOMEM;
	bs->rot_half[0] = cos(bs->m.omega_cage * h / 2);
	bs->rot_half[1] = sin(bs->m.omega_cage * h / 2);
	for (int i = 0; i < 3; i++)
		bs->grid[i].t = NAN;
	for (int i = 0; i < BS_BEARING_RING; i++)
		bs->ring[i].t = NAN;
	bs->ring_next = 0;
	const bs_path *pa = &sc->path;
	bs_path_model *p = &bs->path;
	p->enabled = pa->enabled;
	p->shaft_mass = sc->load.mass;
	p->load = sc->load.radial;
	p->inv_housing_mass = 1 / pa->housing_mass;
	p->kp = pa->housing_stiffness;
	p->cp = pa->housing_damping;
	p->inv_resonator_mass = 1 / pa->resonator_mass;
	double wr = 2 * M_PI * pa->resonance;
	p->kr = pa->resonator_mass * wr * wr;
	p->cr = 2 * pa->resonance_damping * pa->resonator_mass * wr;
	bs->b0 = &bs->grid[0];
	bs->bm = &bs->grid[1];
	bs->b1 = &bs->grid[2];
	*sys = (bs_system){
		.dim = p->enabled ? BS_STATE_DIM_PATH : BS_STATE_DIM,
		.ctx = bs,
		.rhs = p->enabled ? rhs_path : rhs,
		.next_event = next_event,
		.piece = piece,
		.begin_step = begin_step,
	};
	return BS_OK;
}

