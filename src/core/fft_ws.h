/*
 * fft_ws.h - two buffers of an FFT workspace that the core's own analysis
 * borrows (private to the core), so that it allocates nothing per signal.
 */
#ifndef BS_FFT_WS_H
#define BS_FFT_WS_H

#include "bearingsim/spectrum.h"

/*
 * The transform's input, n doubles.  A signal written here may be passed
 * as the x of bs_amplitude_spectrum(_windowed), which then works in place;
 * any other call on ws overwrites it.
 */
double *bs_fft_ws_input(bs_fft_ws *ws);

/* n doubles that no function of ws reads or writes: the caller's. */
double *bs_fft_ws_scratch(bs_fft_ws *ws);

#endif /* BS_FFT_WS_H */
