/*
 * test_model.c - the equations of motion against an independent static
 * Newton solve, the defect functions, contact loss and the closed-form
 * defect edges.
 */
#include "bs_test.h"

#include <math.h>
#include <stdlib.h>

#include "core/model_deriv.h"

/*
 * Static equilibrium of eq. (7) with the accelerations and velocities zero:
 * sum_i F_i cos = 0 and sum_i F_i sin = -W, F_i = K max(0, x c + y s - gamma)^1.5,
 * solved by Newton with the analytic Jacobian; written from eqs. (5)-(7)
 * without the library's model code.
 */
static void newton_equilibrium(const bs_scenario *sc, double K, double cage, double xy[2])
{
	int z = sc->bearing.balls;
	double g = sc->bearing.clearance, w = sc->load.radial;
	double x = 0, y = -2 * g;
	for (int it = 0; it < 100; it++) {
		double gx = 0, gy = w, jxx = 0, jxy = 0, jyy = 0;
		for (int i = 0; i < z; i++) {
			double th = 2 * M_PI * i / z + cage, c = cos(th), s = sin(th);
			double d = x * c + y * s - g;
			if (d <= 0)
				continue;
			double f = K * pow(d, 1.5), df = 1.5 * K * sqrt(d);
			gx += f * c;
			gy += f * s;
			jxx += df * c * c;
			jxy += df * c * s;
			jyy += df * s * s;
		}
		double det = jxx * jyy - jxy * jxy;
		double dx = -(gx * jyy - gy * jxy) / det, dy = -(gy * jxx - gx * jxy) / det;
		x += dx;
		y += dy;
		if (fabs(dx) + fabs(dy) < 1e-20)
			break;
	}
	xy[0] = x;
	xy[1] = y;
}

static void slow_damped_bearing_settles_on_static_equilibrium(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_derived d;
	/* 1 r/min: the balls barely move, so the damped bearing sits at the
	 * equilibrium of its current ball positions. */
	bs_test_scenario(&sc, "defect.shape=none", "speed.shaft_rpm=1", NULL);
	assert_int_equal(bs_scenario_validate(&sc, NULL), BS_OK);
	bs_derive(&sc, &d, NULL);
	bs_sim *sim = bs_sim_new(&sc, &d, NULL);
	assert_non_null(sim);
	assert_int_equal(bs_sim_advance(sim, 1.0, NULL), BS_OK);
	assert_true(bs_sim_done(sim));
	double s[4], eq[2];
	bs_sim_state(sim, s);
	newton_equilibrium(&sc, d.stiffness, d.omega_cage * bs_scenario_duration(&sc), eq);
	assert_rel(s[1], eq[1], 1e-7);
	assert_rel(s[0], eq[0], 1e-5); /* x drifts with the balls: a small lag */
	assert_true(s[1] < -sc.bearing.clearance);
	bs_sim_free(sim);
}

static void defect_functions(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_derived d;
	bs_model m;
	bs_test_scenario(&sc, "defect.shape=halfsine", "defect.length_mm=1", NULL);
	bs_derive(&sc, &d, NULL);
	bs_model_init(&m, &sc, &d);
	double a = 1.5 * M_PI, hs = d.defect_span / 2;
	assert_rel(bs_model_drop(&m, a), d.dmax, 1e-14);
	assert_rel(bs_model_drop(&m, a + hs / 2), d.dmax * sqrt(0.5), 1e-12);
	assert_near(bs_model_drop(&m, a - hs), 0, 1e-13 * d.dmax);
	assert_rel(bs_model_drop(&m, a - 2 * M_PI + hs / 2), d.dmax * sqrt(0.5), 1e-12);
	bs_test_scenario(&sc, "defect.shape=rectangular", "defect.length_mm=1", NULL);
	bs_derive(&sc, &d, NULL);
	bs_model_init(&m, &sc, &d);
	assert_rel(bs_model_drop(&m, a + 0.9 * hs), d.dmax, 0);
	bs_test_scenario(&sc, "defect.shape=none", NULL);
	bs_derive(&sc, &d, NULL);
	bs_model_init(&m, &sc, &d);
	assert_rel(bs_model_drop(&m, a), 0, 0);
	assert_true(isinf(bs_model_next_edge(&m, 0, 0)));
}

static void no_contact_means_free_fall(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_derived d;
	bs_model m;
	bs_scenario_default(&sc);
	bs_derive(&sc, &d, NULL);
	bs_model_init(&m, &sc, &d);
	double s[4] = { 3e-6, -4e-6, 0.01, -0.02 }, ds[4]; /* |r| = 5 um < clearance */
	assert_int_equal(bs_model_eval(&m, 0.123, s, ds), 0);
	assert_rel(ds[0], 0.01, 0);
	assert_rel(ds[2], -200 * 0.01 / 3, 1e-14);
	assert_rel(ds[3], (-100 + 200 * 0.02) / 3, 1e-14);
	/* One ball straight down at t = 0 when alpha = 270 deg? Ball i sits at
	 * 2 pi i / 7: none is at 270 deg, so shift down and count contacts. */
	double s2[4] = { 0, -20e-6, 0, 0 };
	assert_true(bs_model_eval(&m, 0, s2, ds) >= 1);
	assert_true(ds[3] > -100.0 / 3); /* the races push back up */
}

static void edges_are_exact(void **state)
{
	(void)state;
	bs_scenario sc;
	bs_derived d;
	bs_model m;
	bs_test_scenario(&sc, "defect.shape=rectangular", "defect.length_mm=0.5", NULL);
	bs_derive(&sc, &d, NULL);
	bs_model_init(&m, &sc, &d);
	double hs = d.defect_span / 2, t = 0;
	int entries = 0, exits = 0;
	for (int k = 0; k < 40; k++) {
		double te = bs_model_next_edge(&m, t, 1e-12);
		assert_true(te > t);
		/* Some ball sits exactly on an edge at te. */
		double best = 1;
		int entering = 0;
		for (int i = 0; i < 7; i++) {
			double u = remainder(2 * M_PI * i / 7 + d.omega_cage * te - 1.5 * M_PI,
					     2 * M_PI);
			if (fabs(fabs(u) - hs) < best) {
				best = fabs(fabs(u) - hs);
				entering = u < 0;
			}
		}
		assert_true(best < 1e-11);
		entries += entering;
		exits += !entering;
		/* Inside the defect just after an entry, outside just after an exit. */
		uint64_t after = bs_model_membership(&m, te, te + 1e-6);
		assert_int_equal(after != 0, entering);
		t = te;
	}
	assert_true(abs(entries - exits) <= 1);
	/* Entries come once per ball pass: 1/BPFO apart. */
	double t0 = bs_model_next_edge(&m, 0, 0), t1 = bs_model_next_edge(&m, t0, 1e-12);
	double t2 = bs_model_next_edge(&m, t1, 1e-12);
	assert_rel(t2 - t0, 1 / d.freq.bpfo, 1e-9);
	assert_rel(t1 - t0, d.defect_duration, 1e-9);
}

/* The vectorised derivative equals the one-ball-at-a-time reference, for
 * odd and even ball counts, preload (the pad lane), and defect masks. */
static void vectorised_deriv_matches_reference(void **state)
{
	(void)state;
	const char *variants[][3] = {
		{ "bearing.balls=7", "bearing.clearance_um=12.5", "defect.shape=halfsine" },
		{ "bearing.balls=8", "bearing.clearance_um=-5", "defect.shape=rectangular" },
		{ "bearing.balls=9", "bearing.clearance_um=-20", "defect.shape=halfsine" },
	};
	unsigned long long lcg = 99;
	for (int v = 0; v < 3; v++) {
		bs_scenario sc;
		bs_derived d;
		bs_model m;
		bs_test_scenario(&sc, variants[v][0], variants[v][1], variants[v][2],
				 "defect.length_mm=2", "bearing.ball_diameter_mm=11", NULL);
		assert_int_equal(bs_scenario_validate(&sc, NULL), BS_OK);
		bs_derive(&sc, &d, NULL);
		bs_model_init(&m, &sc, &d);
		for (int k = 0; k < 2000; k++) {
			lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
			double u = (double)(lcg >> 11) / 9007199254740992.0;
			double t = u * 0.7;
			double s[4] = { 30e-6 * (u - 0.5), -25e-6 * u, 0.01 * u, -0.02 };
			bs_balls b;
			bs_model_balls(&m, t, &b);
			uint64_t masks[2] = { BS_MEMBERSHIP_BY_TIME, b.in_defect ^ (k % 3 == 0) };
			for (int j = 0; j < 2; j++) {
				double a[4], r[4];
				int ca = bs_model_deriv(&m, &b, masks[j], s, a);
				int cr = bs_model_deriv_reference(&m, &b, masks[j], s, r);
				assert_int_equal(ca, cr);
				for (int q = 0; q < 4; q++)
					assert_near(a[q], r[q], 1e-12 * (fabs(r[q]) + 1));
			}
		}
	}
}

/* Two tables agree in everything the derivative and the drops read. */
static void assert_same_table(const bs_model *m, const bs_balls *a, const bs_balls *b)
{
	assert_memory_equal(a->c, b->c, (size_t)m->lanes * sizeof a->c[0]);
	assert_memory_equal(a->s, b->s, (size_t)m->lanes * sizeof a->s[0]);
	assert_memory_equal(a->kc, b->kc, (size_t)m->lanes * sizeof a->kc[0]);
	assert_memory_equal(a->ks, b->ks, (size_t)m->lanes * sizeof a->ks[0]);
	assert_true(a->in_defect == b->in_defect);
	assert_true(a->drop_known == b->drop_known);
	for (int k = 0; k < m->n_defects; k++) {
		assert_memory_equal(&a->defect_c[k], &b->defect_c[k], sizeof a->defect_c[k]);
		assert_memory_equal(&a->defect_s[k], &b->defect_s[k], sizeof a->defect_s[k]);
		for (int i = 0; i < m->balls; i++)
			if (a->drop_known & ((uint64_t)1 << (k * m->balls + i)))
				assert_memory_equal(&a->drop[k][i], &b->drop[k][i], sizeof a->drop[k][i]);
	}
}

/* The membership shortcut gives bs_model_balls' table at any time, for
 * defects of every width, several defects, and where it cannot apply. */
static void shortcut_tables_are_exact(void **state)
{
	(void)state;
	static const char *const cases[][3] = {
		{ "defect.length_mm=0.5", NULL, NULL },
		{ "defect.shape=rectangular", "defect.length_mm=2", NULL },
		{ "defect.length_mm=5", "defect.span=geometric", NULL },
		{ "defect.length_mm=0.05", "defect.angle_deg=0", NULL },
		{ "defect.location=inner", NULL, NULL },
		{ "defect.location=ball", NULL, NULL },
		{ "defect.shape=none", NULL, NULL },
	};
	srand(7);
	for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
		for (int several = 0; several < 2; several++) {
			bs_scenario sc;
			bs_test_scenario(&sc, cases[c][0], cases[c][1], cases[c][2], NULL);
			if (several) {
				sc.n_more_defects = 1;
				sc.more_defects[0] = sc.defect;
				sc.more_defects[0].angle = 1.0;
			}
			bs_derived d;
			assert_int_equal(bs_derive(&sc, &d, NULL), BS_OK);
			bs_model m;
			bs_model_init(&m, &sc, &d);
			bs_model_shortcut sh;
			bs_model_shortcut_init(&m, &sh);
			int rotated = 0;
			for (int n = 0; n < 20000; n++) {
				/* random times, and times right at the defect edges */
				double t = n % 2 ? (double)rand() / RAND_MAX
						 : bs_model_next_edge(&m, (double)rand() / RAND_MAX, 1e-15);
				if (!isfinite(t))
					continue;
				bs_balls a, b;
				bs_model_balls(&m, t, &a);
				bs_model_balls_exact(&m, &sh, t, &b);
				assert_same_table(&m, &a, &b);
				rotated += sh.usable && bs_model_no_ball_near(&m, &sh,
									   bs_model_cage_angle(&m, t));
			}
			/* the shortcut is taken where it can be */
			if (sh.usable)
				assert_true(rotated > 1000);
		}
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(slow_damped_bearing_settles_on_static_equilibrium),
		cmocka_unit_test(defect_functions),
		cmocka_unit_test(no_contact_means_free_fall),
		cmocka_unit_test(edges_are_exact),
		cmocka_unit_test(vectorised_deriv_matches_reference),
		cmocka_unit_test(shortcut_tables_are_exact),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
