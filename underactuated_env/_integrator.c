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
 * split across POSIX threads with the GIL released. The scheme itself is _integrator_scheme.h, compiled
 * here twice with the trig inlined: on libmvec's AVX2 sin and cos, and on scalar libm (chosen at import).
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

/* The scheme below is compiled twice (run_range_avx2 and run_range_libm) with its trig inlined: through a
 * function pointer every stage's lanes went to memory and back, a quarter of the time (same bits). */
static inline __attribute__((always_inline)) void trig_libm(const double *x, double *sn, double *cs)
{
    for (int b = 0; b < LANES; b++) {
        sn[b] = sin(x[b]);
        cs[b] = cos(x[b]);
    }
}

#ifdef USE_LIBMVEC
__m256d _ZGVdN4v_sin(__m256d);
__m256d _ZGVdN4v_cos(__m256d);

static inline __attribute__((target("avx2"), always_inline)) void trig_avx2(const double *x, double *sn, double *cs)
{
    for (int b = 0; b < LANES; b += 4) {
        const __m256d v = _mm256_loadu_pd(x + b);
        _mm256_storeu_pd(sn + b, _ZGVdN4v_sin(v));
        _mm256_storeu_pd(cs + b, _ZGVdN4v_cos(v));
    }
}
#endif

static int use_avx2 = 0; /* set once at import: the CPU has AVX2 and libmvec is linked */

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

/* ------------------------------------------------------------------ the scheme, LANES states at a time */

typedef struct {
    const double *x;
    double *sn, *cs;
} trig_job_t; /* sines and cosines of an array: x (n,) into sn, cs (n,) */

#define TRIG trig_libm
#define SCHEME(name) name##_libm
#define SCHEME_ATTR CLONES
#define SCHEME_INLINE_ATTR __attribute__((always_inline))
#include "_integrator_scheme.h"
#undef TRIG
#undef SCHEME
#undef SCHEME_ATTR
#undef SCHEME_INLINE_ATTR

#ifdef USE_LIBMVEC
#define TRIG trig_avx2
#define SCHEME(name) name##_avx2
#define SCHEME_ATTR __attribute__((target("avx2")))
#define SCHEME_INLINE_ATTR __attribute__((target("avx2"), always_inline))
#include "_integrator_scheme.h"
#undef TRIG
#undef SCHEME
#undef SCHEME_ATTR
#undef SCHEME_INLINE_ATTR
#endif

/* fn_avx2(...) where that copy was chosen at import, else fn_libm(...) */
#ifdef USE_LIBMVEC
#define CHOSEN(fn, ...) (use_avx2 ? fn##_avx2(__VA_ARGS__) : fn##_libm(__VA_ARGS__))
#else
#define CHOSEN(fn, ...) fn##_libm(__VA_ARGS__)
#endif

/* States lo..hi-1 of the job through all its runs. */
static void run_range(const job_t *j, Py_ssize_t lo, Py_ssize_t hi) { CHOSEN(run_range, j, lo, hi); }

/* sin and cos of x[lo..hi-1] with the integrator's own trig (the same bits wherever a value sits). */
static void trig_range(const trig_job_t *j, Py_ssize_t lo, Py_ssize_t hi) { CHOSEN(trig_range, j, lo, hi); }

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

/* The job's m states, split over t threads when m >= PARALLEL_MIN. Each state depends on itself only. */
static void run_job(const job_t *job, Py_ssize_t m, int t)
{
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

/* step_runs(state (m, 4), values (m, R), durations (R,), K (m,), substeps (m,) int64 or None, phase_step, out (m, 4)
 *           [, threads]): threads 0 (the default) is the module's setting (set_num_threads) */
static PyObject *py_step_runs(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *o[7];
    double phase_step;
    int threads = 0;
    if (!PyArg_ParseTuple(args, "OOOOOdO|i", &o[0], &o[1], &o[2], &o[3], &o[4], &phase_step, &o[5], &threads))
        return NULL;
    if (!(phase_step > 0.0))
        return PyErr_Format(PyExc_ValueError, "phase_step must be > 0, got %g", phase_step);
    if (threads < 0 || threads > MAX_THREADS)
        return PyErr_Format(PyExc_ValueError, "threads must be between 0 and %d, got %d", MAX_THREADS, threads);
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
        Py_BEGIN_ALLOW_THREADS run_job(&job, m, threads ? threads : num_threads);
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
        const trig_job_t job = {b[0].buf, b[1].buf, b[2].buf};
        Py_BEGIN_ALLOW_THREADS trig_range(&job, 0, n); /* memory-bound: a second thread did not pay */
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
    double sn, cs;
    const trig_job_t job = {&x, &sn, &cs};
    trig_range(&job, 0, 1);
    return Py_BuildValue("(dd)", sn, cs);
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
    return PyUnicode_FromString(use_avx2 ? "libmvec-avx2" : "libm");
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
        use_avx2 = 1;
    }
#endif
    return PyModule_Create(&module);
}
