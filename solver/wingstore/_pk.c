/* The p-k Newton iteration, compiled: the scalar functions psi_j of Eq. T8.3 and their
 * derivatives (the family's kernel: strip theory, Eq. T8.2, or the doublet lattice's
 * spline, Eq. T7b.6), the assembly of Eq. T8.3 and the bordered solve of docs/theory.md
 * section 8, root by root, each root iterated to convergence (flutter_solver._Stack.solve).
 *
 * numpy did this in about 60 array calls per iteration, whatever the number of roots, each
 * a pass over memory; here each root's (r + 1)-square system is assembled and solved
 * where it lies in cache.  The solve is Gaussian elimination with partial pivoting by
 * |Re| + |Im|, as LAPACK's zgetrf, so the result is LAPACK's to roundoff.  Complex products
 * are written out in real arithmetic: C's complex multiplication checks every product for
 * infinities and NaNs (C11 Annex G), which doubles the time of the elimination; and the
 * matrices are kept as real and imaginary parts apart, whose row loops vectorise.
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

typedef double complex cplx;

static inline cplx mul(cplx a, cplx b) {
    return CMPLX(creal(a) * creal(b) - cimag(a) * cimag(b),
                 creal(a) * cimag(b) + cimag(a) * creal(b));
}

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
 * (an exact zero pivot). */
typedef struct {
    double *jr, *ji, *br, *bi, *axr, *axi, *pr, *pi;
} work_t;

static int work_init(work_t *ws, int64_t r, int64_t nj) {
    const int64_t n = r + 1;
    /* real and imaginary parts apart, so that the elimination's loops are plain real
     * multiply-adds over rows, which the compiler vectorises */
    ws->jr = malloc(sizeof(double) * (size_t)(2 * n * n + 6 * n + 2 * (nj + 4) * r));
    if (!ws->jr) return 0;
    ws->ji = ws->jr + n * n;
    ws->br = ws->ji + n * n, ws->bi = ws->br + 3 * n;      /* (3, n): the right-hand sides */
    ws->axr = ws->bi + 3 * n, ws->axi = ws->axr + nj * r;  /* (J, r): A_j x */
    ws->pr = ws->axi + nj * r, ws->pi = ws->pr + 4 * r;    /* (4, r): sum_j coef_cj A_j x */
    return 1;
}

static int bordered(const work_t *ws, int64_t r, int64_t nj, const double *a,
                    const double *w2, double g, const cplx *coef, cplx p, double w,
                    double floor, const cplx *x, const cplx *x0h, cplx *step, cplx *slope) {
    const int64_t n = r + 1;
    double *jr = ws->jr, *ji = ws->ji, *br = ws->br, *bi = ws->bi;
    double *axr = ws->axr, *axi = ws->axi, *pr = ws->pr, *pi = ws->pi;
    /* d(T x)/d(Im p) through w = Im p: zero while the root is static */
    const double moving = fabs(cimag(p)) > floor ? (cimag(p) > 0 ? 1.0 : -1.0) : 0.0;
    for (int64_t j = 0; j < nj; j++)
        for (int64_t i = 0; i < r; i++) {
            const double *row = a + (j * r + i) * r;
            double re = 0.0, im = 0.0;
            for (int64_t k = 0; k < r; k++) {
                re += row[k] * creal(x[k]);
                im += row[k] * cimag(x[k]);
            }
            axr[j * r + i] = re, axi[j * r + i] = im;
        }
    for (int64_t c = 0; c < 4; c++) {
        double *qr = pr + c * r, *qi = pi + c * r;
        for (int64_t i = 0; i < r; i++) qr[i] = qi[i] = 0.0;
        for (int64_t j = 0; j < nj; j++) {
            const double cr = creal(coef[c * nj + j]), ci = cimag(coef[c * nj + j]);
            const double *ur = axr + j * r, *ui = axi + j * r;
            for (int64_t i = 0; i < r; i++) {
                qr[i] += cr * ur[i] - ci * ui[i];
                qi[i] += cr * ui[i] + ci * ur[i];
            }
        }
    }
    /* T = p^2 I + (1 + g_s p / w) W^2 - sum_j psi_j A_j (Eq. T8.3) */
    for (int64_t i = 0; i < r; i++) {
        double *rr = jr + i * n, *ri = ji + i * n;
        for (int64_t k = 0; k < r; k++) rr[k] = ri[k] = 0.0;
        for (int64_t j = 0; j < nj; j++) {
            const double cr = creal(coef[j]), ci = cimag(coef[j]);
            const double *row = a + (j * r + i) * r;
            for (int64_t k = 0; k < r; k++) {
                rr[k] -= cr * row[k];
                ri[k] -= ci * row[k];
            }
        }
    }
    const cplx pp = mul(p, p), q = p / w, gq = g * q;
    cplx norm = 1.0;
    for (int64_t i = 0; i < r; i++) {
        const cplx diag = (1.0 + gq) * w2[i], xi = x[i];
        jr[i * n + i] += creal(pp + diag), ji[i * n + i] += cimag(pp + diag);
        const cplx border = mul(2.0 * p + g / w * w2[i], xi) - CMPLX(pr[r + i], pi[r + i]);
        jr[i * n + r] = creal(border), ji[i * n + r] = cimag(border);
        jr[r * n + i] = creal(x0h[i]), ji[r * n + i] = cimag(x0h[i]);
        const cplx f = CMPLX(pr[i], pi[i]) - mul(pp + diag, xi);
        const cplx dw = (mul(-(gq / w) * w2[i], xi) - CMPLX(pr[2 * r + i], pi[2 * r + i]))
                        * moving;
        br[i] = creal(f), bi[i] = cimag(f);
        br[n + i] = creal(dw), bi[n + i] = cimag(dw);
        br[2 * n + i] = pr[3 * r + i], bi[2 * n + i] = pi[3 * r + i];
        norm -= mul(x0h[i], xi);
    }
    jr[r * n + r] = ji[r * n + r] = 0.0;
    br[r] = creal(norm), bi[r] = cimag(norm);
    br[n + r] = bi[n + r] = br[2 * n + r] = bi[2 * n + r] = 0.0;
    /* LU with partial pivoting, the right-hand sides eliminated alongside; the
     * diagonal keeps the pivots' inverses for the back substitution */
    for (int64_t k = 0; k < n; k++) {
        int64_t piv = k;
        double best = fabs(jr[k * n + k]) + fabs(ji[k * n + k]);
        for (int64_t i = k + 1; i < n; i++) {
            const double size = fabs(jr[i * n + k]) + fabs(ji[i * n + k]);
            if (size > best) best = size, piv = i;
        }
        if (best == 0.0) return 0;
        if (piv != k) {
            for (int64_t c = k; c < n; c++) {
                double t = jr[k * n + c];
                jr[k * n + c] = jr[piv * n + c], jr[piv * n + c] = t;
                t = ji[k * n + c];
                ji[k * n + c] = ji[piv * n + c], ji[piv * n + c] = t;
            }
            for (int64_t c = 0; c < 3; c++) {
                double t = br[c * n + k];
                br[c * n + k] = br[c * n + piv], br[c * n + piv] = t;
                t = bi[c * n + k];
                bi[c * n + k] = bi[c * n + piv], bi[c * n + piv] = t;
            }
        }
        const cplx inv = inverse(CMPLX(jr[k * n + k], ji[k * n + k]));
        jr[k * n + k] = creal(inv), ji[k * n + k] = cimag(inv);
        const double *ur = jr + k * n, *ui = ji + k * n;
        for (int64_t i = k + 1; i < n; i++) {
            const cplx f = mul(CMPLX(jr[i * n + k], ji[i * n + k]), inv);
            const double fr = creal(f), fi = cimag(f);
            double *vr = jr + i * n, *vi = ji + i * n;
            for (int64_t c = k + 1; c < n; c++) {
                vr[c] -= fr * ur[c] - fi * ui[c];
                vi[c] -= fr * ui[c] + fi * ur[c];
            }
            for (int64_t c = 0; c < 3; c++) {
                const double sr = br[c * n + k], si = bi[c * n + k];
                br[c * n + i] -= fr * sr - fi * si;
                bi[c * n + i] -= fr * si + fi * sr;
            }
        }
    }
    for (int64_t c = 0; c < 3; c++) {
        double *sr = br + c * n, *si = bi + c * n;
        for (int64_t i = n - 1; i >= 0; i--) {
            double re = sr[i], im = si[i];
            const double *ur = jr + i * n, *ui = ji + i * n;
            for (int64_t k = i + 1; k < n; k++) {
                re -= ur[k] * sr[k] - ui[k] * si[k];
                im -= ur[k] * si[k] + ui[k] * sr[k];
            }
            sr[i] = re * ur[i] - im * ui[i];
            si[i] = re * ui[i] + im * ur[i];
        }
    }
    /* the p-k condition: Im of the border's unknown carries the change of w */
    const double lift = 1.0 + bi[n + r];
    const double s0 = bi[r] / lift, s2 = bi[2 * n + r] / lift;
    for (int64_t i = 0; i < n; i++) {
        step[i] = CMPLX(br[i] - s0 * br[n + i], bi[i] - s0 * bi[n + i]);
        slope[i] = CMPLX(br[2 * n + i] - s2 * br[n + i], bi[2 * n + i] - s2 * bi[n + i]);
    }
    return 1;
}

/* ------------------------------------------------------------------ the iteration
 * Newton's method for each of m roots (flutter_solver._Stack.solve): root e of model
 * model[e] at speed v[e] from p[e], x[e] (x0h[e] = its normalisation's row), to a last
 * correction below tol relative, or below loose (sqrt(QUADRATIC tol)), or with the next
 * one, estimated by quadratic convergence from the last two (rel^3 / last^2), below
 * next tol; at most `iterations`.  A root whose correction is not finite has failed.
 * p, x become the last iterates, dp, dx the tangent there, done[e] whether it converged.
 * Returns the number of bordered systems solved, or -1 if out of memory. */
typedef struct {
    int64_t r, nj, pieces;
    const kernel_t *kern;
    const double *terms, *w2, *g_s, *b, *cos;
    double k_min, tol, loose, next;
    int64_t iterations;
} stack_t;

static int64_t newton(const stack_t *st, int64_t m, const int64_t *model, const double *v,
                  cplx *p_all, cplx *x_all, const cplx *x0h_all, cplx *dp, cplx *dx_all,
                  uint8_t *done) {
    const int64_t r = st->r, nj = st->nj, n = r + 1;
    work_t ws;
    if (!work_init(&ws, r, nj)) return -1;
    cplx *buf = malloc(sizeof(cplx) * (size_t)(2 * n + 4 * nj));
    if (!buf) {
        free(ws.jr);
        return -1;
    }
    cplx *step = buf, *slope = buf + n, *coef = buf + 2 * n;
    int64_t systems = 0;
    for (int64_t e = 0; e < m; e++) {
        const int64_t lane = model[e];
        const double kappa = st->b[lane] / (v[e] * st->cos[lane]);  /* k = kappa w */
        const double floor = st->k_min / kappa;
        cplx p = p_all[e], *x = x_all + e * r, *dx = dx_all + e * r;
        double last = 0.0;  /* the last relative correction of p (none yet) */
        done[e] = 0;
        for (int64_t it = 0; it < st->iterations; it++) {
            systems++;
            const double w = fmax(fabs(cimag(p)), floor);
            const int64_t piece = psi(st->kern, lane, p, w, v[e], kappa * w, coef);
            const double *a = st->terms + (lane * st->pieces + piece) * nj * r * r;
            if (!bordered(&ws, r, nj, a, st->w2 + lane * r, st->g_s[lane], coef, p, w, floor,
                          x, x0h_all + e * r, step, slope))
                for (int64_t i = 0; i < n; i++) step[i] = slope[i] = NAN;
            for (int64_t i = 0; i < r; i++) x[i] += step[i], dx[i] = slope[i];
            p += step[r];
            dp[e] = slope[r];
            const double rel = cabs(step[r]) / fmax(cabs(p), floor);
            if (rel <= st->loose || rel * rel * rel <= st->next * st->tol * last * last) {
                done[e] = 1;
                break;
            }
            last = rel;
            if (!isfinite(rel)) break;
        }
        p_all[e] = p;
    }
    free(buf);
    free(ws.jr);
    return systems;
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
    for (Py_ssize_t e = 0; e < m; e++)
        if (family == STRIP && (lanes[e] < 0 || lanes[e] >= b[0].len)) {
            PyErr_Format(PyExc_ValueError, "lane %lld: no flag", (long long)lanes[e]);
            goto done;
        }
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

/* newton(r, pieces, family, flags, params, terms, w2, g_s, b, cos, k_min, tol, loose, next,
 * iterations, model, v, p, x, x0h, dp, dx, done): flutter_solver._Stack.solve's iteration,
 * returning the number of bordered systems solved; the arrays C-contiguous (float64, int64, complex128, uint8 as in stack_t and newton),
 * their sizes checked, as a wrong one would read or write outside them. */
static PyObject *py_newton(PyObject *self, PyObject *args) {
    (void)self;
    Py_ssize_t r, pieces, iterations;
    int family;
    double k_min, tol, loose, next;
    Py_buffer b[15];
    if (!PyArg_ParseTuple(args, "nniy*y*y*y*y*y*y*ddddny*y*w*w*y*w*w*w*", &r, &pieces,
                          &family, &b[0], &b[1], &b[2], &b[3], &b[4], &b[5], &b[6], &k_min,
                          &tol, &loose, &next, &iterations, &b[7], &b[8], &b[9], &b[10],
                          &b[11], &b[12], &b[13], &b[14]))
        return NULL;
    PyObject *out = NULL;
    kernel_t kern;
    const int64_t nj = terms_of(family);
    const Py_ssize_t d = sizeof(double), z = sizeof(cplx), i8 = sizeof(int64_t);
    const Py_ssize_t m = b[7].len / i8, models = b[5].len / d;
    if (!kernel_args(family, &b[0], &b[1], &kern) ||
        !sized(&b[2], models * pieces * nj * r * r * d, 0, "terms") ||
        !sized(&b[3], models * r * d, 0, "w2") || !sized(&b[4], models * d, 0, "g_s") ||
        !sized(&b[6], models * d, 0, "cos") ||
        (family == STRIP && !sized(&b[0], models, 0, "flags")) ||
        !sized(&b[8], m * d, 0, "v") || !sized(&b[9], m * z, 0, "p") ||
        !sized(&b[10], m * r * z, 0, "x") || !sized(&b[11], m * r * z, 0, "x0h") ||
        !sized(&b[12], m * z, 0, "dp") || !sized(&b[13], m * r * z, 0, "dx") ||
        !sized(&b[14], m, 0, "done"))
        goto done;
    const int64_t *model = b[7].buf;
    for (Py_ssize_t e = 0; e < m; e++)
        if (model[e] < 0 || model[e] >= models) {
            PyErr_Format(PyExc_ValueError, "model %lld: not one of the %zd", (long long)model[e],
                         models);
            goto done;
        }
    const stack_t st = {r, nj, pieces, &kern, b[2].buf, b[3].buf, b[4].buf, b[5].buf,
                        b[6].buf, k_min, tol, loose, next, iterations};
    int64_t status;
    Py_BEGIN_ALLOW_THREADS
    status = newton(&st, m, model, b[8].buf, b[9].buf, b[10].buf, b[11].buf, b[12].buf,
                    b[13].buf, b[14].buf);
    Py_END_ALLOW_THREADS
    if (status < 0)
        PyErr_NoMemory();
    else
        out = PyLong_FromLongLong(status);
done:
    for (int i = 0; i < 15; i++) PyBuffer_Release(&b[i]);
    return out;
}

static PyMethodDef methods[] = {
    {"kernel", py_kernel, METH_VARARGS, "psi_j of Eq. T8.3 and their derivatives."},
    {"newton", py_newton, METH_VARARGS, "The p-k Newton iteration of many roots."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_pk",
                                    "The compiled p-k Newton iteration (_pk.c).", -1,
                                    methods, NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__pk(void) { return PyModule_Create(&module); }
