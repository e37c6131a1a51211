/*
 * The compiled integrator of the reduced model (optional: underactuated_env.integrator falls back to numpy).
 *
 * One scheme, the same as integrator.py's numpy code: the base joint is a double integrator, stepped
 * exactly; the elbow, ddq2 = -K sin(q2) w(t)^2 - (1 + K cos q2) u with w(t) = dq1 + u t, is stepped by
 * Richardson-extrapolated Runge-Kutta-Nystrom substeps (6th order). Sines and cosines come from the
 * platform's libm: glibc's vector math (libmvec, AVX2) where the machine has it, scalar sin/cos
 * elsewhere. Results agree with the numpy code to rounding (tests/test_integrator.py), not bit for bit.
 *
 * state (m, 4): q1, q2, dq1, dq2 [rad, rad, rad/s, rad/s], C-contiguous float64.
 *
 * States run LANES at a time (each stage's trig is one vector call); a chunk's states are first grouped by
 * their number of substeps so that lanes seldom idle. Each state's update depends on that state only, so
 * one state alone, inside any batch and on any number of threads gets the same bits. Large batches are
 * split across POSIX threads with the GIL released.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#if defined(__x86_64__) && defined(__GLIBC__) && defined(__GNUC__) && defined(HAVE_LIBMVEC)
#define USE_LIBMVEC 1
#include <immintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
/* the lanes' arithmetic in AVX2 where the CPU has it (the same operations, chosen at load time) */
#define CLONES __attribute__((target_clones("avx2", "default")))
#else
#define CLONES
#endif
#ifndef _WIN32
#include <pthread.h>
#define USE_THREADS 1
#endif

#define PHASE_STEP 0.125 /* integrator.PHASE_STEP */
#define LANES 16
#define CHUNK 256
#define BUCKETS 8
#define MAX_THREADS 64
#define PARALLEL_MIN 8192 /* states per call below which one thread does all */

static int num_threads = 1;

/* ------------------------------------------------------------------ trig over LANES values */

typedef void (*trig_fn)(const double *x, double *sn, double *cs);

static void trig_libm(const double *x, double *sn, double *cs)
{
    for (int b = 0; b < LANES; b++) {
        sn[b] = sin(x[b]);
        cs[b] = cos(x[b]);
    }
}

#ifdef USE_LIBMVEC
__m256d _ZGVdN4v_sin(__m256d);
__m256d _ZGVdN4v_cos(__m256d);

__attribute__((target("avx2"))) static void trig_avx2(const double *x, double *sn, double *cs)
{
    for (int b = 0; b < LANES; b += 4) {
        const __m256d v = _mm256_loadu_pd(x + b);
        _mm256_storeu_pd(sn + b, _ZGVdN4v_sin(v));
        _mm256_storeu_pd(cs + b, _ZGVdN4v_cos(v));
    }
}
#endif

static trig_fn trig = trig_libm;
static const char *trig_name = "libm";

/* ------------------------------------------------------------------ the scheme, LANES states at a time */

/* ddq2 at q2 = Q + d with base velocity y, for every lane: out[b] = -K sin w^2 - (1 + K cos) u. */
#define EVAL(OFFSET, VELOCITY, OUT)                                                                           \
    do {                                                                                                      \
        double x_[LANES], sn_[LANES], cs_[LANES];                                                             \
        for (int b = 0; b < LANES; b++)                                                                       \
            x_[b] = Q[b] + (OFFSET);                                                                          \
        trig(x_, sn_, cs_);                                                                                   \
        for (int b = 0; b < LANES; b++) {                                                                     \
            const double y_ = (VELOCITY);                                                                     \
            OUT[b] = -K[b] * sn_[b] * y_ * y_ - (1.0 + K[b] * cs_[b]) * u[b];                                 \
        }                                                                                                     \
    } while (0)

/* One substep of h[b] in every lane from (Q, V) with base velocity w at its start: a classical RKN4 step of
 * h against two of h / 2 (the first evaluation shared), extrapolated. integrator.elbow_substep is the same. */
static inline void substep(double *Q, double *V, const double *w, const double *u, const double *K, const double *h)
{
    double k1[LANES], k2[LANES], k3[LANES], cq[LANES], cv[LANES], da[LANES], av[LANES], g[LANES];
    for (int b = 0; b < LANES; b++)
        g[b] = 0.5 * h[b];
    EVAL(0.0, w[b], k1);
    EVAL(0.5 * h[b] * V[b] + (h[b] * h[b] / 8.0) * k1[b], w[b] + 0.5 * h[b] * u[b], k2);
    EVAL(h[b] * V[b] + (h[b] * h[b] / 2.0) * k2[b], w[b] + h[b] * u[b], k3);
    for (int b = 0; b < LANES; b++) {
        cq[b] = h[b] * V[b] + (h[b] * h[b] / 6.0) * (k1[b] + 2.0 * k2[b]);
        cv[b] = V[b] + (h[b] / 6.0) * (k1[b] + 4.0 * k2[b] + k3[b]);
    }
    EVAL(0.5 * g[b] * V[b] + (g[b] * g[b] / 8.0) * k1[b], w[b] + 0.5 * g[b] * u[b], k2);
    EVAL(g[b] * V[b] + (g[b] * g[b] / 2.0) * k2[b], w[b] + g[b] * u[b], k3);
    for (int b = 0; b < LANES; b++) {
        da[b] = g[b] * V[b] + (g[b] * g[b] / 6.0) * (k1[b] + 2.0 * k2[b]);
        av[b] = V[b] + (g[b] / 6.0) * (k1[b] + 4.0 * k2[b] + k3[b]);
    }
    EVAL(da[b], w[b] + g[b] * u[b], k1);
    EVAL(da[b] + 0.5 * g[b] * av[b] + (g[b] * g[b] / 8.0) * k1[b], w[b] + 1.5 * g[b] * u[b], k2);
    EVAL(da[b] + g[b] * av[b] + (g[b] * g[b] / 2.0) * k2[b], w[b] + 2.0 * g[b] * u[b], k3);
    for (int b = 0; b < LANES; b++) {
        const double bq = da[b] + (g[b] * av[b] + (g[b] * g[b] / 6.0) * (k1[b] + 2.0 * k2[b]));
        const double bv = av[b] + (g[b] / 6.0) * (k1[b] + 4.0 * k2[b] + k3[b]);
        Q[b] = Q[b] + (bq + (bq - cq[b]) / 15.0);
        V[b] = bv + (bv - cv[b]) / 15.0;
    }
}

/* integrator.substeps_for: enough substeps that the elbow's phase advances at most phase_step per substep. */
static int64_t substeps_for(double dq1, double dq2, double u, double K, double dt, double phase_step)
{
    double speed = fabs(dq1) + fabs(u) * dt;
    if (fabs(dq2) > speed)
        speed = fabs(dq2);
    const double omega = (K > 1.0 ? K : 1.0) * speed + 2.0 * sqrt(K * fabs(u));
    const double n = ceil(dt * omega / phase_step);
    return (n > 1.0 && n < 9.0e18) ? (int64_t)n : 1; /* a non-finite state gets one (non-finite) substep */
}

typedef struct {
    const double *s, *values, *durations, *K;
    const int64_t *n; /* (m,) fixed substeps per run, or NULL: the rule */
    Py_ssize_t runs;
    double phase_step;
    double *out;
} job_t;

/* States lo..hi-1 of the job through all its runs. */
CLONES static void run_range(const job_t *j, Py_ssize_t lo, Py_ssize_t hi)
{
    double cur[4 * CHUNK];
    int64_t n_c[CHUNK];
    int order[CHUNK];
    for (Py_ssize_t c0 = lo; c0 < hi; c0 += CHUNK) {
        const int mc = hi - c0 < CHUNK ? (int)(hi - c0) : CHUNK;
        memcpy(cur, j->s + 4 * c0, sizeof(double) * 4 * (size_t)mc);
        for (Py_ssize_t r = 0; r < j->runs; r++) {
            const double dt = j->durations[r];
            int start[BUCKETS + 1] = {0};
            for (int k = 0; k < mc; k++) {
                const Py_ssize_t i = c0 + k;
                const double u = j->values[i * j->runs + r];
                n_c[k] = j->n ? j->n[i] : substeps_for(cur[4 * k + 2], cur[4 * k + 3], u, j->K[i], dt, j->phase_step);
                start[n_c[k] < BUCKETS ? n_c[k] : BUCKETS]++;
            }
            for (int bk = 0, total = 0; bk <= BUCKETS; bk++) { /* counting sort by substeps */
                const int count = start[bk];
                start[bk] = total;
                total += count;
            }
            for (int k = 0; k < mc; k++)
                order[start[n_c[k] < BUCKETS ? n_c[k] : BUCKETS]++] = k;
            for (int p0 = 0; p0 < mc; p0 += LANES) {
                const int m = mc - p0 < LANES ? mc - p0 : LANES;
                double Q[LANES], V[LANES], w0[LANES], w[LANES], u[LANES], K[LANES], h[LANES], q[LANES], v[LANES];
                int64_t most = 1, nb[LANES];
                for (int b = 0; b < LANES; b++) {
                    const int k = order[p0 + (b < m ? b : 0)]; /* spare lanes repeat the block's first state */
                    q[b] = cur[4 * k + 1];
                    v[b] = cur[4 * k + 3];
                    w0[b] = cur[4 * k + 2];
                    u[b] = j->values[(c0 + k) * j->runs + r];
                    K[b] = j->K[c0 + k];
                    nb[b] = n_c[k];
                    h[b] = dt / (double)nb[b];
                    most = nb[b] > most ? nb[b] : most;
                }
                for (int64_t step = 0; step < most; step++) {
                    for (int b = 0; b < LANES; b++) {
                        Q[b] = q[b];
                        V[b] = v[b];
                        w[b] = w0[b] + ((double)step * h[b]) * u[b];
                    }
                    substep(Q, V, w, u, K, h);
                    for (int b = 0; b < LANES; b++) { /* a lane that is done keeps its state */
                        q[b] = step < nb[b] ? Q[b] : q[b];
                        v[b] = step < nb[b] ? V[b] : v[b];
                    }
                }
                for (int b = 0; b < m; b++) {
                    double *x = cur + 4 * order[p0 + b];
                    x[0] = x[0] + x[2] * dt + 0.5 * u[b] * dt * dt;
                    x[1] = q[b];
                    x[2] = x[2] + u[b] * dt;
                    x[3] = v[b];
                }
            }
        }
        memcpy(j->out + 4 * c0, cur, sizeof(double) * 4 * (size_t)mc);
    }
}

/* ------------------------------------------------------------------ threads */

typedef struct {
    const job_t *job;
    Py_ssize_t lo, hi;
} slice_t;

#ifdef USE_THREADS
static void *run_slice(void *arg)
{
    const slice_t *s = (const slice_t *)arg;
    run_range(s->job, s->lo, s->hi);
    return NULL;
}
#endif

static void run_job(const job_t *job, Py_ssize_t m)
{
    int t = num_threads;
#ifdef USE_THREADS
    if (m >= PARALLEL_MIN && t > 1) {
        slice_t slices[MAX_THREADS];
        pthread_t threads[MAX_THREADS];
        int started[MAX_THREADS];
        for (int k = 0; k < t; k++) {
            slices[k].job = job;
            slices[k].lo = m * k / t;
            slices[k].hi = m * (k + 1) / t;
        }
        for (int k = 1; k < t; k++)
            started[k] = pthread_create(&threads[k], NULL, run_slice, &slices[k]) == 0;
        run_slice(&slices[0]);
        for (int k = 1; k < t; k++) {
            if (started[k])
                pthread_join(threads[k], NULL);
            else
                run_slice(&slices[k]); /* could not start a thread: do its share here */
        }
        return;
    }
#endif
    (void)t;
    run_range(job, 0, m);
}

/* ------------------------------------------------------------------ Python entry points */

/* A C-contiguous buffer of exactly `count` items of format `fmt` ('d' float64 or 'q' int64). */
static int get_buffer(PyObject *obj, Py_buffer *view, const char *name, char fmt, Py_ssize_t count, int writable)
{
    if (PyObject_GetBuffer(obj, view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0)) < 0)
        return -1;
    const char *f = view->format ? view->format : "B";
    if (*f == '<' || *f == '=' || *f == '@')
        f++;
    const int ok = view->itemsize == 8 && (f[0] == fmt || (fmt == 'q' && f[0] == 'l')) && f[1] == '\0';
    if (!ok || view->len != count * 8) {
        PyErr_Format(PyExc_ValueError, "%s: expected %zd C-contiguous items of format '%c', got %zd bytes of '%s'",
                     name, count, fmt, view->len, f);
        PyBuffer_Release(view);
        return -1;
    }
    return 0;
}

/* step_runs(state (m, 4), values (m, R), durations (R,), K (m,), substeps (m,) int64 or None, phase_step, out (m, 4)) */
static PyObject *py_step_runs(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *o[7];
    double phase_step;
    if (!PyArg_ParseTuple(args, "OOOOOdO", &o[0], &o[1], &o[2], &o[3], &o[4], &phase_step, &o[5]))
        return NULL;
    if (!(phase_step > 0.0))
        return PyErr_Format(PyExc_ValueError, "phase_step must be > 0, got %g", phase_step);
    Py_buffer b[6];
    Py_ssize_t m = PyObject_Length(o[3]), R = PyObject_Length(o[2]);
    if (m < 0 || R < 0)
        return NULL;
    const int has_n = o[4] != Py_None;
    const char *names[6] = {"state", "values", "durations", "K", "substeps", "out"};
    const Py_ssize_t counts[6] = {4 * m, m * R, R, m, m, 4 * m};
    int got = 0;
    for (; got < 6; got++) {
        if (got == 4 && !has_n)
            continue;
        if (get_buffer(o[got], &b[got], names[got], got == 4 ? 'q' : 'd', counts[got], got == 5) < 0)
            break;
    }
    if (got == 6) {
        job_t job = {b[0].buf, b[1].buf, b[2].buf, b[3].buf, has_n ? b[4].buf : NULL, R, phase_step, b[5].buf};
        Py_BEGIN_ALLOW_THREADS run_job(&job, m);
        Py_END_ALLOW_THREADS
    }
    for (int k = 0; k < got; k++)
        if (k != 4 || has_n)
            PyBuffer_Release(&b[k]);
    if (got < 6)
        return NULL;
    Py_RETURN_NONE;
}

/* step_one(q1, q2, dq1, dq2, u, K, dt) -> (q1, q2, dq1, dq2): one state, the same bits as in any batch. */
static PyObject *py_step_one(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 7) {
        PyErr_SetString(PyExc_TypeError, "step_one(q1, q2, dq1, dq2, u, K, dt) takes 7 floats");
        return NULL;
    }
    double v[7];
    for (int k = 0; k < 7; k++) {
        v[k] = PyFloat_AsDouble(args[k]);
        if (v[k] == -1.0 && PyErr_Occurred())
            return NULL;
    }
    double out[4];
    const job_t job = {v, v + 4, v + 6, v + 5, NULL, 1, PHASE_STEP, out};
    run_range(&job, 0, 1);
    return Py_BuildValue("(dddd)", out[0], out[1], out[2], out[3]);
}

/* sincos(x (n,), sin_out (n,), cos_out (n,)): the integrator's own sin and cos, elementwise (the vector env's
 * observation encoding; numpy's scalar loops are several times slower here). */
static PyObject *py_sincos(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *o[3];
    if (!PyArg_ParseTuple(args, "OOO", &o[0], &o[1], &o[2]))
        return NULL;
    const Py_ssize_t n = PyObject_Length(o[0]);
    if (n < 0)
        return NULL;
    Py_buffer b[3];
    const char *names[3] = {"x", "sin_out", "cos_out"};
    int got = 0;
    for (; got < 3; got++)
        if (get_buffer(o[got], &b[got], names[got], 'd', n, got > 0) < 0)
            break;
    if (got == 3) {
        const double *x = b[0].buf;
        double *sn = b[1].buf, *cs = b[2].buf;
        Py_BEGIN_ALLOW_THREADS for (Py_ssize_t i = 0; i < n; i += LANES)
        {
            double xb[LANES], sb[LANES], cb[LANES];
            const Py_ssize_t m = n - i < LANES ? n - i : LANES;
            for (int k = 0; k < LANES; k++)
                xb[k] = x[i + (k < m ? k : 0)];
            trig(xb, sb, cb);
            memcpy(sn + i, sb, sizeof(double) * (size_t)m);
            memcpy(cs + i, cb, sizeof(double) * (size_t)m);
        }
        Py_END_ALLOW_THREADS
    }
    for (int k = 0; k < got; k++)
        PyBuffer_Release(&b[k]);
    if (got < 3)
        return NULL;
    Py_RETURN_NONE;
}

/* sincos_one(x) -> (sin x, cos x): the same values as sincos gives for x inside any array. */
static PyObject *py_sincos_one(PyObject *self, PyObject *arg)
{
    (void)self;
    const double x = PyFloat_AsDouble(arg);
    if (x == -1.0 && PyErr_Occurred())
        return NULL;
    double xb[LANES], sb[LANES], cb[LANES];
    for (int k = 0; k < LANES; k++)
        xb[k] = x;
    trig(xb, sb, cb);
    return Py_BuildValue("(dd)", sb[0], cb[0]);
}

static PyObject *py_set_num_threads(PyObject *self, PyObject *arg)
{
    (void)self;
    const long t = PyLong_AsLong(arg);
    if (t == -1 && PyErr_Occurred())
        return NULL;
    if (t < 1 || t > MAX_THREADS)
        return PyErr_Format(PyExc_ValueError, "threads must be between 1 and %d, got %ld", MAX_THREADS, t);
    num_threads = (int)t;
    Py_RETURN_NONE;
}

static PyObject *py_get_num_threads(PyObject *self, PyObject *unused)
{
    (void)self;
    (void)unused;
    return PyLong_FromLong(num_threads);
}

static PyObject *py_trig_backend(PyObject *self, PyObject *unused)
{
    (void)self;
    (void)unused;
    return PyUnicode_FromString(trig_name);
}

static PyMethodDef methods[] = {
    {"step_runs", py_step_runs, METH_VARARGS, "States through constant-input runs (see integrator.step_runs)."},
    {"step_one", (PyCFunction)(void (*)(void))py_step_one, METH_FASTCALL, "One state through one period."},
    {"sincos", py_sincos, METH_VARARGS, "sin and cos of float64 values into two output arrays."},
    {"sincos_one", py_sincos_one, METH_O, "sin and cos of one float, as sincos computes them."},
    {"set_num_threads", py_set_num_threads, METH_O, "Threads for batches of at least 8192 states."},
    {"get_num_threads", py_get_num_threads, METH_NOARGS, "Threads for large batches."},
    {"trig_backend", py_trig_backend, METH_NOARGS, "Which sin/cos the integrator calls: 'libmvec-avx2' or 'libm'."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_integrator", NULL, -1, methods};

PyMODINIT_FUNC PyInit__integrator(void)
{
#ifdef USE_LIBMVEC
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2") && !getenv("UNDERACTUATED_ENV_SCALAR_TRIG")) {
        trig = trig_avx2;
        trig_name = "libmvec-avx2";
    }
#endif
    return PyModule_Create(&module);
}
