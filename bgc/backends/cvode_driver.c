/* bgc's native CVODE driver (see cvode_driver.h and bgc/backends/native.py).

   One call of bgc_advance integrates from the current point to the end of the run, in C:
   CVODE BDF in one-step mode with the generated analytic Jacobian, output points filled
   from CVODE's interpolant (CVodeGetDky: exact to the method's own dense output, no extra
   steps), restarts (CVodeReInit) at input breakpoints and at controller samples that change
   a discrete value, controllers run in C at their samples, root finding on the event
   guards. Samples are handled as bgc's own loop does (bgc/simulate.py): while they change
   nothing, steps pass over them and the controllers read the state at the sample from the
   interpolant; a sample that changes a discrete value is a discontinuity, so the run goes
   back to it (the rest of the step is discarded), restarts there and, until a sample
   changes nothing again, ends every step on the next sample. It returns to Python on the first root (Python fires the event), at the end, on
   a failure, a timeout, an interrupt (SIGINT caught while bgc_catch_sigint is on), when the
   log of discrete changes is full, or after t_pause (progress). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <sundials/sundials_config.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#ifdef BGC_WITH_KLU
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>
#endif

#include "cvode_driver.h"

/* ---- SIGINT: a flag the step loop reads (Python's handler cannot run inside C) ---- */
static volatile sig_atomic_t sigint_seen = 0;
static struct sigaction sigint_before;
static int sigint_installed = 0;

static void on_sigint(int sig)
{
    (void)sig;
    sigint_seen = 1;
}

void bgc_catch_sigint(int on)
{
    if (on && !sigint_installed) {
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_sigint;
        sigemptyset(&sa.sa_mask);
        sigint_seen = 0;
        if (sigaction(SIGINT, &sa, &sigint_before) == 0) sigint_installed = 1;
    } else if (!on && sigint_installed) {
        sigaction(SIGINT, &sigint_before, NULL);
        sigint_installed = 0;
    }
}

int bgc_sigint_seen(void) { return (int)sigint_seen; }

static double now_monotonic(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void say(bgc_run *r, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->message, sizeof r->message, fmt, ap);
    va_end(ap);
}

/* ---- inputs: the scenario's signals, as bgc/inputs.py evaluates them ---- */
double bgc_input_value(bgc_run *r, int i, double t)
{
    const double *d = r->in_data + r->in_off[i];
    switch (r->in_kind[i]) {
    case 0: return d[0];
    case 1: return t < d[0] ? d[1] : d[2];                              /* at, before, after */
    case 2: {                                                            /* start, stop, initial, slope */
        double tt = t < d[0] ? d[0] : t;
        if (tt > d[1]) tt = d[1];
        return d[2] + d[3] * (tt - d[0]);
    }
    case 3:                                                              /* start, before, offset, amp, w, phase */
        return t < d[0] ? d[1] : d[2] + d[3] * sin(d[4] * (t - d[0]) + d[5]);
    case 4: {                                                            /* start, period, width, base, amp */
        double rel = t - d[0];
        if (d[1] > 0 && rel >= 0) rel = fmod(rel, d[1]);
        return (rel >= 0 && rel < d[2]) ? d[3] + d[4] : d[3];
    }
    case 5: {                                                            /* count, times, values */
        int n = (int)d[0], lo = 0, hi;
        const double *tt = d + 1, *vv = d + 1 + n;
        if (t <= tt[0]) return vv[0];
        if (t >= tt[n - 1]) return vv[n - 1];
        hi = n - 1;
        while (hi - lo > 1) {                                            /* tt[lo] <= t < tt[hi] */
            int mid = (lo + hi) / 2;
            if (tt[mid] <= t) lo = mid; else hi = mid;
        }
        return vv[lo] + (vv[lo + 1] - vv[lo]) * (t - tt[lo]) / (tt[lo + 1] - tt[lo]);
    }
    case 7: return r->in_fns[(int)d[0]](t);
    default: return r->in_cb(i, t);
    }
}

static void set_inputs(bgc_run *r, double t)
{
    for (int i = 0; i < r->n_in; ++i) r->u[i] = bgc_input_value(r, i, t);
}

/* ---- CVODE callbacks ---- */
static int cv_rhs(sunrealtype t, N_Vector Y, N_Vector DY, void *data)
{
    bgc_run *r = data;
    const double *y = N_VGetArrayPointer(Y);
    double *dy = N_VGetArrayPointer(DY);
    r->nfev++;
    set_inputs(r, t);
    if (r->rhs(t, y, r->u, r->p, r->ws, dy)) {
        r->model_failed = 1;
        r->t_fail = t;
        return -1;
    }
    if (r->audit && r->apow(t, y, r->u, r->p, r->ws, dy + r->n)) {
        r->model_failed = 1;
        r->t_fail = t;
        return -1;
    }
    return 0;
}

static int cv_jac_dense(sunrealtype t, N_Vector Y, N_Vector F, SUNMatrix J, void *data,
                        N_Vector t1, N_Vector t2, N_Vector t3)
{
    bgc_run *r = data;
    const double *y = N_VGetArrayPointer(Y);
    (void)F; (void)t1; (void)t2; (void)t3;
    r->njev++;
    set_inputs(r, t);
    SUNMatZero(J);
    if (r->jac(t, y, r->u, r->p, r->ws, r->jv)) { r->model_failed = 1; r->t_fail = t; return -1; }
    for (int j = 0; j < r->n; ++j) {
        double *col = SM_COLUMN_D(J, j);
        for (int s = r->colptr[j]; s < r->colptr[j + 1]; ++s) col[r->rowind[s]] = r->jv[s];
    }
    if (r->audit && r->ajac) {
        if (r->ajac(t, y, r->u, r->p, r->ws, r->aj)) { r->model_failed = 1; r->t_fail = t; return -1; }
        for (int j = 0; j < r->n; ++j) {
            double *col = SM_COLUMN_D(J, j);
            col[r->n] = r->aj[j];
            col[r->n + 1] = r->aj[r->n + j];
        }
    }
    return 0;
}

#ifdef BGC_WITH_KLU
static int cv_jac_sparse(sunrealtype t, N_Vector Y, N_Vector F, SUNMatrix J, void *data,
                         N_Vector t1, N_Vector t2, N_Vector t3)
{
    bgc_run *r = data;
    const double *y = N_VGetArrayPointer(Y);
    sunindextype *cp = SM_INDEXPTRS_S(J), *ri = SM_INDEXVALS_S(J);
    double *v = SM_DATA_S(J);
    (void)F; (void)t1; (void)t2; (void)t3;
    r->njev++;
    set_inputs(r, t);
    for (int j = 0; j <= r->m; ++j) cp[j] = (sunindextype)r->sp_colptr[j];
    for (int s = 0; s < r->sp_nnz; ++s) { ri[s] = (sunindextype)r->sp_rowind[s]; v[s] = 0.0; }
    if (r->jac(t, y, r->u, r->p, r->ws, r->jv)) { r->model_failed = 1; r->t_fail = t; return -1; }
    for (int s = 0; s < r->jac_nnz; ++s) v[r->sp_model_slot[s]] = r->jv[s];
    if (r->audit && r->ajac) {
        if (r->ajac(t, y, r->u, r->p, r->ws, r->aj)) { r->model_failed = 1; r->t_fail = t; return -1; }
        for (int s = 0; s < 2 * r->n; ++s)
            if (r->sp_audit_slot[s] >= 0) v[r->sp_audit_slot[s]] = r->aj[s];
    }
    return 0;
}
#endif

static int cv_roots(sunrealtype t, N_Vector Y, sunrealtype *g, void *data)
{
    bgc_run *r = data;
    set_inputs(r, t);
    if (r->guards(t, N_VGetArrayPointer(Y), r->u, r->p, r->ws, g)) {
        r->model_failed = 1;
        r->t_fail = t;
        return -1;
    }
    return 0;
}

/* SUNDIALS 6 (Debian's, tested) and 7 (written from its documentation, not built here): the
   context takes a communicator in 7, and errors go to handlers on the context instead of
   CVodeSetErrHandlerFn */
#if SUNDIALS_VERSION_MAJOR >= 7
#define BGC_COMM_NULL SUN_COMM_NULL
static void cv_error(int line, const char *function, const char *file, const char *msg, SUNErrCode code,
                     void *data, SUNContext ctx)
{
    bgc_run *r = data;
    (void)line; (void)file; (void)ctx;
    if (code < 0) say(r, "%s: %s", function, msg);
}
#else
#define BGC_COMM_NULL NULL
static void cv_error(int code, const char *module, const char *function, char *msg, void *data)
{
    bgc_run *r = data;
    (void)module;
    if (code < 0) say(r, "%s: %s", function, msg);
}
#endif

#ifdef BGC_WITH_KLU
/* KLU's symbolic analysis (ordering, block structure) depends only on the pattern, which is
   fixed for a run. CVodeReInit makes CVODE initialise its linear solver again, and
   SUNLinSolInitialize_KLU would then throw the analysis away and redo it (with a full
   factorisation) at every restart: at input breakpoints, controller samples that change a
   value and events. Once analysed, a restart keeps it: the next setup refactors numerically
   with the pivot order kept, and SUNDIALS itself factors afresh when the condition estimate
   after a refactorisation is poor. */
static long long klu_analyses = 0;

static int klu_initialize_once(SUNLinearSolver S)
{
    if (SUNLinSol_KLUGetSymbolic(S) != NULL && SUNLinSol_KLUGetNumeric(S) != NULL) return 0;
    klu_analyses++;
    return SUNLinSolInitialize_KLU(S);
}
#endif

long long bgc_klu_analyses(void)
{
#ifdef BGC_WITH_KLU
    return klu_analyses;
#else
    return 0;
#endif
}

/* ---- set-up ---- */
int bgc_start(bgc_run *r, double t0, const double *y0)
{
    SUNContext ctx;
    int m = r->m;
    r->message[0] = '\0';
    r->model_failed = 0;
    r->solver_ready = 0;
    if (SUNContext_Create(BGC_COMM_NULL, &ctx)) { say(r, "SUNContext_Create failed"); return BGC_SETUP_FAIL; }
    r->ctx = ctx;
#if SUNDIALS_VERSION_MAJOR >= 7
    /* ours only: the default handler would print CVODE's messages on stderr */
    if (SUNContext_ClearErrHandlers(ctx) || SUNContext_PushErrHandler(ctx, cv_error, r)) {
        say(r, "SUNContext_PushErrHandler failed");
        return BGC_SETUP_FAIL;
    }
#endif
    r->yv = N_VNew_Serial(m, ctx);
    r->ov = N_VMake_Serial(m, r->y, ctx);   /* a view: fill_outputs points it at Y's columns */
    r->ys = malloc(sizeof(double) * (size_t)m);
    r->sv = r->ys ? N_VMake_Serial(m, r->ys, ctx) : NULL;   /* the state at a sample inside a step */
    r->jv = malloc(sizeof(double) * (size_t)(r->jac_nnz > 0 ? r->jac_nnz : 1));
    r->aj = malloc(sizeof(double) * (size_t)(2 * r->n > 0 ? 2 * r->n : 1));
    r->mem = CVodeCreate(CV_BDF, ctx);
    if (!r->yv || !r->ov || !r->sv || !r->jv || !r->aj || !r->mem) { say(r, "out of memory"); return BGC_SETUP_FAIL; }
    memcpy(N_VGetArrayPointer(r->yv), y0, sizeof(double) * (size_t)m);
    N_Vector atol = N_VNew_Serial(m, ctx);
    memcpy(N_VGetArrayPointer(atol), r->atol, sizeof(double) * (size_t)m);
    int bad = CVodeInit(r->mem, cv_rhs, t0, r->yv)
        || CVodeSetUserData(r->mem, r)
#if SUNDIALS_VERSION_MAJOR < 7
        || CVodeSetErrHandlerFn(r->mem, cv_error, r)
#endif
        || CVodeSVtolerances(r->mem, r->rtol, atol)
        || CVodeSetMaxNumSteps(r->mem, -1);              /* one-step mode: the caller bounds the run */
    N_VDestroy(atol);
    if (!bad && r->max_step > 0) bad = CVodeSetMaxStep(r->mem, r->max_step);
#ifdef BGC_WITH_KLU
    if (!bad && r->sparse) {
        r->A = SUNSparseMatrix(m, m, r->sp_nnz, CSC_MAT, ctx);
        r->LS = r->A ? SUNLinSol_KLU(r->yv, r->A, ctx) : NULL;
        if (r->LS) ((SUNLinearSolver)r->LS)->ops->initialize = klu_initialize_once;
    } else
#endif
    if (!bad) {
        r->A = SUNDenseMatrix(m, m, ctx);
        r->LS = r->A ? SUNLinSol_Dense(r->yv, r->A, ctx) : NULL;
    }
    if (!bad) bad = !r->LS || CVodeSetLinearSolver(r->mem, r->LS, r->A);
    if (!bad && r->use_jac) {
#ifdef BGC_WITH_KLU
        bad = CVodeSetJacFn(r->mem, r->sparse ? cv_jac_sparse : cv_jac_dense);
#else
        bad = CVodeSetJacFn(r->mem, cv_jac_dense);
#endif
    }
    if (!bad && r->n_ev > 0) {
        bad = CVodeRootInit(r->mem, r->n_ev, cv_roots)
            || CVodeSetRootDirection(r->mem, (int *)r->ev_dir)
            || CVodeSetNoInactiveRootWarn(r->mem);
    }
    if (bad) {
        if (!r->message[0]) say(r, "setting up CVODE failed");
        return BGC_SETUP_FAIL;
    }
    r->t = t0;
    memcpy(r->y, y0, sizeof(double) * (size_t)m);
    r->ib = r->is = 0;
    r->solver_ready = 1;
    return 0;
}

int bgc_restart(bgc_run *r, double t, const double *y)
{
    memcpy(N_VGetArrayPointer(r->yv), y, sizeof(double) * (size_t)r->m);
    memcpy(r->y, y, sizeof(double) * (size_t)r->m);
    r->t = t;
    r->nrestarts++;
    return CVodeReInit(r->mem, t, r->yv) ? BGC_SETUP_FAIL : 0;
}

void bgc_free(bgc_run *r)
{
    if (r->mem) CVodeFree(&r->mem);
    if (r->LS) SUNLinSolFree(r->LS);
    if (r->A) SUNMatDestroy(r->A);
    if (r->yv) N_VDestroy(r->yv);
    if (r->ov) N_VDestroy(r->ov);
    if (r->sv) N_VDestroy(r->sv);
    if (r->ctx) { SUNContext ctx = r->ctx; SUNContext_Free(&ctx); }
    free(r->jv);
    free(r->aj);
    free(r->ys);
    r->mem = r->LS = r->A = r->yv = r->ov = r->sv = r->ctx = NULL;
    r->jv = r->aj = r->ys = NULL;
    r->solver_ready = 0;
}

/* ---- the run ---- */
static double tiny_at(double t) { return 1e-12 * (fabs(t) > 1.0 ? fabs(t) : 1.0); }

/* output points up to t (the point just reached, y), from CVODE's interpolant */
static int fill_outputs(bgc_run *r, double t, const double *y)
{
    double tiny = tiny_at(t);
    while (r->k < r->n_out && r->t_out[r->k] <= t + tiny) {
        double *col = r->Y + (size_t)r->k * (size_t)r->m;
        if (fabs(r->t_out[r->k] - t) <= tiny) {
            memcpy(col, y, sizeof(double) * (size_t)r->m);
        } else {
            int flag;
            N_VSetArrayPointer(col, (N_Vector)r->ov);
            flag = CVodeGetDky(r->mem, r->t_out[r->k], 0, (N_Vector)r->ov);
            if (flag) return flag;
        }
        r->k++;
    }
    return 0;
}

static int all_finite(const double *y, int m)
{
    for (int i = 0; i < m; ++i)
        if (!isfinite(y[i])) return 0;
    return 1;
}

/* the controllers due at sample s, all from the values before it; 1 if a discrete value changed */
static int run_sample(bgc_run *r, int s, double t, const double *y)
{
    int changed = 0, off = 0;
    set_inputs(r, t);
    for (int c = r->samp_ptr[s]; c < r->samp_ptr[s + 1]; ++c) {
        int k = r->samp_ctrl[c];
        if (r->update(k, t, y, r->u, r->p, r->ws, r->ctrl_buf + off)) return -1;
        if (!all_finite(r->ctrl_buf + off, r->ctrl_count[k])) return -2;
        off += r->ctrl_count[k];
    }
    off = 0;
    for (int c = r->samp_ptr[s]; c < r->samp_ptr[s + 1]; ++c) {
        int k = r->samp_ctrl[c];
        for (int j = 0; j < r->ctrl_count[k]; ++j) {
            int target = r->ctrl_targets[r->ctrl_start[k] + j] - r->n - (r->n_in);
            double v = r->ctrl_buf[off + j];
            if (target >= 0 && target < r->n_disc && r->u[r->n_in + target] != v) {
                r->u[r->n_in + target] = v;
                changed = 1;
            }
        }
        off += r->ctrl_count[k];
    }
    if (changed) {
        double *row = r->log + (size_t)r->log_len * (size_t)(1 + r->n_disc);
        row[0] = t;
        memcpy(row + 1, r->u + r->n_in, sizeof(double) * (size_t)r->n_disc);
        r->log_len++;
    }
    return changed;
}

int bgc_advance(bgc_run *r)
{
    N_Vector yv = r->yv;
    double t_end = r->t_out[r->n_out - 1];
    double t = r->t;
    r->message[0] = '\0';
    for (;;) {
        double tiny = tiny_at(t);
        int discontinuity = 0;
        /* samples due now (after an event at their instant, or at the start) */
        while (r->is < r->n_samp && r->samp[r->is] <= t + tiny) {
            if (r->log_len >= r->log_cap) return BGC_LOG_FULL;
            int c = run_sample(r, r->is, t, N_VGetArrayPointer(yv));
            if (c < 0) {
                r->t_fail = r->t = t;
                say(r, c == -1 ? "ArithmeticError: a nonlinear algebraic loop did not converge"
                               : "ValueError: a controller produced a value that is not finite");
                return BGC_CTRL_FAIL;
            }
            discontinuity |= c;
            r->tracking = c;
            r->is++;
        }
        while (r->ib < r->n_bp && r->bp[r->ib] <= t + tiny) {
            discontinuity = 1;
            r->ib++;
        }
        if (discontinuity) {
            if (CVodeReInit(r->mem, t, yv)) return BGC_FAIL;
            r->nrestarts++;
        }
        if (t >= t_end - tiny_at(t_end)) {
            r->t = t_end;
            memcpy(r->y, N_VGetArrayPointer(yv), sizeof(double) * (size_t)r->m);
            return BGC_END;
        }
        double t_stop = t_end;
        if (r->ib < r->n_bp && r->bp[r->ib] < t_stop) t_stop = r->bp[r->ib];
        if (r->tracking && r->is < r->n_samp && r->samp[r->is] < t_stop) t_stop = r->samp[r->is];
        CVodeSetStopTime(r->mem, t_stop);
        for (;;) {
            double tret;
            int flag;
            if (sigint_seen) { r->t = t; return BGC_INTERRUPT; }
            if (r->log_len >= r->log_cap) { r->t = t; return BGC_LOG_FULL; }
            flag = CVode(r->mem, t_stop, yv, &tret, CV_ONE_STEP);
            r->nsteps++;
            if (flag < 0) {
                memcpy(r->y, N_VGetArrayPointer(yv), sizeof(double) * (size_t)r->m);
                r->t = t;
                if (r->model_failed) {
                    say(r, "a nonlinear algebraic loop did not converge at t = %.9g", r->t_fail);
                    return BGC_MODEL_FAIL;
                }
                CVodeGetCurrentTime(r->mem, &r->t_fail);
                if (!r->message[0]) say(r, "CVODE returned %d", flag);
                return BGC_FAIL;
            }
            t = tret;
            if (!all_finite(N_VGetArrayPointer(yv), r->m)) {
                r->t = r->t_fail = t;
                memcpy(r->y, N_VGetArrayPointer(yv), sizeof(double) * (size_t)r->m);
                return BGC_NONFINITE;
            }
            /* samples inside the step (before its end, and before a root it found) */
            int back = 0;
            while (r->is < r->n_samp && r->samp[r->is] < t - tiny_at(t)) {
                double ts = r->samp[r->is];
                int c;
                if (CVodeGetDky(r->mem, ts, 0, (N_Vector)r->sv)) {
                    say(r, "CVodeGetDky failed at t = %.9g", ts);
                    return BGC_FAIL;
                }
                c = run_sample(r, r->is, ts, r->ys);
                if (c < 0) {
                    r->t_fail = r->t = ts;
                    memcpy(r->y, r->ys, sizeof(double) * (size_t)r->m);
                    say(r, c == -1 ? "ArithmeticError: a nonlinear algebraic loop did not converge"
                                   : "ValueError: a controller produced a value that is not finite");
                    return BGC_CTRL_FAIL;
                }
                r->is++;
                if (c) {   /* a discontinuity at ts: what the step computed after it is void */
                    if (fill_outputs(r, ts, r->ys)) { say(r, "CVodeGetDky failed before t = %.9g", ts); return BGC_FAIL; }
                    memcpy(N_VGetArrayPointer(yv), r->ys, sizeof(double) * (size_t)r->m);
                    if (CVodeReInit(r->mem, ts, yv)) return BGC_FAIL;
                    r->nrestarts++;
                    r->tracking = 1;
                    t = ts;
                    back = 1;
                    break;
                }
            }
            if (back) break;
            if (fill_outputs(r, t, N_VGetArrayPointer(yv))) { say(r, "CVodeGetDky failed at t = %.9g", t); return BGC_FAIL; }
            if (flag == CV_ROOT_RETURN) {
                r->t = t;
                memcpy(r->y, N_VGetArrayPointer(yv), sizeof(double) * (size_t)r->m);
                CVodeGetRootInfo(r->mem, r->roots);
                return BGC_ROOT;
            }
            if (flag == CV_TSTOP_RETURN || t >= t_stop - tiny_at(t_stop)) { t = t_stop; break; }
            if (r->deadline < INFINITY && now_monotonic() > r->deadline) {
                r->t = t;
                memcpy(r->y, N_VGetArrayPointer(yv), sizeof(double) * (size_t)r->m);
                return BGC_TIMEOUT;
            }
            if (t >= r->t_pause) {
                r->t = t;
                memcpy(r->y, N_VGetArrayPointer(yv), sizeof(double) * (size_t)r->m);
                return BGC_PAUSE;
            }
        }
        r->t = t;
        if (r->deadline < INFINITY && now_monotonic() > r->deadline) {
            memcpy(r->y, N_VGetArrayPointer(yv), sizeof(double) * (size_t)r->m);
            return BGC_TIMEOUT;
        }
    }
}


/* ---- recorded variables over the output grid (after the run) ---- */
int bgc_eval_grid(bgc_fn f, int k, const double *t, const double *X, int nx, const double *U, int nu,
                  const double *p, double *ws, const int *pick, int n_pick, double *x, double *u,
                  double *row, double *out)
{
    for (int j = 0; j < k; ++j) {
        for (int i = 0; i < nx; ++i) x[i] = X[(size_t)i * (size_t)k + (size_t)j];
        for (int i = 0; i < nu; ++i) u[i] = U[(size_t)i * (size_t)k + (size_t)j];
        if (f(t[j], x, u, p, ws, row)) return j + 1;
        for (int s = 0; s < n_pick; ++s) out[(size_t)s * (size_t)k + (size_t)j] = row[pick[s]];
    }
    return 0;
}
