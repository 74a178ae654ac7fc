/* The p-k speed march and its Newton iteration, compiled (docs/theory.md section 8): the
 * scalar functions psi_j of Eq. T8.3 and their derivatives (the family's kernel: strip
 * theory, Eq. T8.2, or the doublet lattice's spline, Eq. T7b.6), the assembly of Eq. T8.3
 * and the bordered solve, each root iterated to convergence (flutter_solver._Stack.solve),
 * and the march with its step control (flutter_solver._march), each case alone.
 *
 * numpy did this in about 60 array calls per Newton iteration and 40 per march step,
 * whatever the number of roots, each a pass over memory; here each root's (r + 1)-square
 * system is assembled and solved where it lies in cache.  The solve is Gaussian
 * elimination with partial pivoting by |Re| + |Im|, as LAPACK's zgetrf, so the result is
 * LAPACK's to roundoff.  Complex products are written out in real arithmetic: C's complex
 * multiplication checks every product for infinities and NaNs (C11 Annex G), which
 * doubles the time of the elimination; and the matrices are kept by columns, real and
 * imaginary parts apart, so that the step runs in whole vectors ("the Newton step").
 *
 * A Python extension module built with the package (pyproject.toml, ext-modules; loaded by
 * wingstore.compiled); its arrays come in through the buffer protocol, so it needs no numpy
 * headers.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <complex.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

typedef double complex cplx;

static inline cplx mul(cplx a, cplx b) {
    return CMPLX(creal(a) * creal(b) - cimag(a) * cimag(b),
                 creal(a) * cimag(b) + cimag(a) * creal(b));
}

static inline double abs2(cplx a) { return creal(a) * creal(a) + cimag(a) * cimag(a); }

static inline cplx inverse(cplx a) {
    double re = creal(a), im = cimag(a);
    if (fabs(re) >= fabs(im)) {  /* Smith's division: no overflow of re^2 + im^2 */
        double t = im / re, d = re + im * t;
        return CMPLX(1.0 / d, -t / d);
    }
    double t = re / im, d = re * t + im;
    return CMPLX(t / d, -1.0 / d);
}

/* ------------------------------------------------------------------ the kernels
 * psi_j of Eq. T8.3 (coef row 0) and their derivatives in p at fixed w, in w and in V (rows
 * 1-3), of one root; returns the piece of k its matrices are on. */
enum { STRIP = 0, DLM = 1 };

typedef struct {
    int family;
    const uint8_t *flags;  /* per model; strip theory: the rational fit of C(k) (Eq. 23) */
    const double *params;  /* strip theory: the fit's coefficients (aero._RATIONAL, 4 x 4,
                              highest power first); the lattice: its knots (dlm.K_GRID) */
    int64_t nparams;
} kernel_t;

static double polyval(const double *c, double k, double *slope) {
    *slope = 3.0 * c[0] * k * k + 2.0 * c[1] * k + c[2];
    return ((c[0] * k + c[1]) * k + c[2]) * k + c[3];
}

/* C(k) and dC/dk (aero.theodorsen_derivative): with H_n = J_n - i Y_n (second kind),
 * C = H1 / (H1 + i H0), dC/dk = i (H0^2 + H1^2 - H0 H1 / k) / (H1 + i H0)^2; or the
 * quotient rule on the rational fit F - i G. */
static void theodorsen(const kernel_t *kern, int rational, double k, cplx *c, cplx *dc) {
    if (rational) {
        const double *q = kern->params;
        double dn, dd, dgn, dgd;
        const double n = polyval(q, k, &dn), d = polyval(q + 4, k, &dd);
        const double gn = polyval(q + 8, k, &dgn), gd = polyval(q + 12, k, &dgd);
        *c = CMPLX(n / d, -gn / gd);
        *dc = CMPLX((dn * d - n * dd) / (d * d), -(dgn * gd - gn * dgd) / (gd * gd));
        return;
    }
    const double j0k = j0(k), j1k = j1(k), y0k = y0(k), y1k = y1(k);
    const cplx h0 = CMPLX(j0k, -y0k), h1 = CMPLX(j1k, -y1k);
    const cplx inv = inverse(CMPLX(j1k + y0k, j0k - y1k));
    *c = mul(h1, inv);
    *dc = mul(mul(CMPLX(0.0, 1.0), mul(h0, h0) + mul(h1, h1) - mul(h0, h1) / k),
              mul(inv, inv));
}

static int64_t psi(const kernel_t *kern, int64_t model, cplx p, double w, double v,
                   double k, cplx *coef) {
    const cplx q = p / w;
    const double vv = v * v;
    if (kern->family == STRIP) {
        /* phi = (-w^2, i w V, V^2, i w V C, V^2 C) (Eq. T8.2), psi = Re phi + q Im phi */
        cplx c, dc;
        theodorsen(kern, kern->flags[model], k, &c, &dc);
        const double cr = creal(c), ci = cimag(c), kr = k * creal(dc), ki = k * cimag(dc);
        for (int i = 0; i < 20; i++) coef[i] = 0.0;
        coef[0] = -w * w;
        coef[1] = p * v;
        coef[2] = vv;
        coef[3] = v * (p * cr - w * ci);
        coef[4] = vv * (cr + q * ci);
        coef[5 + 1] = v;
        coef[5 + 3] = v * cr;
        coef[5 + 4] = vv * ci / w;
        coef[10 + 0] = -2.0 * w;
        coef[10 + 3] = v * (q * kr - ci - ki);
        coef[10 + 4] = vv * (kr + q * (ki - ci)) / w;
        coef[15 + 1] = p;
        coef[15 + 2] = 2.0 * v;
        coef[15 + 3] = p * (cr - kr) - w * (ci - ki);
        coef[15 + 4] = v * (2.0 * cr - kr + q * (2.0 * ci - ki));
        return 0;
    }
    /* the lattice (dlm._piece, Eq. T7b.6): spline interval i of the knots, or the tail
     * above the last; the piece's functions t^d, t = k - k_i, in Re Q / V^2 and Im Q / V^2.
     * With dk/dw = k / w and dk/dV = -k / V, for R = I = t^d: real rows psi = V^2 R,
     * (0, V^2 R' k / w, V (2 R - k R')); imaginary rows psi = q V^2 I, (V^2 I / w,
     * q V^2 (k I' - I) / w, q V (2 I - k I')). */
    const double *knots = kern->params;
    const int64_t last = kern->nparams - 1;
    int64_t piece = 0;
    while (piece < last && knots[piece + 1] <= k) piece++;  /* searchsorted, right */
    if (piece > last - 1) piece = last - 1;
    if (k > knots[last]) piece = last;
    const double t = k - knots[piece];
    const double pw[4] = {1.0, t, t * t, t * t * t}, dpw[4] = {0.0, 1.0, 2.0 * t, 3.0 * t * t};
    for (int d = 0; d < 4; d++) {
        coef[d] = vv * pw[d];
        coef[8 + d] = 0.0;
        coef[16 + d] = vv * dpw[d] * k / w;
        coef[24 + d] = v * (2.0 * pw[d] - k * dpw[d]);
        coef[4 + d] = q * vv * pw[d];
        coef[8 + 4 + d] = vv * pw[d] / w;
        coef[16 + 4 + d] = q * vv * (k * dpw[d] - pw[d]) / w;
        coef[24 + 4 + d] = q * v * (2.0 * pw[d] - k * dpw[d]);
    }
    return piece;
}

static int64_t terms_of(int family) { return family == STRIP ? 5 : 8; }
/* ------------------------------------------------------------------ the Newton step
 * One root's Newton step of (x, p) and tangent d(x, p)/dV (each r + 1) with the p-k
 * condition w = Im p eliminated (docs/theory.md section 8), from its matrices A (J, r, r),
 * the modal stiffness w2 (r), structural damping g, the kernel's coef (4, J), w = max(|Im
 * p|, floor), x (r) and the normalisation's row x0h (r).  Returns 0 for a singular system
 * (an exact zero pivot).
 *
 * Everything is stored by columns, each padded to LD = WIDTH * ceil((r + 1) / WIDTH)
 * doubles, zero past the last row, with real and imaginary parts apart (work_t), so that
 * every loop of the assembly, the elimination and the back substitution is whole vectors
 * down a column.  The A_j come as columns too (flutter_solver._stack_args: A_j^T padded to
 * LD).  The step itself is _newton.h, compiled twice: for AVX2 with FMA (four doubles a
 * vector) and for any machine (two); the module picks one when it is loaded ("the
 * builds", PyInit__pk). */
enum { WIDTH = 4 };  /* the columns' padding: a multiple of every build's vector (_newton.h) */

static int64_t padded(int64_t n) { return (n + WIDTH - 1) / WIDTH * WIDTH; }

typedef struct {
    double *mr, *mi;  /* (r + 4, LD): T, the border column, the three right-hand sides */
    double *yr, *yi;  /* (J, LD): A_j x */
    double *pr, *pi;  /* (4, LD): sum_j coef_cj A_j x */
    double *lr, *li;  /* (LD): the multipliers of an elimination step */
    cplx *pivot;      /* (r + 1): the pivots' inverses */
} work_t;

static void work_free(work_t *ws) {
    free(ws->mr);
    free(ws->pivot);
}

static int work_init(work_t *ws, int64_t r, int64_t nj) {
    const int64_t n = r + 1, ld = padded(n);
    const size_t doubles = (size_t)(ld * (2 * (n + 3) + 2 * nj + 8 + 2));
    void *block = NULL;
    ws->pivot = malloc(sizeof(cplx) * (size_t)n);
    if (posix_memalign(&block, 8 * WIDTH, sizeof(double) * doubles) != 0 || !ws->pivot) {
        free(block), free(ws->pivot);
        ws->mr = NULL, ws->pivot = NULL;
        return 0;
    }
    ws->mr = block;
    for (size_t i = 0; i < doubles; i++) ws->mr[i] = 0.0;
    ws->mi = ws->mr + (n + 3) * ld;
    ws->yr = ws->mi + (n + 3) * ld, ws->yi = ws->yr + nj * ld;
    ws->pr = ws->yi + nj * ld, ws->pi = ws->pr + 4 * ld;
    ws->lr = ws->pi + 4 * ld, ws->li = ws->lr + ld;
    return 1;
}

/* ------------------------------------------------------------------ one root
 * The constants of the iteration and the march (flutter_solver, in this order), the stack
 * of models, and one root's work space; the iteration itself is _newton.h's solve_root. */
enum { K_MIN, QUADRATIC, NEXT, ON_AXIS, STATIC_ROOT, TIGHT_DAMPING_RATIO, K_QUASI_STATIC,
       FIRST_STEP, MAX_MARCH_POINTS, CONSTANTS };

typedef struct {
    int64_t r, nj, pieces, models;
    kernel_t kern;
    const double *terms, *w2, *g_s, *b, *cos, *omega0, *c;  /* c: the constants above */
} stack_t;

typedef struct {
    work_t ws;
    cplx *step, *slope, *coef, *x0h;
} root_work_t;

static void root_work_free(root_work_t *rw) {
    work_free(&rw->ws);
    free(rw->step);
}

static int root_work_init(root_work_t *rw, int64_t r, int64_t nj) {
    rw->step = malloc(sizeof(cplx) * (size_t)(2 * (r + 1) + 4 * nj + r));
    if (!work_init(&rw->ws, r, nj) || !rw->step) {
        root_work_free(rw);
        return 0;
    }
    rw->slope = rw->step + r + 1, rw->coef = rw->slope + r + 1, rw->x0h = rw->coef + 4 * nj;
    return 1;
}

static double norm2(const cplx *x, int64_t r) {
    double s = 0.0;
    for (int64_t i = 0; i < r; i++) s += creal(x[i]) * creal(x[i]) + cimag(x[i]) * cimag(x[i]);
    return s;
}

/* ------------------------------------------------------------------ the builds
 * The Newton step and iteration (_newton.h) for AVX2 with FMA where gcc can build it, and
 * for any machine; solve_root is the one this machine runs (chosen in PyInit__pk; `use`
 * switches, for the tests and the bench). */
#define VEC_DOUBLES 2
#define NEWTON(name) name##_any
#include "_newton.h"
#undef NEWTON
#undef VEC_DOUBLES

typedef int (*solve_root_t)(const stack_t *, root_work_t *, int64_t, double, double, int64_t,
                            cplx *, cplx *, cplx *, cplx *, int64_t *);

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define HAVE_AVX2 1
#pragma GCC push_options
#pragma GCC target("avx2,fma")
#define VEC_DOUBLES 4
#define NEWTON(name) name##_avx2
#include "_newton.h"
#undef NEWTON
#undef VEC_DOUBLES
#pragma GCC pop_options
#endif

static solve_root_t solve_root = solve_root_any;

/* ------------------------------------------------------------------ the march
 * flutter_solver._march for one lane (a case's speed march; the lanes are independent):
 * every root followed from its start (p, vector) through the speeds `stops` (ascending),
 * ending at the first march point at or past `until`.  Each step predicts the roots from
 * the last two march points (cubic Hermite in speed with the solver's tangents; a root on
 * the real axis along its tangent; the vectors along their tangents, a steering root's by
 * the Hermite too) and corrects them with Newton.  The step is halved
 * whenever a steering root (oscillatory, k > K_QUASI_STATIC, damped less than
 * TIGHT_DAMPING_RATIO) fails to converge, its vector changes much (MAC < 0.9), it jumps
 * onto the real axis, two roots land on each other (a new coincidence), or a parabola
 * through the last three dampings hides a sign change inside the step; at the smallest
 * step (or after MAX_MARCH_POINTS) a step is accepted anyway and the lane is no longer
 * `controlled`.  A root that failed and did not steer starts once more on the other side
 * of the real axis.  Every sign change of an oscillatory root's damping g = 2 Re p / |p|
 * is a bracket; the roots at the march point nearest `divergence` and, if `stop_p`, at
 * each stop are kept.  Sizes: r roots, S stops. */
typedef struct {
    double *data;
    int64_t count, capacity, width;
} brackets_t;

static int bracket_add(brackets_t *out, int64_t lane, int64_t root, int onset, double lo,
                       double hi, int64_t r, cplx p0, const cplx *x0, cplx d0,
                       const cplx *dx0, cplx p1, const cplx *x1, cplx d1, const cplx *dx1) {
    if (out->count == out->capacity) {
        const int64_t grown = out->capacity ? 2 * out->capacity : 16;
        double *data = realloc(out->data, sizeof(double) * (size_t)(grown * out->width));
        if (!data) return 0;
        out->data = data, out->capacity = grown;
    }
    double *row = out->data + out->count++ * out->width;
    row[0] = (double)lane, row[1] = (double)root, row[2] = onset, row[3] = lo, row[4] = hi;
    cplx *z = (cplx *)(row + 5);  /* then (p, x (r), dp/dV, dx/dV (r)) at lo and at hi */
    const cplx *end[2][4] = {{&p0, x0, &d0, dx0}, {&p1, x1, &d1, dx1}};
    for (int e = 0; e < 2; e++) {
        *z++ = *end[e][0];
        for (int64_t i = 0; i < r; i++) *z++ = end[e][1][i];
        *z++ = *end[e][2];
        for (int64_t i = 0; i < r; i++) *z++ = end[e][3][i];
    }
    return 1;
}

static double sign(double x) { return (x > 0) - (x < 0); }

static double damping(cplx p) { return 2.0 * creal(p) / cabs(p); }

static int steers(const stack_t *st, int64_t lane, cplx p, double v) {
    return -creal(p) < st->c[TIGHT_DAMPING_RATIO] * cabs(p) &&
           fabs(cimag(p)) * st->b[lane] > st->c[K_QUASI_STATIC] * v * st->cos[lane];
}

static double mac(const cplx *a, const cplx *b, int64_t r) {
    cplx s = 0.0;
    for (int64_t i = 0; i < r; i++) s += mul(conj(a[i]), b[i]);
    return abs2(s);
}

/* flutter_solver's _coincident: does another root sit on root i (|p_i - p_j| <= 1e-6 |p_i|,
 * MAC > 0.99)?  Unless the two are one conjugate pair (both left the real axis in this
 * step, or are twins already): then twin[i]. */
static void coincident(const cplx *p, const cplx *vec, const uint8_t *left,
                       const uint8_t *twin_in, int64_t r, uint8_t *coin, uint8_t *twin) {
    for (int64_t i = 0; i < r; i++) {
        coin[i] = twin[i] = 0;
        const double near = 1e-12 * abs2(p[i]);  /* squared: no hypot for each of r^2 pairs */
        for (int64_t j = 0; j < r; j++) {
            if (j == i || !(abs2(p[i] - p[j]) <= near) ||
                !(mac(vec + i * r, vec + j * r, r) > 0.99))
                continue;
            if ((left[i] && left[j]) || (twin_in[i] && twin_in[j]))
                twin[i] = 1;
            else
                coin[i] = 1;
        }
    }
}

/* flutter_solver's _hidden_crossings: a parabola through the last three dampings crosses
 * zero between the last two speeds while both ends have the same sign (a hump). */
static int hidden(double x0, double x1, double x2, double y0, double y1, double y2) {
    const double d1 = (y2 - y1) / (x2 - x1);
    double a2 = (d1 - (y1 - y0) / (x1 - x0)) / (x2 - x0);
    if (a2 == 0.0) return 0;
    const double vertex = 0.5 * (x1 + x2) - d1 / (2.0 * a2);
    const double peak = y1 + d1 * (vertex - x1) + a2 * (vertex - x1) * (vertex - x2);
    return vertex > x1 && vertex < x2 && sign(y1) == sign(y2) && sign(peak) != sign(y2);
}

typedef struct {  /* one lane's state at a march point, per root */
    cplx *p, *d, *vec, *dvec;
    double *g;
    uint8_t *osc, *twin, *coin, *steer;
} point_t;

static int march_lane(const stack_t *st, root_work_t *rw, int64_t lane, const cplx *start_p,
                      const cplx *start_vec, const double *stops, int64_t nstops,
                      double until, double divergence, cplx *near, cplx *stop_p,
                      uint8_t *stop_ok, brackets_t *out, double *reached, int64_t *systems,
                      int64_t *root_solves) {
    const int64_t r = st->r;
    const double *c = st->c, *omega0 = st->omega0 + lane * r;
    const double tol = 1e-10;
    const int64_t iterations = 30;
    /* the last march point (cur), the one before (prev: p, d, g, the vectors and their
     * tangents) and the trial (new) */
    const size_t cz = (size_t)(6 * r + 6 * r * r), dz = (size_t)(4 * r), bz = (size_t)(10 * r);
    cplx *zb = calloc(cz, sizeof(cplx));
    double *db = calloc(dz, sizeof(double));
    uint8_t *bb = calloc(bz, 1);
    if (!zb || !db || !bb) {
        free(zb), free(db), free(bb);
        return 0;
    }
    point_t cur = {zb, zb + r, zb + 2 * r, zb + 2 * r + r * r, db, bb, bb + r, bb + 2 * r,
                   bb + 3 * r};
    point_t nw = {zb + 2 * r + 2 * r * r, zb + 3 * r + 2 * r * r, zb + 4 * r + 2 * r * r,
                  zb + 4 * r + 3 * r * r, db + r, bb + 4 * r, bb + 5 * r, bb + 6 * r,
                  bb + 7 * r};
    cplx *p_prev = zb + 4 * r + 4 * r * r, *d_prev = p_prev + r;
    cplx *vec_prev = d_prev + r, *dvec_prev = vec_prev + r * r;
    double *g_prev = db + 2 * r, *sign_cur = db + 3 * r;
    uint8_t *conv = bb + 8 * r, *left = bb + 9 * r;
    int status = 1;
    for (int64_t j = 0; j < r; j++) {
        cur.p[j] = p_prev[j] = start_p[j];
        for (int64_t i = 0; i < r; i++) cur.vec[j * r + i] = start_vec[j * r + i];
        sign_cur[j] = -1.0;  /* at V = 0+ the air damps every structural mode */
        cur.osc[j] = fabs(cimag(cur.p[j])) > c[STATIC_ROOT] * omega0[j];
        cur.steer[j] = steers(st, lane, cur.p[j], 0.0);
        left[j] = 0;
    }
    coincident(cur.p, cur.vec, left, cur.twin, r, cur.coin, nw.twin);  /* no twins yet */
    double v_cur = 0.0, v_prev = 0.0, best = fabs(divergence);
    if (near)
        for (int64_t j = 0; j < r; j++) near[j] = cur.p[j];
    int64_t points = 1, at = 0;
    const double min_step = 1e-6 * fmax(stops[nstops - 1], 1.0);
    double step = fmin(stops[0], c[FIRST_STEP] * stops[nstops - 1]);
    int retry = 0, controlled = 1;
    while (at < nstops && v_cur < until) {
        const double stop = stops[at], v0 = v_cur;
        const double trial = retry ? step : fmin(2.0 * step, stop - v0);
        step = trial;
        /* the last stretch to a stop within roundoff of the step goes to the stop itself */
        const double v = trial >= (1.0 - 1e-9) * (stop - v0) ? stop : v0 + trial;
        const double u = v - v0, span = points >= 2 ? v0 - v_prev : 1.0;
        int ok = 1;
        for (int64_t j = 0; j < r; j++) {
            const cplx pc = cur.p[j], dc = cur.d[j];
            const cplx secant = (pc - p_prev[j]) / span;
            const cplx cubic = (dc + d_prev[j] - 2.0 * secant) / (span * span);
            const cplx quad = points >= 3 ? (2.0 * dc + d_prev[j] - 3.0 * secant) / span
                                          : (p_prev[j] - pc + dc * span) / (span * span);
            /* cubic Hermite in speed through the last two points (quadratic from V = 0); a
             * root on the real axis (static) along its tangent, as a pair that split on the
             * real axis lies on a branch point */
            const int real = !cur.osc[j] && points >= 2;
            const cplx guess = real ? pc + u * dc
                               : points >= 2 ? pc + u * (dc + u * (quad + (points >= 3 ? u * cubic
                                                                                      : 0.0)))
                                             : pc;
            /* the vector along its tangent; a steering root's with the quadratic and cubic
             * terms of the same Hermite through the last two points added, less their part
             * along the last vector: that part only rescales and turns the vector (which
             * the normalisation of each solve fixes anew), while Newton's first correction
             * of p is second order in the rest (docs/theory.md section 8) */
            cplx *x = nw.vec + j * r;
            const cplx *xc = cur.vec + j * r, *dxc = cur.dvec + j * r;
            const cplx *xp = vec_prev + j * r, *dxp = dvec_prev + j * r;
            for (int64_t i = 0; i < r; i++) x[i] = xc[i] + u * dxc[i];
            const int hermite = !real && points >= 3 && cur.steer[j];
            if (hermite) {
                cplx more[r], along = 0.0;
                for (int64_t i = 0; i < r; i++) {
                    const cplx sec = (xc[i] - xp[i]) / span;
                    more[i] = u * u * ((2.0 * dxc[i] + dxp[i] - 3.0 * sec) / span
                                       + u * (dxc[i] + dxp[i] - 2.0 * sec) / (span * span));
                    along += mul(conj(xc[i]), more[i]);
                }
                for (int64_t i = 0; i < r; i++) x[i] += more[i] - mul(along, xc[i]);
            }
            nw.p[j] = guess;
            ++*root_solves;
            conv[j] = solve_root(st, rw, lane, v, tol, iterations, &nw.p[j], x, &nw.d[j],
                                 nw.dvec + j * r, systems);
            if (!conv[j] && hermite) {  /* near a branch point: from the tangent alone */
                for (int64_t i = 0; i < r; i++) x[i] = xc[i] + u * dxc[i];
                nw.p[j] = guess;
                ++*root_solves;
                conv[j] = solve_root(st, rw, lane, v, tol, iterations, &nw.p[j], x, &nw.d[j],
                                     nw.dvec + j * r, systems);
            }
            /* Near the real axis a p-k root can cross it in a step where Newton cannot
             * follow (docs/theory.md section 8): a root that failed and did not steer
             * starts once more on the other side of the axis, off it by as much as it was
             * predicted to move, or on it. */
            if (!conv[j] && !cur.steer[j] && points >= 2) {
                const double shift = cabs(guess - pc) + c[STATIC_ROOT] * omega0[j];
                cplx again = real ? guess + I * shift : creal(guess), dp;
                cplx xa[r], dxa[r];
                for (int64_t i = 0; i < r; i++) xa[i] = xc[i] + u * dxc[i];
                ++*root_solves;
                if (solve_root(st, rw, lane, v, tol, iterations, &again, xa, &dp, dxa,
                               systems)) {
                    nw.p[j] = again, nw.d[j] = dp, conv[j] = 1;
                    for (int64_t i = 0; i < r; i++) x[i] = xa[i], nw.dvec[j * r + i] = dxa[i];
                }
            }
            nw.g[j] = damping(nw.p[j]);
            nw.steer[j] = steers(st, lane, nw.p[j], v);
            nw.osc[j] = fabs(cimag(nw.p[j])) > c[STATIC_ROOT] * omega0[j];
            left[j] = !cur.osc[j] && nw.osc[j];
        }
        coincident(nw.p, nw.vec, left, cur.twin, r, nw.coin, nw.twin);
        for (int64_t j = 0; j < r; j++) {
            const int tight = nw.steer[j];
            const int same = mac(cur.vec + j * r, nw.vec + j * r, r) >= 0.9;
            /* a steering root must not jump onto the real axis within a step */
            const int lost = cur.steer[j] && !tight && !same;
            if ((tight && (!conv[j] || !same || (nw.coin[j] && !cur.coin[j]))) || lost) ok = 0;
        }
        if (ok && points >= 3)
            for (int64_t j = 0; j < r && ok; j++)
                if (hidden(v_prev, v0, v, g_prev[j], cur.g[j], nw.g[j])) ok = 0;
        const int accept = ok || trial <= min_step || points >= c[MAX_MARCH_POINTS];
        if (!accept) {
            retry = 1;
            step = trial / 2.0;
            continue;
        }
        retry = 0;
        if (!ok) controlled = 0;  /* accepted without meeting the step control */
        for (int64_t j = 0; j < r; j++) {
            const double sg = sign(nw.g[j]);
            if (sg * sign_cur[j] < 0 && nw.osc[j] && cur.osc[j] &&
                !bracket_add(out, lane, j, nw.g[j] > 0, v_cur, v, r, cur.p[j],
                             cur.vec + j * r, cur.d[j], cur.dvec + j * r, nw.p[j],
                             nw.vec + j * r, nw.d[j], nw.dvec + j * r)) {
                status = 0;
                goto end;
            }
            sign_cur[j] = sg;
        }
        if (near && fabs(v - divergence) < best) {
            best = fabs(v - divergence);
            for (int64_t j = 0; j < r; j++) near[j] = nw.p[j];
        }
        const int hit = v >= stop;
        if (hit && stop_p)
            for (int64_t j = 0; j < r; j++)
                stop_p[at * r + j] = nw.p[j], stop_ok[at * r + j] = conv[j] && !nw.coin[j];
        v_prev = v_cur, v_cur = v;
        for (int64_t j = 0; j < r; j++) p_prev[j] = cur.p[j], d_prev[j] = cur.d[j];
        for (int64_t i = 0; i < r * r; i++) vec_prev[i] = cur.vec[i], dvec_prev[i] = cur.dvec[i];
        for (int64_t j = 0; j < r; j++) g_prev[j] = cur.g[j];
        point_t swap = cur;  /* the trial becomes the last point; twins carry over */
        cur = nw, nw = swap;
        points++;
        at += hit;
    }
end:
    *reached = v_cur;
    free(zb), free(db), free(bb);
    return status ? (controlled ? 1 : 2) : 0;
}

/* ------------------------------------------------------------------ Python's side */
/* A buffer of exactly `need` bytes, or (each) a whole, non-zero number of them. */
static int sized(Py_buffer *b, Py_ssize_t need, int each, const char *name) {
    if (each ? (need > 0 && (b->len == 0 || b->len % need != 0)) : b->len != need) {
        PyErr_Format(PyExc_ValueError, "%s has %zd bytes, not %s%zd", name, b->len,
                     each ? "a multiple of " : "", need);
        return 0;
    }
    return 1;
}

static int kernel_args(int family, Py_buffer *flags, Py_buffer *params, kernel_t *kern) {
    if (family != STRIP && family != DLM) {
        PyErr_Format(PyExc_ValueError, "family %d: must be 0 (strip) or 1 (dlm)", family);
        return 0;
    }
    kern->family = family;
    kern->flags = flags->buf;
    kern->params = params->buf;
    kern->nparams = params->len / (Py_ssize_t)sizeof(double);
    if (family == STRIP ? kern->nparams != 16 : kern->nparams < 2) {
        PyErr_Format(PyExc_ValueError, "params: %zd numbers for family %d", kern->nparams,
                     family);
        return 0;
    }
    return 1;
}

static int lanes_valid(const int64_t *model, Py_ssize_t m, Py_ssize_t models) {
    for (Py_ssize_t e = 0; e < m; e++)
        if (model[e] < 0 || model[e] >= models) {
            PyErr_Format(PyExc_ValueError, "model %lld: not one of the %zd", (long long)model[e],
                         models);
            return 0;
        }
    return 1;
}

/* kernel(family, flags, params, lanes, p, w, v, k, coef, piece): psi_j and derivatives
 * (coef (m, 4, J) complex) and piece (m,) int64 of m roots, as flutter_solver uses them. */
static PyObject *py_kernel(PyObject *self, PyObject *args) {
    (void)self;
    int family;
    Py_buffer b[9];
    if (!PyArg_ParseTuple(args, "iy*y*y*y*y*y*y*w*w*", &family, &b[0], &b[1], &b[2], &b[3],
                          &b[4], &b[5], &b[6], &b[7], &b[8]))
        return NULL;
    PyObject *out = NULL;
    kernel_t kern;
    const Py_ssize_t m = b[2].len / (Py_ssize_t)sizeof(int64_t);
    const int64_t nj = terms_of(family);
    if (!kernel_args(family, &b[0], &b[1], &kern) ||
        !sized(&b[3], m * (Py_ssize_t)sizeof(cplx), 0, "p") ||
        !sized(&b[4], m * (Py_ssize_t)sizeof(double), 0, "w") ||
        !sized(&b[5], m * (Py_ssize_t)sizeof(double), 0, "v") ||
        !sized(&b[6], m * (Py_ssize_t)sizeof(double), 0, "k") ||
        !sized(&b[7], m * 4 * nj * (Py_ssize_t)sizeof(cplx), 0, "coef") ||
        !sized(&b[8], m * (Py_ssize_t)sizeof(int64_t), 0, "piece"))
        goto done;
    const int64_t *lanes = b[2].buf;
    if (family == STRIP && !lanes_valid(lanes, m, b[0].len)) goto done;  /* a flag each */
    for (Py_ssize_t e = 0; e < m; e++)
        ((int64_t *)b[8].buf)[e] =
            psi(&kern, lanes[e], ((cplx *)b[3].buf)[e], ((double *)b[4].buf)[e],
                ((double *)b[5].buf)[e], ((double *)b[6].buf)[e],
                (cplx *)b[7].buf + e * 4 * nj);
    out = Py_NewRef(Py_None);
done:
    for (int i = 0; i < 9; i++) PyBuffer_Release(&b[i]);
    return out;
}

/* The stack of models, a tuple (r, pieces, family, flags, params, terms, w2, g_s, b, cos,
 * omega0, constants): flutter_solver._Stack.args.  Its buffers go to b[0..8]. */
static int stack_parse(PyObject *args, stack_t *st, Py_buffer *b) {
    Py_ssize_t r, pieces;
    int family;
    if (!PyArg_ParseTuple(args, "nniy*y*y*y*y*y*y*y*y*;stack", &r, &pieces, &family, &b[0],
                          &b[1], &b[2], &b[3], &b[4], &b[5], &b[6], &b[7], &b[8]))
        return 0;
    const Py_ssize_t d = sizeof(double), models = b[5].len / d;
    st->r = r, st->pieces = pieces, st->models = models, st->nj = terms_of(family);
    if (kernel_args(family, &b[0], &b[1], &st->kern) &&
        sized(&b[2], models * pieces * st->nj * r * padded(r + 1) * d, 0, "terms") &&
        sized(&b[3], models * r * d, 0, "w2") && sized(&b[4], models * d, 0, "g_s") &&
        sized(&b[6], models * d, 0, "cos") && sized(&b[7], models * r * d, 0, "omega0") &&
        sized(&b[8], CONSTANTS * d, 0, "constants") &&
        (family != STRIP || sized(&b[0], models, 0, "flags"))) {
        st->terms = b[2].buf, st->w2 = b[3].buf, st->g_s = b[4].buf, st->b = b[5].buf;
        st->cos = b[6].buf, st->omega0 = b[7].buf, st->c = b[8].buf;
        return 1;
    }
    for (int i = 0; i < 9; i++) PyBuffer_Release(&b[i]);
    return 0;
}

/* solve(stack, model, v, p, x, dp, dx, done, tol, iterations): solve_root for each of m
 * roots (model (m,) int64, v (m,), p (m,) and x (m, r) complex: the guesses, replaced by
 * the roots; dp, dx their tangents; done (m,) uint8); the number of bordered systems. */
static PyObject *py_solve(PyObject *self, PyObject *args) {
    (void)self;
    PyObject *stack;
    Py_buffer sb[9], b[7];
    double tol;
    Py_ssize_t iterations;
    if (!PyArg_ParseTuple(args, "O!y*y*w*w*w*w*w*dn", &PyTuple_Type, &stack, &b[0], &b[1],
                          &b[2], &b[3], &b[4], &b[5], &b[6], &tol, &iterations))
        return NULL;
    PyObject *out = NULL;
    stack_t st;
    if (!stack_parse(stack, &st, sb)) {
        for (int i = 0; i < 7; i++) PyBuffer_Release(&b[i]);
        return NULL;
    }
    const Py_ssize_t d = sizeof(double), z = sizeof(cplx), m = b[0].len / sizeof(int64_t);
    const int64_t r = st.r;
    root_work_t rw;
    if (sized(&b[1], m * d, 0, "v") && sized(&b[2], m * z, 0, "p") &&
        sized(&b[3], m * r * z, 0, "x") && sized(&b[4], m * z, 0, "dp") &&
        sized(&b[5], m * r * z, 0, "dx") && sized(&b[6], m, 0, "done") &&
        lanes_valid(b[0].buf, m, st.models)) {
        if (!root_work_init(&rw, r, st.nj)) {
            PyErr_NoMemory();
        } else {
            int64_t systems = 0;
            const int64_t *model = b[0].buf;
            const double *v = b[1].buf;
            cplx *p = b[2].buf, *x = b[3].buf, *dp = b[4].buf, *dx = b[5].buf;
            uint8_t *done = b[6].buf;
            Py_BEGIN_ALLOW_THREADS
            for (Py_ssize_t e = 0; e < m; e++)
                done[e] = solve_root(&st, &rw, model[e], v[e], tol, iterations, p + e,
                                     x + e * r, dp + e, dx + e * r, &systems);
            Py_END_ALLOW_THREADS
            root_work_free(&rw);
            out = PyLong_FromLongLong(systems);
        }
    }
    for (int i = 0; i < 9; i++) PyBuffer_Release(&sb[i]);
    for (int i = 0; i < 7; i++) PyBuffer_Release(&b[i]);
    return out;
}

/* march(stack, start_p, start_vec, stops, until, divergence, near, stop_p, stop_ok,
 * controlled, reached): march_lane for each of the L models of the stack: start_p (L, r),
 * start_vec (L, r, r) complex, stops (L, S), until (L,), divergence (L,); near (L, r)
 * complex, or None; stop_p (L, S, r) complex and stop_ok (L, S, r) uint8, or both None;
 * controlled (L,) uint8, reached (L,).  Returns (brackets, systems, root solves): the
 * brackets as bytes of rows of doubles (lane, root, onset, lo, hi, then at lo and at hi p,
 * x (r), dp, dx (r) as complex pairs). */
static PyObject *py_march(PyObject *self, PyObject *args) {
    (void)self;
    PyObject *stack, *opt[3];
    Py_buffer sb[9], b[10];
    int have[10] = {1, 1, 1, 1, 1, 0, 0, 0, 1, 1};
    if (!PyArg_ParseTuple(args, "O!y*y*y*y*y*OOOw*w*", &PyTuple_Type, &stack, &b[0], &b[1],
                          &b[2], &b[3], &b[4], &opt[0], &opt[1], &opt[2], &b[8], &b[9]))
        return NULL;
    PyObject *out = NULL;
    int failed = 0;
    for (int i = 0; i < 3; i++)
        if (opt[i] != Py_None) {
            if (PyObject_GetBuffer(opt[i], &b[5 + i], PyBUF_WRITABLE | PyBUF_C_CONTIGUOUS) < 0) {
                failed = 1;
                break;
            }
            have[5 + i] = 1;
        }
    stack_t st;
    if (failed || !stack_parse(stack, &st, sb)) {
        for (int i = 0; i < 10; i++)
            if (have[i]) PyBuffer_Release(&b[i]);
        return NULL;
    }
    const Py_ssize_t d = sizeof(double), z = sizeof(cplx), lanes = st.models, r = st.r;
    const Py_ssize_t nstops = lanes ? b[2].len / (lanes * d) : 0;
    brackets_t br = {NULL, 0, 0, 5 + 2 * 2 * (2 + 2 * r)};
    if (sized(&b[0], lanes * r * z, 0, "start_p") &&
        sized(&b[1], lanes * r * r * z, 0, "start_vec") &&
        sized(&b[2], lanes * nstops * d, 0, "stops") && nstops > 0 &&
        sized(&b[3], lanes * d, 0, "until") && sized(&b[4], lanes * d, 0, "divergence") &&
        (!have[5] || sized(&b[5], lanes * r * z, 0, "near")) &&
        (have[6] == have[7]) &&
        (!have[6] || sized(&b[6], lanes * nstops * r * z, 0, "stop_p")) &&
        (!have[7] || sized(&b[7], lanes * nstops * r, 0, "stop_ok")) &&
        sized(&b[8], lanes, 0, "controlled") && sized(&b[9], lanes * d, 0, "reached")) {
        root_work_t rw;
        if (!root_work_init(&rw, r, st.nj)) {
            PyErr_NoMemory();
        } else {
            int64_t systems = 0, solves = 0;
            int status = 1;
            const cplx *start_p = b[0].buf, *start_vec = b[1].buf;
            const double *stops = b[2].buf, *until = b[3].buf, *divergence = b[4].buf;
            cplx *near = have[5] ? b[5].buf : NULL, *stop_p = have[6] ? b[6].buf : NULL;
            uint8_t *stop_ok = have[7] ? b[7].buf : NULL, *controlled = b[8].buf;
            double *reached = b[9].buf;
            Py_BEGIN_ALLOW_THREADS
            for (Py_ssize_t l = 0; l < lanes && status; l++) {
                status = march_lane(&st, &rw, l, start_p + l * r, start_vec + l * r * r,
                                    stops + l * nstops, nstops, until[l], divergence[l],
                                    near ? near + l * r : NULL,
                                    stop_p ? stop_p + l * nstops * r : NULL,
                                    stop_ok ? stop_ok + l * nstops * r : NULL, &br,
                                    reached + l, &systems, &solves);
                controlled[l] = status == 1;
            }
            Py_END_ALLOW_THREADS
            root_work_free(&rw);
            if (!status)
                PyErr_NoMemory();
            else
                out = Py_BuildValue("(y#LL)", br.data ? (const char *)br.data : "",
                                    (Py_ssize_t)(br.count * br.width * d), (long long)systems,
                                    (long long)solves);
        }
    } else if (!PyErr_Occurred()) {
        PyErr_SetString(PyExc_ValueError, "march: no stops, or stop_p without stop_ok");
    }
    free(br.data);
    for (int i = 0; i < 9; i++) PyBuffer_Release(&sb[i]);
    for (int i = 0; i < 10; i++)
        if (have[i]) PyBuffer_Release(&b[i]);
    return out;
}

/* use(build=None): the build of the Newton iteration in use ("avx2" or "any"), after
 * switching to `build` if given (the tests compare the builds; both give one answer to
 * roundoff). */
static int avx2_runs(void) {
#ifdef HAVE_AVX2
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
    return 0;
#endif
}

static PyObject *py_use(PyObject *self, PyObject *args) {
    (void)self;
    const char *build = NULL;
    if (!PyArg_ParseTuple(args, "|z", &build)) return NULL;
    if (build && strcmp(build, "any") == 0) {
        solve_root = solve_root_any;
    } else if (build && strcmp(build, "avx2") == 0 && avx2_runs()) {
#ifdef HAVE_AVX2
        solve_root = solve_root_avx2;
#endif
    } else if (build) {
        PyErr_Format(PyExc_ValueError, "build %s: not one of this machine's (%s)", build,
                     avx2_runs() ? "avx2, any" : "any");
        return NULL;
    }
    return PyUnicode_FromString(solve_root == solve_root_any ? "any" : "avx2");
}

/* hidden(x0, x1, x2, y0, y1, y2): the step control's parabola test (for the tests). */
static PyObject *py_hidden(PyObject *self, PyObject *args) {
    (void)self;
    double x[3], y[3];
    if (!PyArg_ParseTuple(args, "dddddd", &x[0], &x[1], &x[2], &y[0], &y[1], &y[2]))
        return NULL;
    return PyBool_FromLong(hidden(x[0], x[1], x[2], y[0], y[1], y[2]));
}

static PyMethodDef methods[] = {
    {"hidden", py_hidden, METH_VARARGS, "Does a parabola hide a crossing in the step?"},
    {"use", py_use, METH_VARARGS, "The build of the Newton iteration in use (or switch)."},
    {"kernel", py_kernel, METH_VARARGS, "psi_j of Eq. T8.3 and their derivatives."},
    {"solve", py_solve, METH_VARARGS, "The p-k Newton iteration of many roots."},
    {"march", py_march, METH_VARARGS, "The p-k speed march of many cases."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_pk",
                                    "The compiled p-k Newton iteration (_pk.c).", -1,
                                    methods, NULL, NULL, NULL, NULL};

/* FAMILIES: {name: (code, J)} of the kernels above (wingstore.compiled.FAMILIES); BUILDS:
 * the builds of the Newton iteration this machine runs, the one in use first; WIDTH: the
 * padding of the columns ("the Newton step"). */
PyMODINIT_FUNC PyInit__pk(void) {
#ifdef HAVE_AVX2
    if (avx2_runs()) solve_root = solve_root_avx2;
#endif
    PyObject *mod = PyModule_Create(&module);
    if (!mod) return NULL;
    PyObject *families = Py_BuildValue("{s:(iL),s:(iL)}", "strip", STRIP,
                                       (long long)terms_of(STRIP), "dlm", DLM,
                                       (long long)terms_of(DLM));
    PyObject *builds = avx2_runs() ? Py_BuildValue("(ss)", "avx2", "any")
                                   : Py_BuildValue("(s)", "any");
    /* PyModule_AddObjectRef leaves the references with the caller, whatever the outcome */
    const int ok = families && builds && PyModule_AddObjectRef(mod, "FAMILIES", families) == 0 &&
                   PyModule_AddObjectRef(mod, "BUILDS", builds) == 0 &&
                   PyModule_AddIntConstant(mod, "WIDTH", WIDTH) == 0;
    Py_XDECREF(families);
    Py_XDECREF(builds);
    if (!ok) {
        Py_DECREF(mod);
        return NULL;
    }
    return mod;
}
