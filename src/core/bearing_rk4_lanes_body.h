/*
 * bearing_rk4_lanes_body.h - the lanes kernel's loop (bearing_rk4_lanes.h),
 * written once over a vector type of LANES_W doubles and included by
 * bearing_rk4_lanes.c for each instruction set, with these defined:
 *   V                the vector type, of LANES_W doubles;  LANES_FN,
 *                    LANES_DERIV the names of the loop and of its derivative;
 *   LANES_ATTR       attributes of the function (its target; LANES_INLINE, the
 *                    includer's, forces its helpers inline);
 *   V_SET1(x), V_ADD(a, b), V_SUB(a, b), V_MUL(a, b), V_MAX0(a) (max(a, 0)
 *   as _mm_max_pd(a, 0) has it), V_SQRT(a), V_ANY_GT0(a) (any lane > 0),
 *   V_GET(v, out) (the lanes into double out[LANES_W]) and
 *   V_PUT(in) (a vector from double in[LANES_W]).
 * Every operation is the one bs_model_deriv_inline and
 * bs_bearing_rk4_advance do for a single member, in the same order.  The
 * file undefines these macros at its end.
 */

/* eq. (7) for every lane at table lt: bs_model_deriv_inline's arithmetic. */
LANES_INLINE LANES_ATTR void LANES_DERIV(const bs_model *m, const lane_table *lt, const V *s,
					 V *ds)
{
	const bs_balls *b = lt->b;
	V zero = V_SET1(0.0);
	V base_x = V_MUL(V_SET1(-m->damping * m->inv_mass), s[2]);
	V base_y = V_MUL(V_SUB(V_SET1(-m->load), V_MUL(V_SET1(m->damping), s[3])),
			 V_SET1(m->inv_mass));
	/* The single kernel's four chains: ball i adds to chain i & 3. */
	V ax[4] = { zero, zero, zero, zero }, ay[4] = { zero, zero, zero, zero };
	for (int i = 0; i < m->lanes; i++) {
		V d = V_ADD(V_MUL(s[0], V_SET1(b->c[i])), V_MUL(s[1], V_SET1(b->s[i])));
		d = V_SUB(d, V_SET1(lt->off[i]));
		if (!V_ANY_GT0(d)) /* a ball off every lane adds zeros: skip it */
			continue;
		d = V_MAX0(d);
		V f = V_MUL(d, V_SQRT(d));
		ax[i & 3] = V_ADD(ax[i & 3], V_MUL(f, V_SET1(b->kc[i])));
		ay[i & 3] = V_ADD(ay[i & 3], V_MUL(f, V_SET1(b->ks[i])));
	}
	V fx = V_ADD(V_ADD(ax[0], ax[2]), V_ADD(ax[1], ax[3]));
	V fy = V_ADD(V_ADD(ay[0], ay[2]), V_ADD(ay[1], ay[3]));
	ds[0] = s[2];
	ds[1] = s[3];
	ds[2] = V_SUB(base_x, fx);
	ds[3] = V_SUB(base_y, fy);
}

static LANES_ATTR long LANES_FN(bs_sim *const *sim, int n, double stop)
{
	bs_sim *lead = sim[0];
	bs_stepper *st0 = lead->st;
	bs_bearing_system *bs = &lead->bearing;
	const bs_model *m = &bs->m;
	if (!lanes_can_start(sim, n, stop))
		return 0;
	bs_balls tab[3];
	bs_balls *b0 = &tab[0], *bm = &tab[1], *b1 = &tab[2];
	*b0 = *bs_bearing_rk4_kept_table(bs, st0->t);
	lane_table lm, l1;
	double clear[BS_MAX_BALLS];
	lane_table_init(m, &lm, clear);
	lane_table_init(m, &l1, clear);

	/* Lane l holds member l; the spare lanes repeat member 0.  The states
	 * and derivatives at the previous, current and next step ends rotate
	 * through three buffers: a vector copied through memory would wait on
	 * store forwarding. */
	V sbuf[3][4], fbuf[3][4], y[4], k2[4], k3[4], k4[4];
	V *sp = sbuf[0], *s0 = sbuf[1], *s1 = sbuf[2];
	V *fp = fbuf[0], *f0 = fbuf[1], *f1 = fbuf[2];
	for (int j = 0; j < 4; j++) {
		double a[BS_LANES_MAX], c[BS_LANES_MAX];
		for (int l = 0; l < LANES_W; l++) {
			const bs_stepper *st = sim[l < n ? l : 0]->st;
			a[l] = st->y[j];
			c[l] = st->f[j];
		}
		s0[j] = sp[j] = V_PUT(a);
		f0[j] = fp[j] = V_PUT(c);
	}
	size_t k = lead->k;
	long step = st0->n, taken = 0;
	double t0 = st0->t, t_prev = t0;
	while (t0 < stop && step + 1 < st0->n_grid) {
		double t1 = bs_stepper_grid_time(st0, step + 1);
		double h = t1 - t0, tm = 0.5 * (t0 + t1);
		if (sample_inside(lead, k, t1))
			break; /* the dense output is the single kernel's */
		bs_bearing_rk4_step_tables(bs, step, b0, tm, t1, bm, b1);
		lane_offsets(m, bm, &lm);
		lane_offsets(m, b1, &l1);
		V half = V_SET1(h / 2), whole = V_SET1(h), sixth = V_SET1(h / 6), two = V_SET1(2.0);
		for (int j = 0; j < 4; j++)
			y[j] = V_ADD(s0[j], V_MUL(half, f0[j]));
		LANES_DERIV(m, &lm, y, k2);
		for (int j = 0; j < 4; j++)
			y[j] = V_ADD(s0[j], V_MUL(half, k2[j]));
		LANES_DERIV(m, &lm, y, k3);
		for (int j = 0; j < 4; j++)
			y[j] = V_ADD(s0[j], V_MUL(whole, k3[j]));
		LANES_DERIV(m, &l1, y, k4);
		for (int j = 0; j < 4; j++)
			s1[j] = V_ADD(s0[j], V_MUL(sixth, V_ADD(V_ADD(f0[j], V_MUL(two, V_ADD(k2[j],
						 k3[j]))), k4[j])));
		LANES_DERIV(m, &l1, s1, f1);
		double out_s[4][BS_LANES_MAX], out_f[4][BS_LANES_MAX];
		for (int j = 0; j < 4; j++) {
			V_GET(s1[j], out_s[j]);
			V_GET(f1[j], out_f[j]);
		}
		if (any_diverged(out_s, n))
			break; /* the single kernel takes this step and says so */
		step++;
		taken++;
		for (int l = 0; l < n; l++) {
			bs_stepper *st = sim[l]->st;
			st->stats.evaluations += 4;
			st->stats.steps++;
			if (step < st->n_grid)
				bs_stepper_note_step(&st->stats, t1 - t0);
		}
		k = store_samples(sim, n, k, t1, out_s, out_f);
		t_prev = t0;
		t0 = t1;
		V *sw = sp;
		sp = s0;
		s0 = s1;
		s1 = sw;
		sw = fp;
		fp = f0;
		f0 = f1;
		f1 = sw;
		bs_balls *spare = b0;
		b0 = b1;
		b1 = spare;
	}
	if (!taken)
		return 0;
	double prev_s[4][BS_LANES_MAX], prev_f[4][BS_LANES_MAX];
	double cur_s[4][BS_LANES_MAX], cur_f[4][BS_LANES_MAX];
	for (int j = 0; j < 4; j++) {
		V_GET(sp[j], prev_s[j]);
		V_GET(fp[j], prev_f[j]);
		V_GET(s0[j], cur_s[j]);
		V_GET(f0[j], cur_f[j]);
	}
	hand_back(sim, n, t_prev, t0, step, k, b0, prev_s, prev_f, cur_s, cur_f);
	return taken;
}

/* The parameters are this inclusion's: the next one defines its own. */
#undef V
#undef LANES_W
#undef LANES_FN
#undef LANES_DERIV
#undef LANES_ATTR
#undef V_SET1
#undef V_ADD
#undef V_SUB
#undef V_MUL
#undef V_MAX0
#undef V_SQRT
#undef V_ANY_GT0
#undef V_GET
#undef V_PUT
