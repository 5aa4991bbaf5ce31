/* bgc's native CVODE driver: one run of a generated model, integrated in C.
   The caller (bgc/backends/native.py) fills the model, schedule and output fields; the
   driver owns the fields after "internals". This header is also cffi's declaration of
   the interface (preprocessor lines are dropped), so it uses plain C types only. */
typedef int (*bgc_fn)(double t, const double *x, const double *u, const double *p, double *ws, double *out);
typedef int (*bgc_kfn)(int k, double t, const double *x, const double *u, const double *p, double *ws,
                       double *out);
typedef double (*bgc_input_cb)(int i, double t);
typedef double (*bgc_scalar_fn)(double t);

typedef struct bgc_run {
    /* model: n states, m = n (+ 2 audit integrals), n_in inputs then n_disc discrete values in u */
    int n, m, n_in, n_disc, n_ev, audit, use_jac, sparse;
    bgc_fn rhs, jac, apow, ajac, guards;
    bgc_kfn update;
    const int *colptr, *rowind;   /* the model's CSC Jacobian pattern (n + 1, jac_nnz) */
    int jac_nnz;
    double *u, *p, *ws;
    /* sparse linear solver: the pattern of the whole m x m matrix, diagonal included, and
       where each model entry (jac_nnz) and each audit entry (2 n, -1: none) goes in it */
    int sp_nnz;
    const long long *sp_colptr, *sp_rowind;
    const int *sp_model_slot, *sp_audit_slot;
    /* inputs: kind per input (0 constant, 1 step, 2 ramp, 3 sine, 4 pulse, 5 table,
       6 Python callback, 7 compiled expression in_fns[data[0]]), its parameters at
       in_data + in_off[i] */
    const int *in_kind, *in_off;
    const double *in_data;
    bgc_input_cb in_cb;
    bgc_scalar_fn *in_fns;
    /* solver settings */
    double rtol;
    const double *atol;           /* m */
    double max_step;              /* 0: none */
    const int *ev_dir;            /* n_ev: +1 rising, -1 falling, 0 both */
    /* schedule after t0, sorted: input breakpoints (restart there) and controller samples
       (samp_ctrl[samp_ptr[s] .. samp_ptr[s + 1]) are the controllers due at samp[s]) */
    int n_bp;
    const double *bp;
    int n_samp;
    const double *samp;
    const int *samp_ptr, *samp_ctrl;
    const int *ctrl_start, *ctrl_count, *ctrl_targets;  /* targets: indices into [x; u] */
    double *ctrl_buf;             /* at least the total number of controller targets */
    /* output grid: Y holds column k (m values) at Y + k m */
    int n_out;
    const double *t_out;
    double *Y;
    int k;
    /* log of discrete changes made by controllers: log_len rows of (t, d[n_disc]) */
    int log_cap, log_len;
    double *log;
    /* return after the first step that reaches t_pause (progress reports); +inf: never */
    double t_pause;
    /* CLOCK_MONOTONIC seconds after which the run stops (+inf: none) */
    double deadline;
    /* results: the point reached, roots found (nonzero: that guard crossed) */
    double t;
    double *y;
    int *roots;
    long long nfev, njev, nsteps, nrestarts;
    double t_fail;
    char message[512];
    /* 1 while samples change discrete values: every step then ends on the next sample;
       0 while they do not: steps pass over samples (the caller sets it after t0's sample) */
    int tracking;
    /* internals */
    int ib, is, model_failed, solver_ready;
    void *mem, *ctx, *yv, *A, *LS, *ov, *sv;
    double *jv, *aj, *ys;
} bgc_run;

/* statuses of bgc_advance */
enum { BGC_END = 0, BGC_ROOT = 1, BGC_PAUSE = 2, BGC_LOG_FULL = 3,
       BGC_FAIL = -1, BGC_MODEL_FAIL = -2, BGC_NONFINITE = -3, BGC_TIMEOUT = -4, BGC_INTERRUPT = -5,
       BGC_CTRL_FAIL = -6, BGC_SETUP_FAIL = -7 };

int bgc_start(bgc_run *r, double t0, const double *y0);
int bgc_restart(bgc_run *r, double t, const double *y);
int bgc_advance(bgc_run *r);
void bgc_free(bgc_run *r);
double bgc_input_value(bgc_run *r, int i, double t);
void bgc_catch_sigint(int on);
int bgc_sigint_seen(void);
/* how many times KLU analysed a pattern in this process (once per run: restarts keep it) */
long long bgc_klu_analyses(void);
/* f (signals, energies or powers) at each of the k grid points, states X (nx rows of k) and
   inputs U (nu rows of k): row s of out (k values) is output pick[s]; x, u, row: scratch of
   nx, nu and f's output size. 0, or 1 + the first point where f failed. */
int bgc_eval_grid(bgc_fn f, int k, const double *t, const double *X, int nx, const double *U, int nu,
                  const double *p, double *ws, const int *pick, int n_pick, double *x, double *u,
                  double *row, double *out);
