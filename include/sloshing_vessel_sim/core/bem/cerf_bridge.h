/* Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause. */
/**
 * @file
 * Plain-C bridge to libcerf's complex Dawson function.
 *
 * libcerf declares `double _Complex cdawson(double _Complex)` with C99 complex types, which are
 * not valid C++ under -Wpedantic. This bridge is compiled as C and passes real and imaginary
 * parts separately, so C++ code only sees doubles (transient_green_function.cpp wraps it in
 * std::complex<double>).
 */
#ifndef SLOSHING_VESSEL_SIM_CORE_BEM_CERF_BRIDGE_H_
#define SLOSHING_VESSEL_SIM_CORE_BEM_CERF_BRIDGE_H_

#ifdef __cplusplus
extern "C" {
#endif

/**
 * D(z) = sqrt(pi)/2 exp(-z^2) erfi(z), the complex Dawson function (libcerf cdawson).
 * @param re, im     real and imaginary part of z
 * @param out_re, out_im  real and imaginary part of D(z); must not be null
 */
void svs_cdawson(double re, double im, double* out_re, double* out_im);

#ifdef __cplusplus
}
#endif

#endif /* SLOSHING_VESSEL_SIM_CORE_BEM_CERF_BRIDGE_H_ */
