// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/diagnostics/record_statistics.hpp"

#include <Eigen/Cholesky>
#include <unsupported/Eigen/FFT>
#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

#include "sloshing_vessel_sim/core/common/constants.hpp"

namespace svs {

double RecordStatistics::significant_height() const { return 4.0 * std::sqrt(variance); }

RecordStatistics computeRecordStatistics(const std::vector<double>& x, double dt_s) {
  RecordStatistics s;
  s.samples = x.size();
  if (x.empty()) return s;
  double sum = 0;
  for (double v : x) sum += v;
  s.mean = sum / static_cast<double>(x.size());
  double ss = 0;
  for (double v : x) ss += (v - s.mean) * (v - s.mean);
  s.variance = x.size() > 1 ? ss / static_cast<double>(x.size() - 1) : 0.0;
  const auto mm = std::minmax_element(x.begin(), x.end());
  s.min = *mm.first;
  s.max = *mm.second;
  // Up-crossing instants by linear interpolation between samples.
  double first = 0, last = 0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double a = x[i - 1] - s.mean, b = x[i] - s.mean;
    if (a < 0 && b >= 0) {
      const double t = (static_cast<double>(i - 1) + a / (a - b)) * dt_s;
      if (s.upcrossings == 0) first = t;
      last = t;
      ++s.upcrossings;
    }
  }
  if (s.upcrossings >= 2)
    s.zero_upcrossing_period_s = (last - first) / static_cast<double>(s.upcrossings - 1);
  return s;
}


SpectralMoments WelchSpectrum::moments() const {
  SpectralMoments m;
  const std::size_t n = density.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double c = (k == 0 || k + 1 == n) ? 0.5 * d_omega : d_omega;
    m.m0 += c * density[k];
    m.m1 += c * omega[k] * density[k];
    m.m2 += c * omega[k] * omega[k] * density[k];
  }
  return m;
}

std::size_t WelchSpectrum::peakIndex() const {
  std::size_t best = 0;
  for (std::size_t k = 1; k < density.size(); ++k)
    if (best == 0 || density[k] > density[best]) best = k;
  return best;
}

std::size_t welchDefaultSegmentLength(std::size_t samples) {
  return std::min<std::size_t>(2 * (samples / 9), 4096);
}

WelchSpectrum welchSpectrum(const std::vector<double>& x, double dt_s,
                            std::size_t segment_length) {
  const std::size_t n = x.size();
  const std::size_t L = segment_length ? segment_length : welchDefaultSegmentLength(n);
  if (!(dt_s > 0) || !std::isfinite(dt_s))
    throw std::invalid_argument("welchSpectrum: the sample interval must be > 0");
  if (segment_length == 0 && L < 8)
    throw std::invalid_argument("welchSpectrum: " + std::to_string(n) +
                                " samples are too few for 8 segments (need >= 36)");
  if (L < 4 || L % 2 != 0 || L > n)
    throw std::invalid_argument("welchSpectrum: segment length " + std::to_string(L) +
                                " must be even and in [4, " + std::to_string(n) + "]");
  const std::size_t hop = L / 2, bins = L / 2 + 1;
  WelchSpectrum s;
  s.segment_length = L;
  s.segments = (n - L) / hop + 1;
  s.d_omega = kTwoPi / (static_cast<double>(L) * dt_s);
  std::vector<double> w(L), y(L), power(bins, 0.0);
  double w2 = 0;
  for (std::size_t j = 0; j < L; ++j) {
    w[j] = 0.5 - 0.5 * std::cos(kTwoPi * static_cast<double>(j) / static_cast<double>(L));
    w2 += w[j] * w[j];
  }
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);  // bins 0 … L/2 of the real segment
  std::vector<std::complex<double>> spectrum;
  for (std::size_t seg = 0; seg < s.segments; ++seg) {
    const double* xs = x.data() + seg * hop;
    double mean = 0;
    for (std::size_t j = 0; j < L; ++j) mean += xs[j];
    mean /= static_cast<double>(L);
    for (std::size_t j = 0; j < L; ++j) y[j] = w[j] * (xs[j] - mean);
    fft.fwd(spectrum, y);
    for (std::size_t k = 0; k < bins; ++k) power[k] += std::norm(spectrum[k]);
  }
  const double scale = dt_s / (0.5 * kTwoPi * w2 * static_cast<double>(s.segments));
  s.omega.resize(bins);
  s.density.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) {
    s.omega[k] = static_cast<double>(k) * s.d_omega;
    s.density[k] = scale * power[k];
  }
  return s;
}

HarmonicAnalysis::HarmonicAnalysis(const std::vector<double>& t, double omega, int poly) {
  const int ns = static_cast<int>(t.size()), nb = poly + 3;
  if (poly < 0 || ns < nb || !(omega > 0))
    throw std::invalid_argument("HarmonicAnalysis: needs omega > 0 and at least " +
                                std::to_string(nb) + " samples, got " + std::to_string(ns));
  const double tc = 0.5 * (t.front() + t.back());
  const double span = t.back() > t.front() ? t.back() - t.front() : 1.0;
  Eigen::MatrixXd d(ns, nb);
  for (int s = 0; s < ns; ++s) {
    const double tau = (t[static_cast<std::size_t>(s)] - tc) / span;
    double pw = 1.0;
    for (int p = 0; p <= poly; ++p, pw *= tau) d(s, p) = pw;
    d(s, poly + 1) = std::cos(omega * t[static_cast<std::size_t>(s)]);
    d(s, poly + 2) = std::sin(omega * t[static_cast<std::size_t>(s)]);
  }
  // Rows poly+1, poly+2 of the pseudo-inverse give A, B of A cos + B sin = Re[(A − iB) e^{iωt}].
  // Normal equations (nb × nb, τ scaled to [−½, ½] keeps them well conditioned).
  const Eigen::MatrixXd pinv = (d.transpose() * d).ldlt().solve(d.transpose());
  weights_.resize(static_cast<std::size_t>(ns));
  for (int s = 0; s < ns; ++s)
    weights_[static_cast<std::size_t>(s)] = {pinv(poly + 1, s), -pinv(poly + 2, s)};
}

std::complex<double> HarmonicAnalysis::amplitude(const std::vector<double>& y) const {
  return amplitude(Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size())));
}

std::complex<double> HarmonicAnalysis::amplitude(const Eigen::Ref<const Eigen::VectorXd>& y) const {
  if (static_cast<std::size_t>(y.size()) != weights_.size())
    throw std::invalid_argument("HarmonicAnalysis: " + std::to_string(y.size()) +
                                " values for " + std::to_string(weights_.size()) + " samples");
  std::complex<double> a = 0.0;
  for (std::size_t s = 0; s < weights_.size(); ++s) a += weights_[s] * y[static_cast<Eigen::Index>(s)];
  return a;
}

}  // namespace svs
