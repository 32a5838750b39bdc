/* The compiled peer: the paper model's M and f from sympy printed as C (model.c, written by
 * generate.py), integrated in t by a plain C DOP853 with Hairer's default controller, events
 * (release, exit) located on the seventh-order dense output. The way a speed-minded user
 * would do it without this tool. It computes only the release and the exit: no extremes, no
 * outputs, no verdicts.
 *
 * The release follows the tool's rule (docs/model.md): the rocket leaves the pivot when the
 * thrust overcomes weight and friction and, if the launcher's motion then presses it back
 * (its free acceleration along the ramp negative), once that acceleration turns positive.
 *
 *     cc -O3 -march=native -o peer peer.c model.c -lm
 *     ./peer LAUNCHES RTOL ATOL [OUT.csv]    # rocket mass 274..600 kg, one core
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "dop853_tableau.h"

void model_mf(const double *y, double Fp, double s, double m5, double *M, double *f);

enum { NY = 8 };
static const double GRAVITY = 9.81, FRICTION = 0.05, RAMP_LENGTH = 6.3;
static const double FIT[5] = {492.1433, -1488373.5, 957084.27, -96447.413, 699233.73};

typedef struct {
    double m5;
    int sliding;
    long evaluations;
} Launch;

static double thrust(double t) {
    if (t < 0.0) t = 0.0;
    double r = sqrt(t);
    double f = FIT[0] + FIT[1] * t + FIT[2] * t * r + FIT[3] * t * t * t + FIT[4] * r;
    return f > 0.0 ? f : 0.0;
}

/* Solve M a = f on the coordinates idx[0..n) by Cholesky; the others' a stay 0. */
static void solve(const double *M, const double *f, const int *idx, int n, double *a) {
    double L[4][4] = {{0}}, z[4];
    for (int j = 0; j < n; j++) {
        double d = M[4 * idx[j] + idx[j]];
        for (int k = 0; k < j; k++) d -= L[j][k] * L[j][k];
        d = sqrt(d);
        L[j][j] = d;
        for (int i = j + 1; i < n; i++) {
            double s = M[4 * idx[i] + idx[j]];
            for (int k = 0; k < j; k++) s -= L[i][k] * L[j][k];
            L[i][j] = s / d;
        }
    }
    for (int i = 0; i < n; i++) {
        double s = f[idx[i]];
        for (int k = 0; k < i; k++) s -= L[i][k] * z[k];
        z[i] = s / L[i][i];
    }
    for (int i = n - 1; i >= 0; i--) {
        double s = z[i];
        for (int k = i + 1; k < n; k++) s -= L[k][i] * a[idx[k]];
        a[idx[i]] = s / L[i][i];
    }
}

static const int ALL[4] = {0, 1, 2, 3}, HELD[3] = {0, 1, 3};

/* The accelerations with the rocket held (travel fixed) or sliding, under a thrust Fp. */
static void accelerations_at(Launch *c, int sliding, double Fp, const double *y, double *a) {
    double M[16], f[4];
    a[0] = a[1] = a[2] = a[3] = 0.0;
    model_mf(y, Fp, sliding, c->m5, M, f);
    c->evaluations++;
    solve(M, f, sliding ? ALL : HELD, sliding ? 4 : 3, a);
}

static void accelerations(Launch *c, int sliding, double t, const double *y, double *a) {
    accelerations_at(c, sliding, thrust(t), y, a);
}

static void rhs(Launch *c, double t, const double *y, double *dy) {
    for (int i = 0; i < 4; i++) dy[i] = y[4 + i];
    accelerations(c, c->sliding, t, y, dy + 4);
}

typedef struct {
    double rtol, atol;
    double t, h, y[NY], k1[NY];
    double facold;
    int rejected_last;
    /* The last accepted step and its dense output. */
    double t0, step, y0[NY], r[8][NY];
} Ode;

static double norm_scale(const Ode *o, double a, double b) {
    return o->atol + o->rtol * fmax(fabs(a), fabs(b));
}

static void init(Ode *o, Launch *c, double t, const double *y) {
    o->t = t;
    for (int i = 0; i < NY; i++) o->y[i] = y[i];
    rhs(c, t, y, o->k1);
    /* Hairer's starting step for order 8. */
    double d0 = 0, d1 = 0;
    for (int i = 0; i < NY; i++) {
        double sk = norm_scale(o, y[i], y[i]);
        d0 += (y[i] / sk) * (y[i] / sk);
        d1 += (o->k1[i] / sk) * (o->k1[i] / sk);
    }
    d0 = sqrt(d0 / NY);
    d1 = sqrt(d1 / NY);
    double h = (d0 < 1e-10 || d1 < 1e-10) ? 1e-6 : 0.01 * d0 / d1;
    double y1[NY], k2[NY];
    for (int i = 0; i < NY; i++) y1[i] = y[i] + h * o->k1[i];
    rhs(c, t + h, y1, k2);
    double d2 = 0;
    for (int i = 0; i < NY; i++) {
        double sk = norm_scale(o, y[i], y[i]);
        d2 += ((k2[i] - o->k1[i]) / sk) * ((k2[i] - o->k1[i]) / sk);
    }
    d2 = sqrt(d2 / NY) / h;
    double dm = fmax(d1, d2);
    double h1 = dm <= 1e-15 ? fmax(1e-6, h * 1e-3) : pow(0.01 / dm, 1.0 / 8.0);
    o->h = fmin(100 * h, h1);
    o->facold = 1e-4;
    o->rejected_last = 0;
}

/* One accepted step with its dense output; 0 on success. */
static int step(Ode *o, Launch *c) {
    double k[16][NY], yt[NY], ynew[NY];
    for (int tries = 0; tries < 100000; tries++) {
        double h = o->h, t = o->t;
        for (int i = 0; i < NY; i++) k[0][i] = o->k1[i];
        for (int s = 1; s < 12; s++) {
            for (int i = 0; i < NY; i++) {
                double acc = 0;
                for (int j = 0; j < s; j++) acc += A[s][j] * k[j][i];
                yt[i] = o->y[i] + h * acc;
            }
            rhs(c, t + C[s] * h, yt, k[s]);
        }
        double err5 = 0, err3 = 0;
        for (int i = 0; i < NY; i++) {
            double b = 0, e5 = 0, e3;
            for (int j = 0; j < 12; j++) {
                b += A[12][j] * k[j][i];
                e5 += ER[j] * k[j][i];
            }
            e3 = b - BHH[0] * k[0][i] - BHH[8] * k[8][i] - BHH[11] * k[11][i];
            ynew[i] = o->y[i] + h * b;
            double sk = norm_scale(o, o->y[i], ynew[i]);
            err5 += (e5 / sk) * (e5 / sk);
            err3 += (e3 / sk) * (e3 / sk);
        }
        double deno = err5 + 0.01 * err3;
        if (deno <= 0) deno = 1;
        double err = fabs(h) * err5 * sqrt(1.0 / (NY * deno));
        /* Hairer's defaults: beta = 0, fac1 = 0.333, fac2 = 6, safe = 0.9. */
        double fac11 = pow(err, 1.0 / 8.0);
        double fac = fmax(1.0 / 6.0, fmin(1.0 / 0.333, fac11 / 0.9));
        if (!(err <= 1.0)) {
            o->h = h / fmin(1.0 / 0.333, fac11 / 0.9);
            o->rejected_last = 1;
            continue;
        }
        double hnew = h / fac;
        if (o->rejected_last && hnew > h) hnew = h;
        o->rejected_last = 0;
        rhs(c, t + h, ynew, k[12]);
        for (int s = 13; s < 16; s++) {
            for (int i = 0; i < NY; i++) {
                double acc = 0;
                for (int j = 0; j < s; j++) acc += A[s][j] * k[j][i];
                yt[i] = o->y[i] + h * acc;
            }
            rhs(c, t + C[s] * h, yt, k[s]);
        }
        for (int i = 0; i < NY; i++) {
            double ydiff = ynew[i] - o->y[i], bspl = h * k[0][i] - ydiff;
            o->y0[i] = o->y[i];
            o->r[0][i] = ydiff;
            o->r[1][i] = bspl;
            o->r[2][i] = ydiff - h * k[12][i] - bspl;
            for (int d = 0; d < 4; d++) {
                double acc = 0;
                for (int j = 0; j < 16; j++) acc += D[d][j] * k[j][i];
                o->r[3 + d][i] = h * acc;
            }
            o->y[i] = ynew[i];
            o->k1[i] = k[12][i];
        }
        o->t0 = t;
        o->step = h;
        o->t = t + h;
        o->h = hnew;
        return 0;
    }
    return 1;
}

/* The last step's dense output at t. */
static void dense(const Ode *o, double t, double *y) {
    double s = (t - o->t0) / o->step, s1 = 1.0 - s;
    for (int i = 0; i < NY; i++) {
        double acc = o->r[6][i];
        for (int j = 5; j >= 0; j--) acc = o->r[j][i] + acc * ((j % 2 == 0) ? s1 : s);
        y[i] = o->y0[i] + s * acc;
    }
}

typedef double (*EventFn)(Launch *, double, const double *);

/* Integrate until g rises through zero; the event's time and state. */
static int until(Ode *o, Launch *c, EventFn g, double t_max, double *t_event, double *y_event) {
    double g0 = g(c, o->t, o->y);
    while (o->t < t_max) {
        if (step(o, c)) return 1;
        double g1 = g(c, o->t, o->y);
        if (g0 < 0 && g1 >= 0) {
            /* Illinois on the dense output. */
            double a = o->t0, b = o->t, fa = g0, fb = g1, y[NY];
            int side = 0;
            for (int it = 0; it < 200 && b - a > 1e-15 * fmax(1.0, fabs(b)); it++) {
                double x = (a * fb - b * fa) / (fb - fa);
                if (!(x > a && x < b)) x = 0.5 * (a + b);
                dense(o, x, y);
                double fx = g(c, x, y);
                if ((fx < 0) == (fb < 0)) {
                    b = x; fb = fx;
                    if (side == -1) fa *= 0.5;
                    side = -1;
                } else {
                    a = x; fa = fx;
                    if (side == 1) fb *= 0.5;
                    side = 1;
                }
            }
            *t_event = b;
            dense(o, b, y_event);
            return 0;
        }
        g0 = g1;
    }
    return 1;
}

static double release_margin(Launch *c, double t, const double *y) {
    double beta = M_PI / 4 - y[1];
    return thrust(t) - c->m5 * GRAVITY * (sin(beta) + FRICTION * cos(beta));
}

static double free_acceleration(Launch *c, double t, const double *y) {
    double a[4];
    accelerations(c, 1, t, y, a);
    return a[2];
}

static double exit_margin(Launch *c, double t, const double *y) {
    (void)c; (void)t;
    return y[2] - RAMP_LENGTH;
}

/* The resting state before ignition (no thrust): Newton on the held accelerations. */
static void rest(Launch *c, double *y) {
    for (int i = 0; i < NY; i++) y[i] = 0.0;
    for (int it = 0; it < 50; it++) {
        double a[4], J[3][3], h = 1e-7;
        int idx[3] = {0, 1, 3};
        accelerations_at(c, 0, 0.0, y, a);
        for (int j = 0; j < 3; j++) {
            double yp[NY], ap[4];
            for (int i = 0; i < NY; i++) yp[i] = y[i];
            yp[idx[j]] += h;
            accelerations_at(c, 0, 0.0, yp, ap);
            for (int i = 0; i < 3; i++) J[i][j] = (ap[idx[i]] - a[idx[i]]) / h;
        }
        /* Solve J d = -a by Cramer's rule. */
        double r[3] = {-a[0], -a[1], -a[3]};
        double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
                     J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                     J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
        double d[3];
        for (int k = 0; k < 3; k++) {
            double m[3][3];
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) m[i][j] = (j == k) ? r[i] : J[i][j];
            d[k] = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                    m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                    m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) / det;
        }
        double change = 0;
        for (int k = 0; k < 3; k++) {
            y[idx[k]] += d[k];
            change = fmax(change, fabs(d[k]));
        }
        if (change < 1e-15) break;
    }
}

/* One launch: the release and exit times; 0 on success. */
static int launch(double m5, double rtol, double atol, double *t_release, double *t_exit,
                  long *evaluations) {
    Launch c = {m5, 0, 0};
    Ode o = {rtol, atol};
    double y[NY], t = 0.0;
    rest(&c, y);
    long at_rest = c.evaluations;
    init(&o, &c, 0.0, y);
    if (until(&o, &c, release_margin, 5.0, &t, y)) return 1;
    if (free_acceleration(&c, t, y) < 0.0) {
        init(&o, &c, t, y);
        if (until(&o, &c, free_acceleration, 5.0, &t, y)) return 1;
    }
    *t_release = t;
    c.sliding = 1;
    init(&o, &c, t, y);
    if (until(&o, &c, exit_margin, 5.0, &t, y)) return 1;
    *t_exit = t;
    *evaluations = c.evaluations - at_rest;
    return 0;
}

int main(int argc, char **argv) {
    if (argc < 4) {
        fprintf(stderr, "usage: peer LAUNCHES RTOL ATOL [OUT.csv]\n");
        return 2;
    }
    int n = atoi(argv[1]);
    double rtol = atof(argv[2]), atol = atof(argv[3]);
    FILE *out = argc > 4 ? fopen(argv[4], "w") : NULL;
    if (out) fprintf(out, "rocket_mass,release_time_s,exit_time_s\n");
    struct timespec a, b;
    clock_gettime(CLOCK_MONOTONIC, &a);
    long evaluations = 0;
    for (int i = 0; i < n; i++) {
        double m5 = 274.0 + (600.0 - 274.0) * i / (n > 1 ? n - 1 : 1), tr, te;
        long e = 0;
        if (launch(m5, rtol, atol, &tr, &te, &e)) {
            fprintf(stderr, "launch %d failed\n", i);
            return 1;
        }
        evaluations += e;
        if (out) fprintf(out, "%.17g,%.17g,%.17g\n", m5, tr, te);
    }
    clock_gettime(CLOCK_MONOTONIC, &b);
    double seconds = (b.tv_sec - a.tv_sec) + 1e-9 * (b.tv_nsec - a.tv_nsec);
    if (out) fclose(out);
    printf("RESULT peer_us_per_launch %.3f\n", seconds / n * 1e6);
    printf("RESULT peer_evaluations_per_launch %.1f\n", (double)evaluations / n);
    return 0;
}
