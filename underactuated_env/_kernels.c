/*
 * Compiled kernels of the reduced model (optional; underactuated_env.dynamics falls back to numpy).
 *
 * Every function here performs the same floating-point operations in the same order as the
 * numpy / Python code in dynamics.py, env.py and vector.py, so results are identical bit for bit
 * (tests/test_kernels.py checks it). That is why this file must be compiled with
 * -ffp-contract=off (no fused multiply-add) and never with -ffast-math, and why it calls libm's
 * sin and cos, the functions numpy and Python's math module call.
 *
 * state (n, 4): q1, q2, dq1, dq2 [rad, rad, rad/s, rad/s], C-contiguous float64.
 *
 * Large batches are split across threads (pthreads, the GIL released); each state's update depends
 * on that state only, so the result does not depend on the number of threads.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <string.h>

#define PHASE_STEP 0.125
#define MAX_THREADS 64
#define PARALLEL_MIN 8192 /* states per call below which one thread does all */

static int num_threads = 1;

/* ------------------------------------------------------------------ the model */

/* sin and cos of one angle, the same in every lane and every implementation (dynamics._sincos):
 * Cody-Waite reduction by pi/2 (three parts of 30, 30 and 53 bits: k P1 and k P2 are exact for
 * |k| < 2^23) and Taylor polynomials on [-pi/4, pi/4] (truncation < 1e-19). Within 2 ulp of libm.
 * For |x| > SINCOS_MAX_ARG (and NaN) the callers use libm instead. */
#define SINCOS_MAX_ARG 1.0e5
#define TWO_OVER_PI 0x1.45f306dc9c883p-1
#define PIO2_1 0x1.921fb548p+0
#define PIO2_2 (-0x1.de973dc8p-31)
#define PIO2_3 (-0x1.9d9cceba3f91fp-62)
#define ROUND_MAGIC 0x1.8p52

/* sin r and cos r - 1 by their Taylor polynomials to r^17 and r^18 (dynamics._sin_taylor,
 * _cos_taylor_m1; r2 = r * r): truncation below 1e-19 for |r| <= pi/4. */
static inline double sin_taylor(double r, double r2)
{
    return r + (r * r2) *
                   (-1.0 / 6.0 +
                    r2 * (1.0 / 120.0 +
                          r2 * (-1.0 / 5040.0 +
                                r2 * (1.0 / 362880.0 +
                                      r2 * (-1.0 / 39916800.0 +
                                            r2 * (1.0 / 6227020800.0 +
                                                  r2 * (-1.0 / 1307674368000.0 + r2 * (1.0 / 355687428096000.0))))))));
}

static inline double cos_taylor_m1(double r2)
{
    return r2 * (-0.5 +
                 r2 * (1.0 / 24.0 +
                       r2 * (-1.0 / 720.0 +
                             r2 * (1.0 / 40320.0 +
                                   r2 * (-1.0 / 3628800.0 +
                                         r2 * (1.0 / 479001600.0 +
                                               r2 * (-1.0 / 87178291200.0 +
                                                     r2 * (1.0 / 20922789888000.0 +
                                                           r2 * (-1.0 / 6402373705728000.0)))))))));
}

static inline void sincos_reduced(double x, double *sn, double *cs)
{
    /* round to nearest (ties to even) by the 1.5 * 2^52 trick: exact for |x| < 2^50, and vectorizable */
    const double k = (x * TWO_OVER_PI + ROUND_MAGIC) - ROUND_MAGIC;
    const double r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
    const double r2 = r * r;
    const double sp = sin_taylor(r, r2);
    const double cp = 1.0 + cos_taylor_m1(r2);
    const double k4 = k * 0.25, t = (k4 + ROUND_MAGIC) - ROUND_MAGIC;
    const double q = k - 4.0 * (t > k4 ? t - 1.0 : t); /* k mod 4 (floor), exactly: 0, 1, 2 or 3 */
    *sn = q == 0.0 ? sp : (q == 1.0 ? cp : (q == 2.0 ? -sp : -cp));
    *cs = q == 0.0 ? cp : (q == 1.0 ? -sp : (q == 2.0 ? -cp : sp));
}

/* sin x, cos x: the reduction above where |x| <= SINCOS_MAX_ARG, libm beyond. */
static inline void sincos_any(double x, double *sn, double *cs)
{
    if (fabs(x) <= SINCOS_MAX_ARG) {
        sincos_reduced(x, sn, cs);
    } else {
        *sn = sin(x);
        *cs = cos(x);
    }
}

/* Largest stage offset |d| [rad] for which sin and cos at q2 + d come from the rotation below. */
#define ROT_MAX 0.75
#define BLOCK 16 /* states integrated side by side (SIMD lanes) */

/* sin(Q + d), cos(Q + d) from S = sin Q, C = cos Q and Taylor polynomials of sin d, cos d - 1
 * (dynamics._rotate; truncation < 1e-19 for |d| <= ROT_MAX). */
static inline void rotate(double S, double C, double d, double *sn, double *cs)
{
    const double d2 = d * d;
    const double sp = sin_taylor(d, d2), cm = cos_taylor_m1(d2);
    *sn = S + (S * cm + C * sp);
    *cs = C + (C * cm - S * sp);
}

/* The rotation where |d| <= ROT_MAX, libm beyond (the rule every implementation follows). */
static inline void trig_at(double Q, double S, double C, double d, double *sn, double *cs)
{
    if (fabs(d) <= ROT_MAX) {
        rotate(S, C, d, sn, cs);
    } else {
        sincos_any(Q + d, sn, cs);
    }
}

#define ACCEL(sn, cs, w, u, K) (-(K) * (sn) * (w) * (w) - (1.0 + (K) * (cs)) * (u))

/* One Richardson-extrapolated RKN4 substep (dynamics._substep), operation for operation. TRIG is
 * trig_at (exact rule) or rotate plus a note of |d| > ROT_MAX in *big (the SIMD lanes). */
#define SUBSTEP_BODY(TRIG)                                                                                      \
    double sn, cs, d, y;                                                                                        \
    double k1 = ACCEL(S, C, w, u, K);                                                                           \
    d = 0.5 * h * V + (h * h / 8.0) * k1;                                                                       \
    y = w + 0.5 * h * u;                                                                                        \
    TRIG(d);                                                                                                    \
    double k2 = ACCEL(sn, cs, y, u, K);                                                                         \
    d = h * V + (h * h / 2.0) * k2;                                                                             \
    y = w + h * u;                                                                                              \
    TRIG(d);                                                                                                    \
    double k3 = ACCEL(sn, cs, y, u, K);                                                                         \
    const double coarse_q2 = Q + (h * V + (h * h / 6.0) * (k1 + 2.0 * k2));                                     \
    const double coarse_dq2 = V + (h / 6.0) * (k1 + 4.0 * k2 + k3);                                             \
    const double g = 0.5 * h;                                                                                   \
    d = 0.5 * g * V + (g * g / 8.0) * k1;                                                                       \
    y = w + 0.5 * g * u;                                                                                        \
    TRIG(d);                                                                                                    \
    k2 = ACCEL(sn, cs, y, u, K);                                                                                \
    d = g * V + (g * g / 2.0) * k2;                                                                             \
    y = w + g * u;                                                                                              \
    TRIG(d);                                                                                                    \
    k3 = ACCEL(sn, cs, y, u, K);                                                                                \
    const double da = g * V + (g * g / 6.0) * (k1 + 2.0 * k2);                                                  \
    const double a_dq2 = V + (g / 6.0) * (k1 + 4.0 * k2 + k3);                                                  \
    const double w2 = w + 0.5 * h * u;                                                                          \
    TRIG(da);                                                                                                   \
    k1 = ACCEL(sn, cs, w2, u, K);                                                                               \
    d = da + 0.5 * g * a_dq2 + (g * g / 8.0) * k1;                                                              \
    y = w2 + 0.5 * g * u;                                                                                       \
    TRIG(d);                                                                                                    \
    k2 = ACCEL(sn, cs, y, u, K);                                                                                \
    d = da + g * a_dq2 + (g * g / 2.0) * k2;                                                                    \
    y = w2 + g * u;                                                                                             \
    TRIG(d);                                                                                                    \
    k3 = ACCEL(sn, cs, y, u, K);                                                                                \
    const double b_q2 = Q + (da + (g * a_dq2 + (g * g / 6.0) * (k1 + 2.0 * k2)));                               \
    const double b_dq2 = a_dq2 + (g / 6.0) * (k1 + 4.0 * k2 + k3);                                              \
    const double new_q2 = b_q2 + (b_q2 - coarse_q2) / 15.0;                                                     \
    const double new_dq2 = b_dq2 + (b_dq2 - coarse_dq2) / 15.0;

#define TRIG_EXACT(dd) trig_at(Q, S, C, (dd), &sn, &cs)
#define TRIG_LANE(dd) (rotate(S, C, (dd), &sn, &cs), big = fabs(dd) > big ? fabs(dd) : big)

static inline void substep(double *q2p, double *dq2p, double w, double u, double K, double h)
{
    const double Q = *q2p, V = *dq2p;
    double S, C;
    sincos_any(Q, &S, &C);
    SUBSTEP_BODY(TRIG_EXACT)
    *q2p = new_q2;
    *dq2p = new_dq2;
}

/* dynamics.substeps_for / _substeps_scalar with the default phase step. */
static inline int64_t substeps(double dq1, double dq2, double u, double K, double dt, double phase_step)
{
    double speed = fabs(dq1) + fabs(u) * dt;
    if (fabs(dq2) > speed)
        speed = fabs(dq2);
    const double omega = (K > 1.0 ? K : 1.0) * speed + 2.0 * sqrt(K * fabs(u));
    const double n = ceil(dt * omega / phase_step);
    return (n > 1.0 && n < 9.0e18) ? (int64_t)n : 1; /* a non-finite state gets one (non-finite) substep */
}

/* dynamics.step for one state (frictionless), n substeps (n <= 0: chosen from the state). */
static inline void step_one(const double *s, double u, double K, double dt, int64_t n, double *out)
{
    const double q1 = s[0], dq1 = s[2];
    double q2 = s[1], dq2 = s[3];
    if (n <= 0)
        n = substeps(dq1, dq2, u, K, dt, PHASE_STEP);
    const double h = dt / (double)n;
    for (int64_t i = 0; i < n; i++) {
        const double w = i == 0 ? dq1 : dq1 + ((double)i * h) * u;
        substep(&q2, &dq2, w, u, K, h);
    }
    out[0] = q1 + dq1 * dt + 0.5 * u * dt * dt;
    out[1] = q2;
    out[2] = dq1 + u * dt;
    out[3] = dq2;
}

/* step_one for states lo..hi-1, BLOCK at a time in SIMD lanes: the same operations as step_one
 * wherever every stage offset is within ROT_MAX; the rare others are redone by step_one. A block
 * runs as many substeps as its slowest lane needs, so the states of each SORT_CHUNK are first
 * grouped by their number of substeps. K, n: per state (n NULL: chosen from the state). */
#define SORT_CHUNK 512
#define BUCKETS 8

__attribute__((target_clones("avx512f", "avx2", "default"))) static void
step_range(const double *s, const double *uu, const double *KK, const int64_t *nn, double dt, double phase_step,
           double *out, Py_ssize_t lo, Py_ssize_t hi)
{
    int64_t n_c[SORT_CHUNK];
    int order[SORT_CHUNK];
    for (Py_ssize_t c0 = lo; c0 < hi; c0 += SORT_CHUNK) {
        const int mc = hi - c0 < SORT_CHUNK ? (int)(hi - c0) : SORT_CHUNK;
        int start[BUCKETS + 1] = {0};
        for (int k = 0; k < mc; k++) {
            const Py_ssize_t i = c0 + k;
            n_c[k] = nn ? nn[i] : substeps(s[4 * i + 2], s[4 * i + 3], uu[i], KK[i], dt, phase_step);
            start[n_c[k] < BUCKETS ? n_c[k] : BUCKETS]++;
        }
        for (int bk = 0, total = 0; bk <= BUCKETS; bk++) { /* counting sort by substeps */
            const int cnt = start[bk];
            start[bk] = total;
            total += cnt;
        }
        for (int k = 0; k < mc; k++)
            order[start[n_c[k] < BUCKETS ? n_c[k] : BUCKETS]++] = k;
        for (int p0 = 0; p0 < mc; p0 += BLOCK) {
            const int m = mc - p0 < BLOCK ? mc - p0 : BLOCK;
            double q2[BLOCK], dq2[BLOCK], w0[BLOCK], wb[BLOCK], ub[BLOCK], Kb[BLOCK], hb[BLOCK], Sb[BLOCK],
                Cb[BLOCK];
            int64_t nb[BLOCK];
            double bigb[BLOCK]; /* largest stage offset |d| of each lane */
            int64_t most = 1;
            for (int b = 0; b < BLOCK; b++) {
                const int k = order[p0 + (b < m ? b : 0)]; /* spare lanes repeat the block's first state */
                const Py_ssize_t i = c0 + k;
                q2[b] = s[4 * i + 1];
                dq2[b] = s[4 * i + 3];
                w0[b] = s[4 * i + 2];
                ub[b] = uu[i];
                Kb[b] = KK[i];
                nb[b] = n_c[k];
                hb[b] = dt / (double)nb[b];
                bigb[b] = 0.0;
                if (nb[b] > most)
                    most = nb[b];
            }
            for (int64_t j = 0; j < most; j++) {
                double Qb[BLOCK];
                for (int b = 0; b < BLOCK; b++) { /* a lane beyond SINCOS_MAX_ARG is redone by step_one */
                    const int near = fabs(q2[b]) <= SINCOS_MAX_ARG;
                    Qb[b] = near ? q2[b] : 0.0;
                    bigb[b] = near ? bigb[b] : 2.0 * ROT_MAX;
                }
#pragma omp simd
                for (int b = 0; b < BLOCK; b++)
                    sincos_reduced(Qb[b], &Sb[b], &Cb[b]);
                if (j == 0)
                    memcpy(wb, w0, sizeof wb);
                else
                    for (int b = 0; b < BLOCK; b++)
                        wb[b] = w0[b] + ((double)j * hb[b]) * ub[b];
#pragma omp simd
                for (int b = 0; b < BLOCK; b++) { /* the SIMD loop: no branches, no calls */
                    const double h = hb[b], u = ub[b], K = Kb[b], Q = q2[b], V = dq2[b], S = Sb[b], C = Cb[b];
                    const double w = wb[b];
                    double big = 0.0;
                    SUBSTEP_BODY(TRIG_LANE)
                    const int active = j < nb[b];
                    q2[b] = active ? new_q2 : Q;
                    dq2[b] = active ? new_dq2 : V;
                    const double seen = big > bigb[b] ? big : bigb[b];
                    bigb[b] = active ? seen : bigb[b];
                }
            }
            for (int b = 0; b < m; b++) {
                const Py_ssize_t i = c0 + order[p0 + b];
                if (!(bigb[b] <= ROT_MAX)) { /* (NaN too) */
                    step_one(s + 4 * i, ub[b], Kb[b], dt, nb[b], out + 4 * i);
                    continue;
                }
                const double q1 = s[4 * i], dq1 = s[4 * i + 2], u = ub[b];
                out[4 * i] = q1 + dq1 * dt + 0.5 * u * dt * dt;
                out[4 * i + 1] = q2[b];
                out[4 * i + 2] = dq1 + u * dt;
                out[4 * i + 3] = dq2[b];
            }
        }
    }
}

/* dynamics.wrap_angle: numpy's mod (floor remainder) of a + pi by 2 pi, minus pi. fmod is exact, and
 * for |a + pi| < 4 pi so is the one subtraction or addition of 2 pi it amounts to (Sterbenz), which
 * is what is done there instead of the slow fmod call. */
static inline double wrap(double a)
{
    if (a >= -M_PI && a < M_PI)
        return a;
    const double b = 2.0 * M_PI, x = a + M_PI;
    double m;
    if (x >= 0.0 && x < 2.0 * b)
        m = x >= b ? x - b : x;
    else if (x < 0.0 && x > -2.0 * b)
        m = x <= -b ? x + b : x;
    else
        m = fmod(x, b);
    if (m != 0.0) {
        if (m < 0.0)
            m += b;
    } else {
        m = 0.0; /* copysign(0, b) */
    }
    return m - M_PI;
}

/* ------------------------------------------------------------------ threads */

typedef void (*range_fn)(void *ctx, Py_ssize_t lo, Py_ssize_t hi);

typedef struct {
    range_fn fn;
    void *ctx;
    Py_ssize_t lo, hi;
} chunk_t;

static void *run_chunk(void *arg)
{
    chunk_t *c = (chunk_t *)arg;
    c->fn(c->ctx, c->lo, c->hi);
    return NULL;
}

/* Run fn over [0, n) in num_threads contiguous chunks (called with the GIL released). */
static void parallel_for(range_fn fn, void *ctx, Py_ssize_t n)
{
    int t = num_threads;
    if (n < PARALLEL_MIN || t <= 1) {
        fn(ctx, 0, n);
        return;
    }
    if (t > MAX_THREADS)
        t = MAX_THREADS;
    chunk_t chunks[MAX_THREADS];
    pthread_t threads[MAX_THREADS];
    int started[MAX_THREADS];
    for (int k = 0; k < t; k++) {
        chunks[k].fn = fn;
        chunks[k].ctx = ctx;
        chunks[k].lo = n * k / t;
        chunks[k].hi = n * (k + 1) / t;
    }
    for (int k = 1; k < t; k++)
        started[k] = pthread_create(&threads[k], NULL, run_chunk, &chunks[k]) == 0;
    run_chunk(&chunks[0]);
    for (int k = 1; k < t; k++) {
        if (started[k])
            pthread_join(threads[k], NULL);
        else
            run_chunk(&chunks[k]); /* could not start a thread: do its share here */
    }
}

/* ------------------------------------------------------------------ buffers */

/* Get a C-contiguous buffer of `count` items of the struct format `fmt` (and itemsize `size`). */
static int get_buffer(PyObject *obj, Py_buffer *view, const char *name, const char *fmt, Py_ssize_t size,
                      Py_ssize_t count, int writable)
{
    int flags = PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0);
    if (PyObject_GetBuffer(obj, view, flags) < 0)
        return -1;
    const char *f = view->format ? view->format : "B";
    if (*f == '<' || *f == '=' || *f == '@')
        f++;
    int fmt_ok = strcmp(f, fmt) == 0 || (size == 8 && fmt[0] == 'q' && (strcmp(f, "l") == 0));
    if (!fmt_ok || view->itemsize != size || view->len != count * size) {
        PyErr_Format(PyExc_ValueError, "%s: expected %zd C-contiguous items of format '%s', got %zd bytes of '%s'",
                     name, count, fmt, view->len, f);
        PyBuffer_Release(view);
        return -1;
    }
    return 0;
}

/* How many `size`-byte items a C-contiguous buffer holds (to size the checks of get_buffer); -1 on error. */
static Py_ssize_t buffer_items(PyObject *obj, Py_ssize_t size)
{
    Py_buffer view;
    if (PyObject_GetBuffer(obj, &view, PyBUF_C_CONTIGUOUS) < 0)
        return -1;
    const Py_ssize_t n = view.len / size;
    PyBuffer_Release(&view);
    return n;
}

/* ------------------------------------------------------------------ step_scalar */

static PyObject *py_step_scalar(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 7) {
        PyErr_SetString(PyExc_TypeError, "step_scalar(q1, q2, dq1, dq2, u, K, dt) takes 7 floats");
        return NULL;
    }
    double v[7];
    for (int k = 0; k < 7; k++) {
        v[k] = PyFloat_AsDouble(args[k]);
        if (v[k] == -1.0 && PyErr_Occurred())
            return NULL;
    }
    double out[4];
    step_one(v, v[4], v[5], v[6], 0, out);
    return Py_BuildValue("(dddd)", out[0], out[1], out[2], out[3]);
}

/* ------------------------------------------------------------------ step_batch */

typedef struct {
    const double *s, *u, *K;
    const int64_t *n;
    double dt, phase_step;
    double *out;
} batch_ctx;

static void batch_range(void *p, Py_ssize_t lo, Py_ssize_t hi)
{
    batch_ctx *c = (batch_ctx *)p;
    step_range(c->s, c->u, c->K, c->n, c->dt, c->phase_step, c->out, lo, hi);
}

static PyObject *py_step_batch(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *o_s, *o_u, *o_K, *o_n, *o_out;
    double dt, phase_step = PHASE_STEP;
    if (!PyArg_ParseTuple(args, "OOOOdO|d", &o_s, &o_u, &o_K, &o_n, &dt, &o_out, &phase_step))
        return NULL;
    if (!(phase_step > 0.0)) {
        PyErr_SetString(PyExc_ValueError, "phase_step must be > 0");
        return NULL;
    }
    Py_buffer bu, bs, bK, bn, bo;
    Py_ssize_t m = buffer_items(o_u, 8);
    if (m < 0)
        return NULL;
    if (get_buffer(o_u, &bu, "u", "d", 8, m, 0) < 0)
        return NULL;
    if (get_buffer(o_s, &bs, "state", "d", 8, 4 * m, 0) < 0)
        goto fail_u;
    if (get_buffer(o_K, &bK, "K", "d", 8, m, 0) < 0)
        goto fail_s;
    int has_n = o_n != Py_None;
    if (has_n && get_buffer(o_n, &bn, "substeps", "q", 8, m, 0) < 0)
        goto fail_K;
    if (get_buffer(o_out, &bo, "out", "d", 8, 4 * m, 1) < 0)
        goto fail_n;
    batch_ctx c = {bs.buf, bu.buf, bK.buf, has_n ? bn.buf : NULL, dt, phase_step, bo.buf};
    Py_BEGIN_ALLOW_THREADS parallel_for(batch_range, &c, m);
    Py_END_ALLOW_THREADS PyBuffer_Release(&bo);
    if (has_n)
        PyBuffer_Release(&bn);
    PyBuffer_Release(&bK);
    PyBuffer_Release(&bs);
    PyBuffer_Release(&bu);
    Py_RETURN_NONE;
fail_n:
    if (has_n)
        PyBuffer_Release(&bn);
fail_K:
    PyBuffer_Release(&bK);
fail_s:
    PyBuffer_Release(&bs);
fail_u:
    PyBuffer_Release(&bu);
    return NULL;
}

/* ------------------------------------------------------------------ step_runs */

/* dynamics.step_runs: state (m, 4) through R constant-input runs, values (m, R) [rad/s^2] held for
 * durations (R,) [s], substeps by the rule with phase_step; K per state. */
static PyObject *py_step_runs(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *o_s, *o_v, *o_d, *o_K, *o_out;
    double phase_step;
    if (!PyArg_ParseTuple(args, "OOOOdO", &o_s, &o_v, &o_d, &o_K, &phase_step, &o_out))
        return NULL;
    if (!(phase_step > 0.0)) {
        PyErr_SetString(PyExc_ValueError, "phase_step must be > 0");
        return NULL;
    }
    Py_buffer bK, bd, bs, bv, bo;
    Py_ssize_t m, R;
    if ((m = buffer_items(o_K, 8)) < 0 || (R = buffer_items(o_d, 8)) < 0)
        return NULL;
    if (get_buffer(o_K, &bK, "K", "d", 8, m, 0) < 0)
        return NULL;
    if (get_buffer(o_d, &bd, "durations", "d", 8, R, 0) < 0)
        goto fail_K;
    if (get_buffer(o_s, &bs, "state", "d", 8, 4 * m, 0) < 0)
        goto fail_d;
    if (get_buffer(o_v, &bv, "values", "d", 8, m * R, 0) < 0)
        goto fail_s;
    if (get_buffer(o_out, &bo, "out", "d", 8, 4 * m, 1) < 0)
        goto fail_v;
    double *work = PyMem_RawMalloc(sizeof(double) * (size_t)(5 * m + 1));
    if (!work) {
        PyErr_NoMemory();
        goto fail_o;
    }
    {
        const double *K = bK.buf, *dur = bd.buf, *vals = bv.buf;
        double *cur = bo.buf, *next = work, *u = work + 4 * m;
        memcpy(cur, bs.buf, sizeof(double) * (size_t)(4 * m));
        Py_BEGIN_ALLOW_THREADS for (Py_ssize_t r = 0; r < R; r++)
        {
            for (Py_ssize_t i = 0; i < m; i++)
                u[i] = vals[i * R + r];
            step_range(cur, u, K, NULL, dur[r], phase_step, next, 0, m);
            memcpy(cur, next, sizeof(double) * (size_t)(4 * m));
        }
        Py_END_ALLOW_THREADS
    }
    PyMem_RawFree(work);
    PyBuffer_Release(&bo);
    PyBuffer_Release(&bv);
    PyBuffer_Release(&bs);
    PyBuffer_Release(&bd);
    PyBuffer_Release(&bK);
    Py_RETURN_NONE;
fail_o:
    PyBuffer_Release(&bo);
fail_v:
    PyBuffer_Release(&bv);
fail_s:
    PyBuffer_Release(&bs);
fail_d:
    PyBuffer_Release(&bd);
fail_K:
    PyBuffer_Release(&bK);
    return NULL;
}

/* ------------------------------------------------------------------ cycle_search */

/* The reference planner's candidate search (controllers/three_phase.py, ThreePhaseController's
 * _best_cycle with the costs of _CycleCost): simulate every candidate cycle from (0, q2, 0, v),
 * score the end states, take the best, and refine an eight-segment amplitude on two zooming grids
 * of 17. The same operations in the same order as the numpy code there, so the same choice. */

typedef struct {
    int kind; /* 0: reach a velocity; 1: a contraction cycle */
    double v, c[5];
} cycle_cost;

/* _CycleCost.values for one end state. kind 0: c = (v_target, allow_reversal, has_goal, q2_goal, -d);
 * kind 1: c = (q2_goal, -d, speed, ratio, unused). */
static double cost_of(const cycle_cost *k, const double *end)
{
    const double q2e = end[1], ve = end[3];
    if (k->kind == 0) {
        double c = fabs(ve - k->c[0]);
        if (k->c[1] == 0.0 && !(ve * k->v > 0.0))
            c = INFINITY;
        if (k->c[2] != 0.0 && !(k->c[4] * wrap(q2e - k->c[3]) > 0.0))
            c = INFINITY;
        return c;
    }
    const double p_end = k->c[1] * wrap(q2e - k->c[0]);
    const int ok = p_end > 0.0 && ve * k->v > 0.0 && fabs(ve) <= k->c[2];
    const double along = k->c[3] * fabs(ve);
    const double worse = p_end >= along ? p_end : along, fast = along - p_end > 0.0 ? along - p_end : 0.0;
    const double value = worse + 0.5 * fabs(p_end - along) + 1.5 * fast;
    return ok ? value : INFINITY;
}

/* numpy's argmin: the first smallest entry, or the first NaN if there is one. */
static Py_ssize_t argmin_np(const double *x, Py_ssize_t n)
{
    Py_ssize_t best = 0;
    if (isnan(x[0]))
        return 0;
    for (Py_ssize_t i = 1; i < n; i++) {
        if (isnan(x[i]))
            return i;
        if (x[i] < x[best])
            best = i;
    }
    return best;
}

/* Costs (m,) of m cycles given as runs (values (m, R), durations (R,)) from (0, q2, 0, v).
 * work: 10 m doubles. */
static void score_cycles(double q2, double v, double K, double phase_step, const double *vals, const double *dur,
                         Py_ssize_t m, Py_ssize_t R, const cycle_cost *k, double *work, double *costs)
{
    double *cur = work, *next = work + 4 * m, *u = work + 8 * m, *KK = work + 9 * m;
    for (Py_ssize_t i = 0; i < m; i++) {
        cur[4 * i] = 0.0;
        cur[4 * i + 1] = q2;
        cur[4 * i + 2] = 0.0;
        cur[4 * i + 3] = v;
        KK[i] = K;
    }
    for (Py_ssize_t r = 0; r < R; r++) {
        for (Py_ssize_t i = 0; i < m; i++)
            u[i] = vals[i * R + r];
        step_range(cur, u, KK, NULL, dur[r], phase_step, next, 0, m);
        double *t = cur;
        cur = next;
        next = t;
    }
    for (Py_ssize_t i = 0; i < m; i++)
        costs[i] = cost_of(k, cur + 4 * i);
}

#define GRID 17

/* cycle_search(q2, v, K, phase_step, a_max, values (M,R), durations (R,), amps (M,2), refine (3,R8),
 *              kind, c0, c1, c2, c3, c4) -> (a8, a4, value, refined)
 * refine rows: the eight-segment sign at each run start of an eight-segment cycle, 0 * the
 * four-segment sign there (the a4 = 0 term of _segment_runs), and the runs' durations [s]. */
static PyObject *py_cycle_search(PyObject *self, PyObject *args)
{
    (void)self;
    double q2, v, K, phase_step, a_max;
    PyObject *o_vals, *o_dur, *o_amps, *o_ref;
    cycle_cost k;
    if (!PyArg_ParseTuple(args, "dddddOOOOiddddd", &q2, &v, &K, &phase_step, &a_max, &o_vals, &o_dur, &o_amps,
                          &o_ref, &k.kind, &k.c[0], &k.c[1], &k.c[2], &k.c[3], &k.c[4]))
        return NULL;
    k.v = v;
    if (!(phase_step > 0.0) || (k.kind != 0 && k.kind != 1)) {
        PyErr_SetString(PyExc_ValueError, "cycle_search: phase_step must be > 0 and kind 0 or 1");
        return NULL;
    }
    Py_buffer bv, bd, ba, br;
    Py_ssize_t M, R, R8;
    if ((M = buffer_items(o_amps, 16)) < 0 || (R = buffer_items(o_dur, 8)) < 0 ||
        (R8 = buffer_items(o_ref, 24)) < 0)
        return NULL;
    if (M < 1 || R < 1 || R8 < 1) {
        PyErr_SetString(PyExc_ValueError, "cycle_search: need at least one candidate, run and refining run");
        return NULL;
    }
    if (get_buffer(o_amps, &ba, "amps", "d", 8, 2 * M, 0) < 0)
        return NULL;
    if (get_buffer(o_dur, &bd, "durations", "d", 8, R, 0) < 0)
        goto fail_a;
    if (get_buffer(o_vals, &bv, "values", "d", 8, M * R, 0) < 0)
        goto fail_d;
    if (get_buffer(o_ref, &br, "refine", "d", 8, 3 * R8, 0) < 0)
        goto fail_v;
    const Py_ssize_t big = M > GRID ? M : GRID;
    double *work = PyMem_RawMalloc(sizeof(double) * (size_t)(11 * big + GRID * R8));
    if (!work) {
        PyErr_NoMemory();
        goto fail_r;
    }
    double a, b, value;
    int refined = 0;
    Py_BEGIN_ALLOW_THREADS
    {
        const double *amps = ba.buf, *ref = br.buf;
        double *costs = work + 10 * big, *gvals = work + 11 * big;
        score_cycles(q2, v, K, phase_step, bv.buf, bd.buf, M, R, &k, work, costs);
        const Py_ssize_t best = argmin_np(costs, M);
        a = amps[2 * best];
        b = amps[2 * best + 1];
        value = costs[best];
        if (b == 0.0 && a != 0.0 && isfinite(value)) {
            refined = 1;
            const double sign = copysign(1.0, a);
            double lo = fabs(a) / 1.21, hi = fabs(a) * 1.21;
            hi = a_max < hi ? a_max : hi; /* Python's min(hi, a_max) */
            for (int it = 0; it < 2; it++) {
                double grid[GRID];
                const double delta = hi - lo, step = delta / (GRID - 1);
                for (int i = 0; i < GRID; i++) /* np.linspace(lo, hi, 17) */
                    grid[i] = (step == 0.0 ? ((double)i / (GRID - 1)) * delta : (double)i * step) + lo;
                grid[GRID - 1] = hi;
                for (int i = 0; i < GRID; i++)
                    for (Py_ssize_t r = 0; r < R8; r++)
                        gvals[i * R8 + r] = (sign * grid[i]) * ref[r] + ref[R8 + r];
                score_cycles(q2, v, K, phase_step, gvals, ref + 2 * R8, GRID, R8, &k, work, costs);
                const Py_ssize_t j = argmin_np(costs, GRID);
                if (costs[j] <= value) {
                    a = sign * grid[j];
                    value = costs[j];
                }
                const double gstep = grid[1] - grid[0], down = grid[j] - gstep, up = grid[j] + gstep;
                lo = down > 0.0 ? down : 0.0;     /* max(0.0, grid[k] - step) */
                hi = up < a_max ? up : a_max;     /* min(a_max, grid[k] + step) */
            }
        }
    }
    Py_END_ALLOW_THREADS
    PyMem_RawFree(work);
    PyBuffer_Release(&br);
    PyBuffer_Release(&bv);
    PyBuffer_Release(&bd);
    PyBuffer_Release(&ba);
    return Py_BuildValue("dddi", a, b, value, refined);
fail_r:
    PyBuffer_Release(&br);
fail_v:
    PyBuffer_Release(&bv);
fail_d:
    PyBuffer_Release(&bd);
fail_a:
    PyBuffer_Release(&ba);
    return NULL;
}

/* ------------------------------------------------------------------ vector_step */

typedef struct {
    double *state;        /* (n, 4) in/out */
    const double *goal;   /* (n, 2) */
    const double *action; /* (n,) already checked finite */
    const uint8_t *frozen;  /* (n,) bool: envs about to be reset do not move */
    float *obs;           /* (n, 10): columns 0-5 written */
    double *reward, *errors;
    uint8_t *terminated, *success, *limit;
    double K, dt, u_max, max_velocity, angle_tol, velocity_tol;
    double angle_w, velocity_w, action_w, penalty, bonus;
    float obs_lo4, obs_hi4, obs_lo5, obs_hi5;
    int terminate_on_success;
} vec_ctx;

/* wrap for -5 pi < a < 3 pi, where it needs no fmod, without branches (wrap_ok tells). */
static inline double wrap_fast(double a)
{
    const double b = 2.0 * M_PI, x = a + M_PI;
    double m = x >= 0.0 ? (x >= b ? x - b : x) : (x <= -b ? x + b : x);
    m = m < 0.0 ? m + b : m;
    m = m == 0.0 ? 0.0 : m;
    return ((a >= -M_PI) & (a < M_PI)) ? a : m - M_PI;
}

static inline int wrap_ok(double a)
{
    const double x = a + M_PI;
    return (x < 4.0 * M_PI) & (x > -4.0 * M_PI);
}

/* Everything of vector.py's step for env i after the dynamics (next state nx, clipped action a).
 * finish_fast: branch-free with wrap_fast (so a loop of it runs in SIMD lanes); where an angle needs
 * the exact wrap it leaves the state as it was and returns 1, and finish_exact, with wrap, redoes
 * that env (rewriting every output). */
#define FINISH_ENV(NAME, WRAP, FAST)                                                                          \
    static inline int NAME(vec_ctx *c, Py_ssize_t i, const double *nx, double a)                              \
    {                                                                                                          \
        double *s = c->state + 4 * i;                                                                          \
        const double amax = 1.7976931348623157e308;                                                            \
        const int finite =                                                                                     \
            (fabs(nx[0]) <= amax) & (fabs(nx[1]) <= amax) & (fabs(nx[2]) <= amax) & (fabs(nx[3]) <= amax);    \
        const int lim = (!finite) | (fabs(nx[2]) > c->max_velocity) | (fabs(nx[3]) > c->max_velocity);        \
        const int move = finite & !c->frozen[i];                                                               \
        const double w0 = WRAP(nx[0]), w1 = WRAP(nx[1]);                                                       \
        const double s0 = move ? w0 : s[0], s1 = move ? w1 : s[1];                                             \
        const double s2 = move ? nx[2] : s[2], s3 = move ? nx[3] : s[3];                                       \
        const double d0 = s0 - c->goal[2 * i], d1 = s1 - c->goal[2 * i + 1];                                   \
        const double e0 = WRAP(d0), e1 = WRAP(d1);                                                             \
        const int slow = FAST & !((move ? wrap_ok(nx[0]) & wrap_ok(nx[1]) : 1) & wrap_ok(d0) & wrap_ok(d1));  \
        double r = -(c->angle_w * (e0 * e0 + e1 * e1) + c->velocity_w * (s2 * s2 + s3 * s3) +                  \
                     c->action_w * (a * a));                                                                   \
        r = r - (lim ? c->penalty : 0.0);                                                                      \
        const int ok = (fabs(e0) < c->angle_tol) & (fabs(e1) < c->angle_tol) & (fabs(s2) < c->velocity_tol) & \
                       (fabs(s3) < c->velocity_tol);                                                           \
        r = c->bonus != 0.0 ? r + (ok ? c->bonus : 0.0) : r;                                                   \
        const float v4 = (float)s2, v5 = (float)s3;                                                            \
        double *e = c->errors + 4 * i;                                                                         \
        float *o = c->obs + 10 * i;                                                                            \
        s[0] = slow ? s[0] : s0; /* the old values where slow: a select, not a branch */                      \
        s[1] = slow ? s[1] : s1;                                                                               \
        s[2] = slow ? s[2] : s2;                                                                               \
        s[3] = slow ? s[3] : s3;                                                                               \
        e[0] = e0;                                                                                             \
        e[1] = e1;                                                                                             \
        e[2] = s2;                                                                                             \
        e[3] = s3;                                                                                             \
        c->reward[i] = r;                                                                                      \
        c->success[i] = (uint8_t)ok;                                                                           \
        c->limit[i] = (uint8_t)lim;                                                                            \
        c->terminated[i] = (uint8_t)(lim | (ok & c->terminate_on_success));                                   \
        o[4] = v4 < c->obs_lo4 ? c->obs_lo4 : (v4 > c->obs_hi4 ? c->obs_hi4 : v4);                             \
        o[5] = v5 < c->obs_lo5 ? c->obs_lo5 : (v5 > c->obs_hi5 ? c->obs_hi5 : v5);                             \
        return slow;                                                                                           \
    }

FINISH_ENV(finish_fast, wrap_fast, 1)
FINISH_ENV(finish_exact, wrap, 0)

#define VEC_CHUNK 512

__attribute__((target_clones("avx512f", "avx2", "default"))) static void vector_range(void *p, Py_ssize_t lo,
                                                                                      Py_ssize_t hi)
{
    vec_ctx *c = (vec_ctx *)p;
    double a_c[VEC_CHUNK], u_c[VEC_CHUNK], K_c[VEC_CHUNK], nx_c[4 * VEC_CHUNK];
    for (Py_ssize_t j0 = lo; j0 < hi; j0 += VEC_CHUNK) {
        const Py_ssize_t m = hi - j0 < VEC_CHUNK ? hi - j0 : VEC_CHUNK;
        for (Py_ssize_t k = 0; k < m; k++) {
            double a = c->action[j0 + k];
            a = a < -1.0 ? -1.0 : (a > 1.0 ? 1.0 : a); /* np.clip */
            a_c[k] = a;
            u_c[k] = a * c->u_max;
            K_c[k] = c->K;
        }
        step_range(c->state + 4 * j0, u_c, K_c, NULL, c->dt, PHASE_STEP, nx_c, 0, m);
        int slow[VEC_CHUNK];
#pragma omp simd
        for (Py_ssize_t k = 0; k < m; k++) /* everything but the rare angle beyond -5 pi .. 3 pi, in SIMD */
            slow[k] = finish_fast(c, j0 + k, nx_c + 4 * k, a_c[k]);
        for (Py_ssize_t k = 0; k < m; k++)
            if (slow[k])
                finish_exact(c, j0 + k, nx_c + 4 * k, a_c[k]);
        /* the angle half of the observation: cos, sin of q1 and q2 (SIMD; the angles are wrapped) */
        double x1[VEC_CHUNK], x2[VEC_CHUNK], s1[VEC_CHUNK], c1[VEC_CHUNK], s2[VEC_CHUNK], c2[VEC_CHUNK];
        for (Py_ssize_t k = 0; k < m; k++) {
            x1[k] = c->state[4 * (j0 + k)];
            x2[k] = c->state[4 * (j0 + k) + 1];
        }
        for (Py_ssize_t k = 0; k < m; k++) {
            sincos_reduced(fabs(x1[k]) <= SINCOS_MAX_ARG ? x1[k] : 0.0, &s1[k], &c1[k]);
            sincos_reduced(fabs(x2[k]) <= SINCOS_MAX_ARG ? x2[k] : 0.0, &s2[k], &c2[k]);
        }
        for (Py_ssize_t k = 0; k < m; k++) {
            float *o = c->obs + 10 * (j0 + k);
            if (!(fabs(x1[k]) <= SINCOS_MAX_ARG))
                sincos_any(x1[k], &s1[k], &c1[k]);
            if (!(fabs(x2[k]) <= SINCOS_MAX_ARG))
                sincos_any(x2[k], &s2[k], &c2[k]);
            o[0] = (float)c1[k];
            o[1] = (float)s1[k];
            o[2] = (float)c2[k];
            o[3] = (float)s2[k];
        }
    }
}

static PyObject *py_vector_step(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *o[10];
    vec_ctx c;
    if (!PyArg_ParseTuple(args, "OOOOOOOOOO(ddddddddddd)(ffff)p", &o[0], &o[1], &o[2], &o[3], &o[4], &o[5], &o[6],
                          &o[7], &o[8], &o[9], &c.K, &c.dt, &c.u_max, &c.max_velocity, &c.angle_tol, &c.velocity_tol,
                          &c.angle_w, &c.velocity_w, &c.action_w, &c.penalty, &c.bonus, &c.obs_lo4, &c.obs_hi4,
                          &c.obs_lo5, &c.obs_hi5, &c.terminate_on_success))
        return NULL;
    Py_buffer b[10];
    int got = 0;
    Py_buffer probe;
    if (PyObject_GetBuffer(o[2], &probe, PyBUF_C_CONTIGUOUS) < 0)
        return NULL;
    const Py_ssize_t n = probe.len / 8;
    PyBuffer_Release(&probe);
    /* name, format, itemsize, items per env, writable */
    static const char *names[10] = {"state", "goal", "action", "frozen", "obs",
                                    "reward", "terminated", "success", "limit", "errors"};
    static const char *fmts[10] = {"d", "d", "d", "?", "f", "d", "?", "?", "?", "d"};
    static const Py_ssize_t sizes[10] = {8, 8, 8, 1, 4, 8, 1, 1, 1, 8};
    static const Py_ssize_t per[10] = {4, 2, 1, 1, 10, 1, 1, 1, 1, 4};
    static const int writable[10] = {1, 0, 0, 0, 1, 1, 1, 1, 1, 1};
    for (; got < 10; got++)
        if (get_buffer(o[got], &b[got], names[got], fmts[got], sizes[got], per[got] * n, writable[got]) < 0)
            break;
    if (got == 10) {
        c.state = b[0].buf;
        c.goal = b[1].buf;
        c.action = b[2].buf;
        c.frozen = b[3].buf;
        c.obs = b[4].buf;
        c.reward = b[5].buf;
        c.terminated = b[6].buf;
        c.success = b[7].buf;
        c.limit = b[8].buf;
        c.errors = b[9].buf;
        Py_BEGIN_ALLOW_THREADS parallel_for(vector_range, &c, n);
        Py_END_ALLOW_THREADS
    }
    for (int k = 0; k < got; k++)
        PyBuffer_Release(&b[k]);
    if (got < 10)
        return NULL;
    Py_RETURN_NONE;
}

/* ------------------------------------------------------------------ sincos */

static PyObject *py_sincos(PyObject *self, PyObject *arg)
{
    (void)self;
    const double x = PyFloat_AsDouble(arg);
    if (x == -1.0 && PyErr_Occurred())
        return NULL;
    double sn, cs;
    sincos_any(x, &sn, &cs);
    return Py_BuildValue("(dd)", sn, cs);
}

__attribute__((target_clones("avx512f", "avx2", "default"))) static void sincos_range(const double *x, double *sn,
                                                                                     double *cs, Py_ssize_t n)
{
    for (Py_ssize_t i = 0; i < n; i++)
        sincos_reduced(fabs(x[i]) <= SINCOS_MAX_ARG ? x[i] : 0.0, &sn[i], &cs[i]);
    for (Py_ssize_t i = 0; i < n; i++)
        if (!(fabs(x[i]) <= SINCOS_MAX_ARG))
            sincos_any(x[i], &sn[i], &cs[i]);
}

static PyObject *py_sincos_batch(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *o_x, *o_s, *o_c;
    if (!PyArg_ParseTuple(args, "OOO", &o_x, &o_s, &o_c))
        return NULL;
    Py_buffer bx, bs, bc;
    const Py_ssize_t n = buffer_items(o_x, 8);
    if (n < 0)
        return NULL;
    if (get_buffer(o_x, &bx, "x", "d", 8, n, 0) < 0)
        return NULL;
    if (get_buffer(o_s, &bs, "sin", "d", 8, n, 1) < 0) {
        PyBuffer_Release(&bx);
        return NULL;
    }
    if (get_buffer(o_c, &bc, "cos", "d", 8, n, 1) < 0) {
        PyBuffer_Release(&bs);
        PyBuffer_Release(&bx);
        return NULL;
    }
    Py_BEGIN_ALLOW_THREADS sincos_range(bx.buf, bs.buf, bc.buf, n);
    Py_END_ALLOW_THREADS PyBuffer_Release(&bc);
    PyBuffer_Release(&bs);
    PyBuffer_Release(&bx);
    Py_RETURN_NONE;
}

/* ------------------------------------------------------------------ threads setting */

static PyObject *py_set_num_threads(PyObject *self, PyObject *arg)
{
    (void)self;
    long t = PyLong_AsLong(arg);
    if (t == -1 && PyErr_Occurred())
        return NULL;
    if (t < 1 || t > MAX_THREADS) {
        PyErr_Format(PyExc_ValueError, "threads must be between 1 and %d, got %ld", MAX_THREADS, t);
        return NULL;
    }
    num_threads = (int)t;
    Py_RETURN_NONE;
}

static PyObject *py_get_num_threads(PyObject *self, PyObject *unused)
{
    (void)self;
    (void)unused;
    return PyLong_FromLong(num_threads);
}

static PyMethodDef methods[] = {
    {"step_scalar", (PyCFunction)(void (*)(void))py_step_scalar, METH_FASTCALL,
     "step_scalar(q1, q2, dq1, dq2, u, K, dt) -> (q1, q2, dq1, dq2): dynamics.step_scalar, frictionless."},
    {"step_batch", py_step_batch, METH_VARARGS,
     "step_batch(state (m,4), u (m,), K (m,), substeps (m,) int64 or None, dt, out (m,4), phase_step=0.125): "
     "dynamics.step."},
    {"sincos", py_sincos, METH_O, "sincos(x) -> (sin x, cos x) as dynamics.sincos_scalar computes them."},
    {"sincos_batch", py_sincos_batch, METH_VARARGS, "sincos_batch(x, sin_out, cos_out): dynamics.sincos."},
    {"step_runs", py_step_runs, METH_VARARGS,
     "step_runs(state (m,4), values (m,R), durations (R,), K (m,), phase_step, out (m,4)): dynamics.step_runs."},
    {"cycle_search", py_cycle_search, METH_VARARGS,
     "cycle_search(q2, v, K, phase_step, a_max, values, durations, amps, refine, kind, c0..c4) -> (a8, a4, value, "
     "refined): the reference planner's candidate search."},
    {"vector_step", py_vector_step, METH_VARARGS, "The native vector env's step for every sub-env (vector.py)."},
    {"set_num_threads", py_set_num_threads, METH_O, "Threads for batches of 8192 states or more."},
    {"get_num_threads", py_get_num_threads, METH_NOARGS, "Threads for batches of 8192 states or more."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_kernels", "Compiled kernels of the reduced model.", -1,
                                    methods};

PyMODINIT_FUNC PyInit__kernels(void)
{
    PyObject *m = PyModule_Create(&module);
    if (m && PyModule_AddIntConstant(m, "PARALLEL_MIN", PARALLEL_MIN) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
