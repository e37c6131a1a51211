/*
 * The integrator's scheme, included by _integrator.c once per trig (no include guard, on purpose).
 *
 * Before each inclusion the includer defines TRIG (a function filling LANES sines and cosines), SCHEME(name)
 * (the name of this copy's function, e.g. name##_avx2), SCHEME_ATTR (the target attributes of run_range and
 * trig_range) and SCHEME_INLINE_ATTR (those of the substep inlined into run_range). Every copy does the same
 * operations in the same order, so the copies differ in speed only where their trig agrees.
 */

/* ddq2 at q2 = Q + d with base velocity y, for every lane: out[b] = -K sin w^2 - (1 + K cos) u. */
#define EVAL(OFFSET, VELOCITY, OUT)                                                                           \
    do {                                                                                                      \
        double x_[LANES], sn_[LANES], cs_[LANES];                                                             \
        for (int b = 0; b < LANES; b++)                                                                       \
            x_[b] = Q[b] + (OFFSET);                                                                          \
        TRIG(x_, sn_, cs_);                                                                                   \
        for (int b = 0; b < LANES; b++) {                                                                     \
            const double y_ = (VELOCITY);                                                                     \
            OUT[b] = -K[b] * sn_[b] * y_ * y_ - (1.0 + K[b] * cs_[b]) * u[b];                                 \
        }                                                                                                     \
    } while (0)

/* One substep of h[b] in every lane from (Q, V) with base velocity w at its start: a classical RKN4 step of
 * h against two of h / 2 (the first evaluation shared), extrapolated. integrator.elbow_substep is the same. */
SCHEME_INLINE_ATTR static inline void SCHEME(substep)(double *Q, double *V, const double *w, const double *u, const double *K, const double *h)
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

/* States lo..hi-1 of the job through all its runs. */
SCHEME_ATTR static void SCHEME(run_range)(const job_t *j, Py_ssize_t lo, Py_ssize_t hi)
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
                    SCHEME(substep)(Q, V, w, u, K, h);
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

#undef EVAL

/* sin and cos of x[lo..hi-1], LANES at a time (spare lanes repeat the first value). */
SCHEME_ATTR static void SCHEME(trig_range)(const trig_job_t *j, Py_ssize_t lo, Py_ssize_t hi)
{
    for (Py_ssize_t i = lo; i < hi; i += LANES) {
        double xb[LANES], sb[LANES], cb[LANES];
        const Py_ssize_t m = hi - i < LANES ? hi - i : LANES;
        for (int k = 0; k < LANES; k++)
            xb[k] = j->x[i + (k < m ? k : 0)];
        TRIG(xb, sb, cb);
        memcpy(j->sn + i, sb, sizeof(double) * (size_t)m);
        memcpy(j->cs + i, cb, sizeof(double) * (size_t)m);
    }
}
