/*
 * fft_planner.h - the one lock around FFTW's planner, which is not
 * thread-safe (executing plans is).  Every core file that makes or destroys
 * FFTW plans holds it while doing so.
 */
#ifndef BS_FFT_PLANNER_H
#define BS_FFT_PLANNER_H

#include <complex.h> /* before fftw3.h: fftw_complex is then double complex */
#include <fftw3.h>

void bs_fft_planner_lock(void);
void bs_fft_planner_unlock(void);

/*
 * The core's plans, all FFTW_ESTIMATE, taken from wisdom when it holds
 * them and planned afresh otherwise (which bs_fft_wisdom_grew then tells).
 * Call with the planner lock held.  NULL when FFTW cannot plan.
 */
fftw_plan bs_fft_plan_r2c(int n, double *in, fftw_complex *out);
fftw_plan bs_fft_plan_backward(int n, fftw_complex *in, fftw_complex *out);

#endif /* BS_FFT_PLANNER_H */
