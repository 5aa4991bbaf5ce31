/* Hand-written quarter car (models/quarter_car.yaml, parameters of section 2.2.4) with
   SUNDIALS CVODE (BDF, dense direct solver, analytic Jacobian): the baseline of
   bench/c_backend.py. The same scenario as models/quarter_car_bump.yaml over 10 s:
   road velocity 0.5 m/s for 0.05 s from t = 0.1 s, rtol 1e-8, atol 1e-10, output every
   1 ms, restarts at the two input breakpoints. Prints its CPU time in seconds and the
   final body momentum. */
#include <stdio.h>
#include <time.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

static const double ms = 240, mu = 36, ks = 16000, cs = 980, kt = 160000;

static double v_road(double t) { return (t >= 0.1 && t < 0.15) ? 0.5 : 0.0; }

/* x = (tyre.q, wheel.p, spring.q, body.p) */
static int rhs(sunrealtype t, N_Vector X, N_Vector DX, void *data)
{
    double *x = N_VGetArrayPointer(X), *dx = N_VGetArrayPointer(DX);
    double vw = x[1] / mu, vb = x[3] / ms;
    double fs = ks * x[2] + cs * (vw - vb);
    (void)data;
    dx[0] = v_road(t) - vw;
    dx[1] = kt * x[0] - fs;
    dx[2] = vw - vb;
    dx[3] = fs;
    return 0;
}

static int jac(sunrealtype t, N_Vector X, N_Vector F, SUNMatrix J, void *data, N_Vector a, N_Vector b, N_Vector c)
{
    (void)t; (void)X; (void)F; (void)data; (void)a; (void)b; (void)c;
    SM_ELEMENT_D(J, 0, 1) = -1 / mu;
    SM_ELEMENT_D(J, 1, 0) = kt;  SM_ELEMENT_D(J, 1, 1) = -cs / mu; SM_ELEMENT_D(J, 1, 2) = -ks; SM_ELEMENT_D(J, 1, 3) = cs / ms;
    SM_ELEMENT_D(J, 2, 1) = 1 / mu; SM_ELEMENT_D(J, 2, 3) = -1 / ms;
    SM_ELEMENT_D(J, 3, 1) = cs / mu; SM_ELEMENT_D(J, 3, 2) = ks; SM_ELEMENT_D(J, 3, 3) = -cs / ms;
    return 0;
}

int main(void)
{
    static double out[10001][4];
    const double cuts[] = {0.1, 0.15, 10.0};
    clock_t c0 = clock();
    SUNContext ctx;
    SUNContext_Create(NULL, &ctx);
    N_Vector y = N_VNew_Serial(4, ctx);
    N_VConst(0.0, y);
    void *mem = CVodeCreate(CV_BDF, ctx);
    CVodeInit(mem, rhs, 0.0, y);
    CVodeSStolerances(mem, 1e-8, 1e-10);
    SUNMatrix A = SUNDenseMatrix(4, 4, ctx);
    SUNLinearSolver LS = SUNLinSol_Dense(y, A, ctx);
    CVodeSetLinearSolver(mem, LS, A);
    CVodeSetJacFn(mem, jac);
    CVodeSetMaxNumSteps(mem, 100000);
    double t = 0.0;
    int k = 1;
    for (int i = 0; i < 4; ++i) out[0][i] = 0.0;
    for (int s = 0; s < 3; ++s) {
        CVodeSetStopTime(mem, cuts[s]);
        while (k <= 10000 && 0.001 * k <= cuts[s] + 1e-12) {
            if (CVode(mem, 0.001 * k, y, &t, CV_NORMAL) < 0) { fprintf(stderr, "CVODE failed\n"); return 1; }
            for (int i = 0; i < 4; ++i) out[k][i] = NV_Ith_S(y, i);
            ++k;
        }
        if (s < 2) {
            if (t < cuts[s]) CVode(mem, cuts[s], y, &t, CV_NORMAL);
            CVodeReInit(mem, cuts[s], y);
        }
    }
    double cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
    printf("%.6f %.10g\n", cpu, out[10000][3]);
    N_VDestroy(y); SUNMatDestroy(A); SUNLinSolFree(LS); CVodeFree(&mem); SUNContext_Free(&ctx);
    return 0;
}
