/* One p-k Newton iteration of many roots: the assembly of Eq. T8.3 and the bordered solve
 * of docs/theory.md section 8, root by root (flutter_solver._Stack.solve).
 *
 * numpy would do this in about 40 array calls per iteration, whatever the number of roots,
 * each a pass over memory; here each root's (r + 1)-square system is assembled and solved
 * where it lies in cache.  The solve is Gaussian elimination with partial pivoting by
 * |Re| + |Im|, as LAPACK's zgetrf, so the result is LAPACK's to roundoff.  Complex products
 * are written out in real arithmetic: C's complex multiplication checks every product for
 * infinities and NaNs (C11 Annex G), which doubles the time of the elimination.
 *
 * A Python extension module built with the package (pyproject.toml, ext-modules); its
 * arrays come in through the buffer protocol, so it needs no numpy headers.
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

static inline double cabs1(cplx a) { return fabs(creal(a)) + fabs(cimag(a)); }

/* For each of the m roots: its terms block A = terms[pick] (J, r, r), model row w2, g_s;
 * coef (4, J) = psi_j and its derivatives in p, w and V (the family's kernel); p, w =
 * max(|Im p|, floor), the floor, x (r) and x0h (r).  Writes the Newton step of (x, p)
 * and the tangent d(x, p)/dV (each r + 1) with the p-k condition w = Im p eliminated
 * (docs/theory.md section 8).  Returns the number of singular systems (their step NaN).
 */
static int64_t bordered_step(int64_t m, int64_t r, int64_t nj, const double *terms,
                      const int64_t *pick, const int64_t *model, const double *w2_all,
                      const double *g_all, const cplx *coef_all, const cplx *p_all,
                      const double *w_all, const double *floor_all, const cplx *x_all,
                      const cplx *x0h_all, cplx *step_all, cplx *slope_all) {
    const int64_t n = r + 1;
    cplx *jac = malloc(sizeof(cplx) * (size_t)(n * n + 3 * n + (nj + 4) * r));
    if (!jac) return -1;
    cplx *rhs = jac + n * n;   /* (n, 3) */
    cplx *ax = rhs + 3 * n;    /* (J, r): A_j x */
    cplx *prod = ax + nj * r;  /* (4, r): sum_j coef_cj A_j x */
    int64_t singular = 0;
    for (int64_t e = 0; e < m; e++) {
        const double *a = terms + pick[e] * nj * r * r;
        const double *w2 = w2_all + model[e] * r;
        const double g = g_all[model[e]];
        const cplx *coef = coef_all + e * 4 * nj, *x = x_all + e * r, *x0h = x0h_all + e * r;
        const cplx p = p_all[e];
        const double w = w_all[e];
        /* d(T x)/d(Im p) through w = Im p: zero while the root is static */
        const double moving = fabs(cimag(p)) > floor_all[e] ? (cimag(p) > 0 ? 1.0 : -1.0)
                                                           : 0.0;
        for (int64_t j = 0; j < nj; j++)
            for (int64_t i = 0; i < r; i++) {
                const double *row = a + (j * r + i) * r;
                double re = 0.0, im = 0.0;
                for (int64_t k = 0; k < r; k++) {
                    re += row[k] * creal(x[k]);
                    im += row[k] * cimag(x[k]);
                }
                ax[j * r + i] = CMPLX(re, im);
            }
        for (int64_t c = 0; c < 4; c++)
            for (int64_t i = 0; i < r; i++) {
                cplx s = 0.0;
                for (int64_t j = 0; j < nj; j++) s += mul(coef[c * nj + j], ax[j * r + i]);
                prod[c * r + i] = s;
            }
        /* T = p^2 I + (1 + g_s p / w) W^2 - sum_j psi_j A_j (Eq. T8.3) */
        for (int64_t i = 0; i < r; i++)
            for (int64_t k = 0; k < r; k++) {
                double re = 0.0, im = 0.0;
                for (int64_t j = 0; j < nj; j++) {
                    const double v = a[(j * r + i) * r + k];
                    re -= creal(coef[j]) * v;
                    im -= cimag(coef[j]) * v;
                }
                jac[i * n + k] = CMPLX(re, im);
            }
        const cplx pp = mul(p, p), q = p / w, gq = g * q;
        for (int64_t i = 0; i < r; i++) {
            const cplx diag = (1.0 + gq) * w2[i];
            jac[i * n + i] += pp + diag;
            jac[i * n + r] = mul(2.0 * p + g / w * w2[i], x[i]) - prod[r + i];
            jac[r * n + i] = x0h[i];
            rhs[i * 3] = prod[i] - mul(pp + diag, x[i]);
            rhs[i * 3 + 1] = (mul(-(gq / w) * w2[i], x[i]) - prod[2 * r + i]) * moving;
            rhs[i * 3 + 2] = prod[3 * r + i];
        }
        cplx norm = 1.0;
        for (int64_t i = 0; i < r; i++) norm -= mul(x0h[i], x[i]);
        jac[r * n + r] = 0.0;
        rhs[r * 3] = norm;
        rhs[r * 3 + 1] = rhs[r * 3 + 2] = 0.0;
        /* LU with partial pivoting, the right-hand sides eliminated alongside */
        int bad = 0;
        for (int64_t k = 0; k < n && !bad; k++) {
            int64_t piv = k;
            double best = cabs1(jac[k * n + k]);
            for (int64_t i = k + 1; i < n; i++) {
                const double size = cabs1(jac[i * n + k]);
                if (size > best) best = size, piv = i;
            }
            if (best == 0.0) {
                bad = 1;
                break;
            }
            if (piv != k) {
                for (int64_t c = k; c < n; c++) {
                    const cplx t = jac[k * n + c];
                    jac[k * n + c] = jac[piv * n + c], jac[piv * n + c] = t;
                }
                for (int64_t c = 0; c < 3; c++) {
                    const cplx t = rhs[k * 3 + c];
                    rhs[k * 3 + c] = rhs[piv * 3 + c], rhs[piv * 3 + c] = t;
                }
            }
            const cplx inv = inverse(jac[k * n + k]);
            jac[k * n + k] = inv;  /* kept for the back substitution */
            for (int64_t i = k + 1; i < n; i++) {
                const cplx f = mul(jac[i * n + k], inv);
                for (int64_t c = k + 1; c < n; c++) jac[i * n + c] -= mul(f, jac[k * n + c]);
                for (int64_t c = 0; c < 3; c++) rhs[i * 3 + c] -= mul(f, rhs[k * 3 + c]);
            }
        }
        cplx *step = step_all + e * n, *slope = slope_all + e * n;
        if (bad) {
            singular++;
            for (int64_t i = 0; i < n; i++) step[i] = slope[i] = NAN;
            continue;
        }
        for (int64_t i = n - 1; i >= 0; i--)
            for (int64_t c = 0; c < 3; c++) {
                cplx s = rhs[i * 3 + c];
                for (int64_t k = i + 1; k < n; k++) s -= mul(jac[i * n + k], rhs[k * 3 + c]);
                rhs[i * 3 + c] = mul(s, jac[i * n + i]);
            }
        /* the p-k condition: Im of the border's unknown carries the change of w */
        const double lift = 1.0 + cimag(rhs[r * 3 + 1]);
        const double s0 = cimag(rhs[r * 3]) / lift, s2 = cimag(rhs[r * 3 + 2]) / lift;
        for (int64_t i = 0; i < n; i++) {
            step[i] = rhs[i * 3] - s0 * rhs[i * 3 + 1];
            slope[i] = rhs[i * 3 + 2] - s2 * rhs[i * 3 + 1];
        }
    }
    free(jac);
    return singular;
}

/* bordered_step(m, r, J, terms, pick, model, w2, g_s, coef, p, w, floor, x, x0h, step,
 * slope): the arrays C-contiguous (float64, int64, complex128 as in bordered_step); their
 * sizes are checked, as a wrong one would read or write outside them. */
static PyObject *py_bordered_step(PyObject *self, PyObject *args) {
    (void)self;
    Py_ssize_t m, r, nj;
    Py_buffer b[13];
    if (!PyArg_ParseTuple(args, "nnny*y*y*y*y*y*y*y*y*y*y*w*w*", &m, &r, &nj, &b[0], &b[1],
                          &b[2], &b[3], &b[4], &b[5], &b[6], &b[7], &b[8], &b[9], &b[10],
                          &b[11], &b[12]))
        return NULL;
    const Py_ssize_t n = r + 1, d = sizeof(double), z = sizeof(cplx), i8 = sizeof(int64_t);
    /* the bytes each needs; terms, w2 and g_s: a whole number of models' */
    const Py_ssize_t need[13] = {nj * r * r * d, m * i8, m * i8, r * d, d, m * 4 * nj * z,
                                 m * z, m * d, m * d, m * r * z, m * r * z, m * n * z,
                                 m * n * z};
    const int per_model[13] = {1, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0};
    PyObject *out = NULL;
    for (int i = 0; i < 13; i++)
        if (per_model[i] ? b[i].len % need[i] != 0 || (m > 0 && b[i].len == 0)
                         : b[i].len != need[i]) {
            PyErr_Format(PyExc_ValueError, "bordered_step: argument %d has %zd bytes, "
                         "not %zd%s", i + 4, b[i].len, need[i], per_model[i] ? " each" : "");
            goto done;
        }
    int64_t singular;
    Py_BEGIN_ALLOW_THREADS
    singular = bordered_step(m, r, nj, b[0].buf, b[1].buf, b[2].buf, b[3].buf, b[4].buf,
                             b[5].buf, b[6].buf, b[7].buf, b[8].buf, b[9].buf, b[10].buf,
                             b[11].buf, b[12].buf);
    Py_END_ALLOW_THREADS
    if (singular < 0)
        PyErr_NoMemory();
    else
        out = PyLong_FromLongLong(singular);
done:
    for (int i = 0; i < 13; i++) PyBuffer_Release(&b[i]);
    return out;
}

static PyMethodDef methods[] = {
    {"bordered_step", py_bordered_step, METH_VARARGS,
     "One p-k Newton iteration of many roots (wingstore.flutter_solver._bordered_step)."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_bordered",
                                    "The compiled p-k Newton iteration (_bordered.c).", -1,
                                    methods, NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__bordered(void) { return PyModule_Create(&module); }
