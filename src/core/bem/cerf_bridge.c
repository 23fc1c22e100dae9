/* Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause. */
/* Compiled as C (C11): see cerf_bridge.h for why this file exists. */
#include "sloshing_vessel_sim/core/bem/cerf_bridge.h"

#include <cerf.h>
#include <complex.h>

void svs_cdawson(double re, double im, double* out_re, double* out_im) {
  /* CMPLX builds the value without evaluating re + im*I, which would turn an infinite part
     into NaN (C11 7.3.9.3). */
  const double _Complex d = cdawson(CMPLX(re, im));
  *out_re = creal(d);
  *out_im = cimag(d);
}
