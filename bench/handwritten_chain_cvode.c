/* Hand-written chain of N mass-spring-damper cells (bench/compile_scaling.py's chain_model:
   m = 1 kg, k = 1000 N/m, c = 2 N*s/m; the first cell's spring holds on the ground, a force
   pushes the last mass) with SUNDIALS CVODE (BDF, analytic sparse Jacobian, KLU): the chain
   baseline of bench/c_backend.py. The same run as its chain scenario: force 10 N from t = 0,
   10 s, rtol 1e-6, atol 1e-9, output every 10 ms (1001 points, every state stored).
   Usage: handwritten_chain_cvode [N]; prints its CPU time in seconds, the number of steps
   and the last mass's momentum at the end. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

static const double m = 1.0, k = 1000.0, c = 2.0, force = 10.0;
static int N;

/* x = (q_1, p_1, ..., q_N, p_N): spring i between mass i-1 (ground for i = 1) and mass i */
static int rhs(sunrealtype t, N_Vector X, N_Vector DX, void *data)
{
    const double *x = N_VGetArrayPointer(X);
    double *dx = N_VGetArrayPointer(DX);
    (void)t; (void)data;
    for (int i = 0; i < N; ++i) {
        double v_prev = i ? x[2 * i - 1] / m : 0.0, v = x[2 * i + 1] / m;
        double f = k * x[2 * i] + c * (v_prev - v);
        double f_next = i + 1 < N ? k * x[2 * i + 2] + c * (v - x[2 * i + 3] / m) : -force;
        dx[2 * i] = v_prev - v;
        dx[2 * i + 1] = f - f_next;
    }
    return 0;
}

/* CSC, column by column: d/dq_i touches rows q_i.. only through f_i (rows p_{i-1}, p_i);
   d/dp_i touches q_i, q_{i+1}, p_{i-1}, p_i, p_{i+1} */
static int jac(sunrealtype t, N_Vector X, N_Vector F, SUNMatrix J, void *data, N_Vector a, N_Vector b, N_Vector cc)
{
    sunindextype *cp = SM_INDEXPTRS_S(J), *ri = SM_INDEXVALS_S(J);
    double *v = SM_DATA_S(J);
    int s = 0;
    (void)t; (void)X; (void)F; (void)data; (void)a; (void)b; (void)cc;
    for (int i = 0; i < N; ++i) {
        /* column q_i: f_i = k q_i + ... enters dp_{i-1} (as -f_i) and dp_i (as +f_i); q_i itself: diagonal 0 */
        cp[2 * i] = s;
        if (i) { ri[s] = 2 * i - 1; v[s++] = -k; }
        ri[s] = 2 * i; v[s++] = 0.0;
        ri[s] = 2 * i + 1; v[s++] = k;
        /* column p_i: v_i = p_i / m */
        cp[2 * i + 1] = s;
        if (i) { ri[s] = 2 * i - 1; v[s++] = c / m; }                 /* dp_{i-1}: -f_i, f_i has -c v_i */
        ri[s] = 2 * i; v[s++] = -1 / m;                               /* dq_i */
        ri[s] = 2 * i + 1; v[s++] = -c / m - (i + 1 < N ? c / m : 0); /* dp_i: f_i - f_{i+1} */
        if (i + 1 < N) {
            ri[s] = 2 * i + 2; v[s++] = 1 / m;                        /* dq_{i+1} */
            ri[s] = 2 * i + 3; v[s++] = c / m;                        /* dp_{i+1}: f_{i+1} has +c v_i */
        }
    }
    cp[2 * N] = s;
    return 0;
}

int main(int argc, char **argv)
{
    N = argc > 1 ? atoi(argv[1]) : 100;
    int n = 2 * N, n_out = 1001;
    double *out = malloc(sizeof(double) * (size_t)n * (size_t)n_out);
    clock_t c0 = clock();
    SUNContext ctx;
    SUNContext_Create(NULL, &ctx);
    N_Vector y = N_VNew_Serial(n, ctx);
    N_VConst(0.0, y);
    void *mem = CVodeCreate(CV_BDF, ctx);
    CVodeInit(mem, rhs, 0.0, y);
    CVodeSStolerances(mem, 1e-6, 1e-9);
    SUNMatrix A = SUNSparseMatrix(n, n, 8 * (sunindextype)N, CSC_MAT, ctx);
    SUNLinearSolver LS = SUNLinSol_KLU(y, A, ctx);
    CVodeSetLinearSolver(mem, LS, A);
    CVodeSetJacFn(mem, jac);
    CVodeSetMaxNumSteps(mem, 100000);
    CVodeSetStopTime(mem, 10.0);
    double t = 0.0;
    for (int i = 0; i < n; ++i) out[i] = 0.0;
    for (int j = 1; j < n_out; ++j) {
        if (CVode(mem, 0.01 * j, y, &t, CV_NORMAL) < 0) { fprintf(stderr, "CVODE failed\n"); return 1; }
        for (int i = 0; i < n; ++i) out[(size_t)j * (size_t)n + (size_t)i] = NV_Ith_S(y, i);
    }
    double cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
    long steps;
    CVodeGetNumSteps(mem, &steps);
    printf("%.6f %ld %.10g\n", cpu, steps, out[(size_t)(n_out - 1) * (size_t)n + (size_t)(n - 1)]);
    N_VDestroy(y); SUNMatDestroy(A); SUNLinSolFree(LS); CVodeFree(&mem); SUNContext_Free(&ctx);
    free(out);
    return 0;
}
