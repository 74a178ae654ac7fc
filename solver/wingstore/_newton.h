/* The Newton step of the p-k iteration and one root's Newton iteration (_pk.c, sections
 * "the Newton step" and "one root"), for vectors of VEC_DOUBLES doubles: _pk.c includes this
 * file once for each build of them, with NEWTON(name) naming that build's functions.  The
 * data (work_t, stack_t, root_work_t) and everything else are _pk.c's. */

typedef double NEWTON(vec) __attribute__((vector_size(8 * VEC_DOUBLES)));
typedef double NEWTON(vec_unaligned) __attribute__((vector_size(8 * VEC_DOUBLES), aligned(8)));
#define vec NEWTON(vec)
#define vec_unaligned NEWTON(vec_unaligned)

static inline vec *NEWTON(column)(double *plane, int64_t c, int64_t ld) {
    return (vec *)(plane + c * ld);
}

/* One root's Newton step (_pk.c, "the Newton step"). */
static inline __attribute__((always_inline)) int NEWTON(bordered)(
    const work_t *ws, int64_t r, int64_t nj, const double *a, const double *w2, double g,
    const cplx *coef, cplx p, double w, double floor, const cplx *x, const cplx *x0h,
    cplx *step, cplx *slope) {
    const int64_t n = r + 1, ld = padded(n), vs = ld / VEC_DOUBLES;
    double *mr = ws->mr, *mi = ws->mi;
    /* d(T x)/d(Im p) through w = Im p: zero while the root is static */
    const double moving = fabs(cimag(p)) > floor ? (cimag(p) > 0 ? 1.0 : -1.0) : 0.0;
    /* T's columns -sum_j psi_j A_j (Eq. T8.3; the rest below), then A_j x: each sum held
     * in registers (a pass for each, over the A_j in cache) */
    for (int64_t k = 0; k < r; k++) {
        vec *tr = NEWTON(column)(mr, k, ld), *ti = NEWTON(column)(mi, k, ld);
        for (int64_t v = 0; v < vs; v++) {
            vec sr = {0.0}, si = {0.0};
            for (int64_t j = 0; j < nj; j++) {
                const vec e = ((const vec_unaligned *)(a + (j * r + k) * ld))[v];
                sr -= creal(coef[j]) * e, si -= cimag(coef[j]) * e;
            }
            tr[v] = sr, ti[v] = si;
        }
    }
    for (int64_t j = 0; j < nj; j++) {
        vec *yr = NEWTON(column)(ws->yr, j, ld), *yi = NEWTON(column)(ws->yi, j, ld);
        for (int64_t v = 0; v < vs; v++) {
            vec sr = {0.0}, si = {0.0};
            for (int64_t k = 0; k < r; k++) {
                const vec e = ((const vec_unaligned *)(a + (j * r + k) * ld))[v];
                sr += e * creal(x[k]), si += e * cimag(x[k]);
            }
            yr[v] = sr, yi[v] = si;
        }
    }
    for (int64_t c = 0; c < 4; c++) {
        vec *qr = NEWTON(column)(ws->pr, c, ld), *qi = NEWTON(column)(ws->pi, c, ld);
        for (int64_t v = 0; v < vs; v++) {
            vec sr = {0.0}, si = {0.0};
            for (int64_t j = 0; j < nj; j++) {
                const double cr = creal(coef[c * nj + j]), ci = cimag(coef[c * nj + j]);
                const vec ur = NEWTON(column)(ws->yr, j, ld)[v];
                const vec ui = NEWTON(column)(ws->yi, j, ld)[v];
                sr += cr * ur - ci * ui, si += cr * ui + ci * ur;
            }
            qr[v] = sr, qi[v] = si;
        }
    }
    /* T = p^2 I + (1 + g_s p / w) W^2 - sum_j psi_j A_j; column r the border, row r the
     * normalisation; columns n, n + 1, n + 2 the right-hand sides */
    const double *pr = ws->pr, *pi = ws->pi;
    double *bor_r = mr + r * ld, *bor_i = mi + r * ld;
    double *br = mr + n * ld, *bi = mi + n * ld;
    const cplx pp = mul(p, p), q = p / w, gq = g * q;
    cplx norm = 1.0;
    for (int64_t i = 0; i < r; i++) {
        const cplx diag = (1.0 + gq) * w2[i], xi = x[i];
        mr[i * ld + i] += creal(pp + diag), mi[i * ld + i] += cimag(pp + diag);
        const cplx border = mul(2.0 * p + g / w * w2[i], xi) - CMPLX(pr[ld + i], pi[ld + i]);
        bor_r[i] = creal(border), bor_i[i] = cimag(border);
        mr[i * ld + r] = creal(x0h[i]), mi[i * ld + r] = cimag(x0h[i]);
        const cplx f = CMPLX(pr[i], pi[i]) - mul(pp + diag, xi);
        const cplx dw = (mul(-(gq / w) * w2[i], xi) - CMPLX(pr[2 * ld + i], pi[2 * ld + i]))
                        * moving;
        br[i] = creal(f), bi[i] = cimag(f);
        br[ld + i] = creal(dw), bi[ld + i] = cimag(dw);
        br[2 * ld + i] = pr[3 * ld + i], bi[2 * ld + i] = pi[3 * ld + i];
        norm -= mul(x0h[i], xi);
    }
    for (int64_t i = r; i < ld; i++)
        for (int64_t c = r; c < n + 3; c++) mr[c * ld + i] = mi[c * ld + i] = 0.0;
    br[r] = creal(norm), bi[r] = cimag(norm);
    /* LU with partial pivoting by |Re| + |Im| (zgetrf), the right-hand sides eliminated
     * alongside; the pivots' inverses kept apart and each pivot column zeroed from its
     * diagonal down, so that the back substitution may run over whole vectors of U's
     * columns */
    double *lr = ws->lr, *li = ws->li;
    for (int64_t k = 0; k < n; k++) {
        double *ckr = mr + k * ld, *cki = mi + k * ld;
        int64_t piv = k;
        double best = fabs(ckr[k]) + fabs(cki[k]);
        for (int64_t i = k + 1; i < n; i++) {
            const double size = fabs(ckr[i]) + fabs(cki[i]);
            if (size > best) best = size, piv = i;
        }
        if (best == 0.0) {
            for (int64_t i = 0; i < ld; i++) lr[i] = li[i] = 0.0;
            return 0;
        }
        if (piv != k)
            for (int64_t c = k; c < n + 3; c++) {
                double t = mr[c * ld + k];
                mr[c * ld + k] = mr[c * ld + piv], mr[c * ld + piv] = t;
                t = mi[c * ld + k];
                mi[c * ld + k] = mi[c * ld + piv], mi[c * ld + piv] = t;
            }
        const cplx inv = inverse(CMPLX(ckr[k], cki[k]));
        ws->pivot[k] = inv;
        lr[k] = li[k] = 0.0;  /* row k's multiplier of the step before */
        for (int64_t i = k + 1; i < n; i++) {
            const cplx f = mul(CMPLX(ckr[i], cki[i]), inv);
            lr[i] = creal(f), li[i] = cimag(f);
        }
        for (int64_t i = k; i < n; i++) ckr[i] = cki[i] = 0.0;
        const int64_t first = (k + 1) / VEC_DOUBLES, count = vs - first;
        const vec *fr = (const vec *)lr + first, *fi = (const vec *)li + first;
        for (int64_t c = k + 1; c < n + 3; c++) {
            const double ur = mr[c * ld + k], ui = mi[c * ld + k];
            vec *vr = NEWTON(column)(mr, c, ld) + first, *vi = NEWTON(column)(mi, c, ld) + first;
            for (int64_t v = 0; v < count; v++) {
                vr[v] -= fr[v] * ur - fi[v] * ui;
                vi[v] -= fr[v] * ui + fi[v] * ur;
            }
        }
    }
    /* back substitution by columns of U: row i of each right-hand side final, then taken
     * from the rows above */
    for (int64_t i = n - 1; i >= 0; i--) {
        const cplx inv = ws->pivot[i];
        const vec *ur = NEWTON(column)(mr, i, ld), *ui = NEWTON(column)(mi, i, ld);
        const int64_t count = (i + VEC_DOUBLES - 1) / VEC_DOUBLES;  /* rows 0..i-1 */
        for (int64_t c = 0; c < 3; c++) {
            double *sr = br + c * ld, *si = bi + c * ld;
            const double re = sr[i], im = si[i];
            const double tr = re * creal(inv) - im * cimag(inv);
            const double ti = re * cimag(inv) + im * creal(inv);
            sr[i] = tr, si[i] = ti;
            vec *vr = (vec *)sr, *vi = (vec *)si;
            for (int64_t v = 0; v < count; v++) {
                vr[v] -= ur[v] * tr - ui[v] * ti;
                vi[v] -= ur[v] * ti + ui[v] * tr;
            }
        }
    }
    /* the p-k condition: Im of the border's unknown carries the change of w */
    const double lift = 1.0 + bi[ld + r];
    const double s0 = bi[r] / lift, s2 = bi[2 * ld + r] / lift;
    for (int64_t i = 0; i < n; i++) {
        step[i] = CMPLX(br[i] - s0 * br[ld + i], bi[i] - s0 * bi[ld + i]);
        slope[i] = CMPLX(br[2 * ld + i] - s2 * br[ld + i], bi[2 * ld + i] - s2 * bi[ld + i]);
    }
    return 1;
}

/*  * Newton's method for one root (flutter_solver._Stack.solve), root of model `lane` at speed
 * v from the guess p, x: x0 = x / |x|^2 is the first iterate and the normalisation's row,
 * x0^H x = 1 (which the guess meets when |x| = 1, as the march's nearly do); the
 * iteration ends when the last correction of p is below tol relative, or below loose
 * (sqrt(QUADRATIC tol)), or when the next one, estimated by quadratic convergence from the
 * last two (rel^3 / last^2), is below NEXT tol; at most `iterations`; a root whose
 * correction is not finite has failed.  Then, as D and E are real, a root below the real
 * axis is replaced by its conjugate (the same physical root: every root on the upper
 * half-plane, so that two trackers on one root are seen), a root within ON_AXIS |p| of the
 * axis is put on it (and its tangent made real), and x, dx are scaled to |x| = 1.  p, x
 * become the root and its vector, dp, dx its tangent in V; returns whether it converged
 * and adds the bordered systems solved to *systems. */
static int NEWTON(solve_root)(const stack_t *st, root_work_t *rw, int64_t lane, double v,
                              double tol, int64_t iterations, cplx *p_io, cplx *x,
                              cplx *dp_out, cplx *dx, int64_t *systems) {
    const int64_t r = st->r, nj = st->nj, n = r + 1;
    const double *c = st->c;
    const double kappa = st->b[lane] / (v * st->cos[lane]);  /* k = kappa w */
    const double floor = c[K_MIN] / kappa, loose = fmax(tol, sqrt(c[QUADRATIC] * tol));
    const double scale = norm2(x, r);
    for (int64_t i = 0; i < r; i++) x[i] /= scale, rw->x0h[i] = conj(x[i]), dx[i] = 0.0;
    cplx p = *p_io, dp = 0.0;
    double last = 0.0;  /* the last relative correction of p (none yet) */
    int done = 0;
    for (int64_t it = 0; it < iterations; it++) {
        ++*systems;
        const double w = fmax(fabs(cimag(p)), floor);
        const int64_t piece = psi(&st->kern, lane, p, w, v, kappa * w, rw->coef);
        const double *a = st->terms + (lane * st->pieces + piece) * nj * r * padded(n);
        if (!NEWTON(bordered)(&rw->ws, r, nj, a, st->w2 + lane * r, st->g_s[lane], rw->coef, p, w,
                      floor, x, rw->x0h, rw->step, rw->slope))
            for (int64_t i = 0; i < n; i++) rw->step[i] = rw->slope[i] = NAN;
        for (int64_t i = 0; i < r; i++) x[i] += rw->step[i], dx[i] = rw->slope[i];
        p += rw->step[r];
        dp = rw->slope[r];
        const double rel = cabs(rw->step[r]) / fmax(cabs(p), floor);
        if (rel <= loose || rel * rel * rel <= c[NEXT] * tol * last * last) {
            done = 1;
            break;
        }
        last = rel;
        if (!isfinite(rel)) break;
    }
    if (cimag(p) < 0) {
        p = conj(p), dp = conj(dp);
        for (int64_t i = 0; i < r; i++) x[i] = conj(x[i]), dx[i] = conj(dx[i]);
    }
    if (fabs(cimag(p)) <= c[ON_AXIS] * cabs(p)) p = creal(p), dp = creal(dp);
    const double size = sqrt(norm2(x, r));
    for (int64_t i = 0; i < r; i++) x[i] /= size, dx[i] /= size;
    *p_io = p, *dp_out = dp;
    return done;
}

#undef vec
#undef vec_unaligned
