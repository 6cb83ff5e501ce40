/*
 * bearing_rk4_lanes.c - the fused rk4 kernel over several members at once
 * (bearing_rk4_lanes.h).  The loop itself is bearing_rk4_lanes_body.h,
 * included once for AVX2 (4 lanes in a 256-bit register) and once for the
 * portable reference; this file holds what they share.  The helpers the
 * loop calls are forced inline: a call from AVX code into code compiled
 * for SSE costs a state transition on every one of its instructions, and
 * made the lanes slower than one member at a time.  No fused
 * multiply-add is enabled for either, as for the single kernel: a fused
 * operation rounds once where the single kernel rounds twice.
 */
#include "bearing_rk4_lanes.h"

#include <math.h>
#include <string.h>

#include "bearing_rk4.h"
#include "model_deriv.h"
#include "sim_internal.h"
#include "stepper_impl.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define BS_HAVE_X86_LANES 1
#endif

/* The loop's helpers: inlined into each instruction set's loop (see above). */
#define LANES_INLINE static inline __attribute__((always_inline))

/* A table and each ball's offset in eq. (6): the clearance, plus the drop
 * of a ball in a defect, as bs_model_deriv_inline adds them.  Most tables
 * have no ball in a defect and share one row of clearances. */
typedef struct lane_table {
	const bs_balls *b;
	const double *off;           /* clear, or own */
	const double *clear;         /* the clearance for every ball */
	double own[BS_MAX_BALLS];
} lane_table;

static void lane_table_init(const bs_model *m, lane_table *lt, double *clear)
{
	for (int i = 0; i < m->lanes; i++)
		clear[i] = m->clearance;
	lt->clear = clear;
}

LANES_INLINE void lane_offsets(const bs_model *m, const bs_balls *b, lane_table *lt)
{
	uint64_t per = b->in_defect;
	lt->b = b;
	lt->off = lt->clear;
	if (!per)
		return;
	uint64_t in = m->n_defects > 1 ? bs_model_balls_in(m, per) : per;
	for (int i = 0; i < m->lanes; i++)
		lt->own[i] = in & ((uint64_t)1 << i) ? m->clearance + bs_model_table_drop(m, b, per, i)
						     : m->clearance;
	lt->off = lt->own;
}

/* Every member at the same grid step, able to start the fused kernel there. */
LANES_INLINE int lanes_can_start(bs_sim *const *sim, int n, double stop)
{
	const bs_stepper *lead = sim[0]->st;
	for (int l = 0; l < n; l++) {
		const bs_stepper *st = sim[l]->st;
		if (!st->f_valid || st->f_piece != BS_PIECE_BY_TIME || !(st->t < stop) ||
		    st->n + 1 >= st->n_grid || st->n != lead->n || st->t != lead->t ||
		    sim[l]->k != sim[0]->k || !bs_bearing_rk4_kept_table(&sim[l]->bearing, st->t))
			return 0;
	}
	return 1;
}

/* 1 when trace sample k lies inside the step ending at t1, not on its end. */
LANES_INLINE int sample_inside(const bs_sim *sim, size_t k, double t1)
{
	if (k >= sim->tr.n)
		return 0;
	double ts = sim->tr.t0 + (double)k * sim->sample_dt;
	return ts <= t1 + sim->sample_tol && fabs(ts - t1) > sim->sample_tol;
}

LANES_INLINE int any_diverged(double s[4][BS_LANES_MAX], int n)
{
	for (int l = 0; l < n; l++) {
		double one[4] = { s[0][l], s[1][l], s[2][l], s[3][l] };
		if (bs_sim_diverged(one))
			return 1;
	}
	return 0;
}

/* The samples on the step end t1 into each member's trace; the next k. */
LANES_INLINE size_t store_samples(bs_sim *const *sim, int n, size_t k, double t1,
				  double s[4][BS_LANES_MAX], double f[4][BS_LANES_MAX])
{
	const bs_sim *lead = sim[0];
	for (; k < lead->tr.n; k++) {
		double ts = lead->tr.t0 + (double)k * lead->sample_dt;
		if (ts > t1 + lead->sample_tol)
			break;
		for (int l = 0; l < n; l++) { /* bs_sim_store_shaft, lane by lane */
			bs_trace *tr = &sim[l]->tr;
			tr->x[k] = s[0][l];
			tr->y[k] = s[1][l];
			tr->vx[k] = s[2][l];
			tr->vy[k] = s[3][l];
			tr->ax[k] = f[2][l];
			tr->ay[k] = f[3][l];
		}
	}
	return k;
}

/* Each member's stepper and tables as bs_bearing_rk4_advance leaves them. */
LANES_INLINE void hand_back(bs_sim *const *sim, int n, double t_prev, double t0, long step,
			    size_t k, const bs_balls *b0, double ps[4][BS_LANES_MAX],
			    double pf[4][BS_LANES_MAX], double cs[4][BS_LANES_MAX],
			    double cf[4][BS_LANES_MAX])
{
	for (int l = 0; l < n; l++) {
		bs_stepper *st = sim[l]->st;
		double s_prev[4], f_prev[4];
		for (int j = 0; j < 4; j++) {
			s_prev[j] = ps[j][l];
			f_prev[j] = pf[j][l];
			st->y[j] = cs[j][l];
			st->f[j] = cf[j][l];
		}
		bs_bearing_rk4_set_last(&st->last, t_prev, t0, s_prev, f_prev, st->y, st->f);
		st->t = t0;
		st->n = step;
		st->f_piece = BS_PIECE_BY_TIME;
		st->f_valid = 1;
		*sim[l]->bearing.b1 = *b0;
		sim[l]->k = k;
	}
}

/* The portable lanes: a struct of doubles, each operation lane by lane. */
#define PORTABLE_W 4
typedef struct { double v[PORTABLE_W]; } lanes_portable;

#define PORTABLE_OP(name, expr)                                                    \
	static inline lanes_portable name(lanes_portable a, lanes_portable b)      \
	{                                                                          \
		lanes_portable r;                                                  \
		for (int l = 0; l < PORTABLE_W; l++)                             \
			r.v[l] = (expr);                                           \
		return r;                                                          \
	}
PORTABLE_OP(p_add, a.v[l] + b.v[l])
PORTABLE_OP(p_sub, a.v[l] - b.v[l])
PORTABLE_OP(p_mul, a.v[l] * b.v[l])
#undef PORTABLE_OP

static inline lanes_portable p_set1(double x)
{
	lanes_portable r;
	for (int l = 0; l < PORTABLE_W; l++)
		r.v[l] = x;
	return r;
}

static inline lanes_portable p_max0(lanes_portable a)
{
	for (int l = 0; l < PORTABLE_W; l++)
		a.v[l] = a.v[l] > 0 ? a.v[l] : 0.0; /* _mm_max_pd(a, 0): 0 unless a > 0 */
	return a;
}

static inline lanes_portable p_sqrt(lanes_portable a)
{
	for (int l = 0; l < PORTABLE_W; l++)
		a.v[l] = sqrt(a.v[l]);
	return a;
}

static inline lanes_portable p_load(const double *in)
{
	lanes_portable r;
	memcpy(r.v, in, sizeof r.v);
	return r;
}

static inline int p_any_gt0(lanes_portable a)
{
	int any = 0;
	for (int l = 0; l < PORTABLE_W; l++)
		any |= a.v[l] > 0;
	return any;
}

#define V lanes_portable
#define LANES_W PORTABLE_W
#define LANES_FN advance_portable
#define LANES_DERIV deriv_portable
#define LANES_ATTR
#define V_SET1(x) p_set1(x)
#define V_ADD(a, b) p_add((a), (b))
#define V_SUB(a, b) p_sub((a), (b))
#define V_MUL(a, b) p_mul((a), (b))
#define V_MAX0(a) p_max0(a)
#define V_SQRT(a) p_sqrt(a)
#define V_ANY_GT0(a) p_any_gt0(a)
#define V_GET(vec, out) memcpy((out), (vec).v, sizeof (vec).v)
#define V_PUT(in) p_load(in)
#include "bearing_rk4_lanes_body.h"

#ifdef BS_HAVE_X86_LANES
/* AVX2 without FMA: the same roundings as the single kernel's SSE2. */
#define V __m256d
#define LANES_W 4
#define LANES_FN advance_avx2
#define LANES_DERIV deriv_avx2
#define LANES_ATTR __attribute__((target("avx2")))
#define V_SET1(x) _mm256_set1_pd(x)
#define V_ADD(a, b) _mm256_add_pd((a), (b))
#define V_SUB(a, b) _mm256_sub_pd((a), (b))
#define V_MUL(a, b) _mm256_mul_pd((a), (b))
#define V_MAX0(a) _mm256_max_pd((a), _mm256_setzero_pd())
#define V_SQRT(a) _mm256_sqrt_pd(a)
#define V_ANY_GT0(a) _mm256_movemask_pd(_mm256_cmp_pd((a), _mm256_setzero_pd(), _CMP_GT_OQ))
#define V_GET(v, out) _mm256_storeu_pd((out), (v))
#define V_PUT(in) _mm256_loadu_pd(in)
#include "bearing_rk4_lanes_body.h"

/* AVX-512F has fused multiply-add; -ffp-contract=off (Makefile) keeps it out. */
#define V __m512d
#define LANES_W 8
#define LANES_FN advance_avx512
#define LANES_DERIV deriv_avx512
#define LANES_ATTR __attribute__((target("avx512f")))
#define V_SET1(x) _mm512_set1_pd(x)
#define V_ADD(a, b) _mm512_add_pd((a), (b))
#define V_SUB(a, b) _mm512_sub_pd((a), (b))
#define V_MUL(a, b) _mm512_mul_pd((a), (b))
#define V_MAX0(a) _mm512_max_pd((a), _mm512_setzero_pd())
#define V_SQRT(a) _mm512_sqrt_pd(a)
#define V_ANY_GT0(a) (_mm512_cmp_pd_mask((a), _mm512_setzero_pd(), _CMP_GT_OQ) != 0)
#define V_GET(v, out) _mm512_storeu_pd((out), (v))
#define V_PUT(in) _mm512_loadu_pd(in)
#include "bearing_rk4_lanes_body.h"
#endif

int bs_lanes_isa_available(bs_lanes_isa isa)
{
	switch (isa) {
	case BS_LANES_AUTO:
	case BS_LANES_PORTABLE:
	case BS_LANES_SINGLE:
		return 1;
#ifdef BS_HAVE_X86_LANES
	case BS_LANES_AVX2:
		return __builtin_cpu_supports("avx2");
	case BS_LANES_AVX512:
		return __builtin_cpu_supports("avx512f");
#endif
	default:
		return 0;
	}
}

bs_lanes_isa bs_lanes_isa_chosen(void)
{
	if (bs_lanes_isa_available(BS_LANES_AVX512))
		return BS_LANES_AVX512;
	if (bs_lanes_isa_available(BS_LANES_AVX2))
		return BS_LANES_AVX2;
	return BS_LANES_SINGLE;
}

int bs_lanes_width(bs_lanes_isa isa)
{
	if (isa == BS_LANES_AUTO)
		isa = bs_lanes_isa_chosen();
	return isa == BS_LANES_AVX512 ? 8 : isa == BS_LANES_AVX2 ? 4
	       : isa == BS_LANES_PORTABLE ? PORTABLE_W : 1;
}

const char *bs_lanes_isa_name(bs_lanes_isa isa)
{
	if (isa == BS_LANES_AUTO)
		isa = bs_lanes_isa_chosen();
	return isa == BS_LANES_AVX512 ? "avx512" : isa == BS_LANES_AVX2 ? "avx2"
	       : isa == BS_LANES_PORTABLE ? "portable" : "single";
}

/* The model fields the kernel reads, compared one by one (no padding). */
static int same_model(const bs_model *a, const bs_model *b)
{
	if (a->balls != b->balls || a->lanes != b->lanes || a->n_defects != b->n_defects ||
	    a->stiffness != b->stiffness || a->damping != b->damping ||
	    a->inv_mass != b->inv_mass || a->stiffness_per_mass != b->stiffness_per_mass ||
	    a->load != b->load || a->clearance != b->clearance ||
	    a->omega_cage != b->omega_cage || a->cage0 != b->cage0 ||
	    a->omega_spin != b->omega_spin || a->inv_pitch != b->inv_pitch ||
	    a->slip || b->slip ||
	    memcmp(a->ball_cos, b->ball_cos, sizeof a->ball_cos) != 0 ||
	    memcmp(a->ball_sin, b->ball_sin, sizeof a->ball_sin) != 0)
		return 0;
	for (int k = 0; k < a->n_defects; k++) {
		const bs_model_defect *p = &a->def[k], *q = &b->def[k];
		if (p->shape != q->shape || p->location != q->location || p->drop != q->drop ||
		    p->drop_inner_race != q->drop_inner_race || p->alpha != q->alpha ||
		    p->omega_defect != q->omega_defect || p->half_span != q->half_span ||
		    p->sin_half_span != q->sin_half_span || p->cos_alpha != q->cos_alpha ||
		    p->sin_alpha != q->sin_alpha || p->reach != q->reach ||
		    p->edge_rate != q->edge_rate || p->edge_offset != q->edge_offset ||
		    p->edge_pitch != q->edge_pitch || p->edge_phase[0] != q->edge_phase[0] ||
		    p->edge_phase[1] != q->edge_phase[1])
			return 0;
	}
	return 1;
}

int bs_bearing_rk4_lanes_compatible(bs_sim *const *sim, int n)
{
	if (n < 1 || n > BS_LANES_MAX)
		return 0;
	const bs_sim *a = sim[0];
	for (int l = 0; l < n; l++) {
		const bs_sim *b = sim[l];
		if (b->generic_only || !bs_bearing_rk4_serves(b) || b->bearing.m.slip ||
		    b->sc.analysis.sample_rate != 0 || !same_model(&a->bearing.m, &b->bearing.m) ||
		    b->st->h != a->st->h || b->st->n_grid != a->st->n_grid ||
		    b->st->t_end != a->st->t_end || b->bearing.rot_half[0] != a->bearing.rot_half[0] ||
		    b->bearing.rot_half[1] != a->bearing.rot_half[1] || b->tr.n != a->tr.n ||
		    b->tr.t0 != a->tr.t0 || b->sample_dt != a->sample_dt ||
		    b->sample_tol != a->sample_tol)
			return 0;
	}
	return 1;
}

long bs_bearing_rk4_lanes_advance(bs_sim *const *sim, int n, double stop, bs_lanes_isa isa)
{
	if (isa == BS_LANES_AUTO)
		isa = bs_lanes_isa_chosen();
	if (n > bs_lanes_width(isa) || !bs_lanes_isa_available(isa) || isa == BS_LANES_SINGLE)
		return 0;
#ifdef BS_HAVE_X86_LANES
	if (isa == BS_LANES_AVX512)
		return advance_avx512(sim, n, stop);
	if (isa == BS_LANES_AVX2)
		return advance_avx2(sim, n, stop);
#endif
	return advance_portable(sim, n, stop);
}
