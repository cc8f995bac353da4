#include "metrics/centre_spectrum.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <mutex>

namespace wctgv::metrics {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

std::vector<SpectralPeak> spectrumPeaks(const std::vector<double>& times,
                                        const std::vector<double>& values, int count) {
  const std::size_t n = times.size();
  if (n < 8 || values.size() != n || !(times.back() > times.front())) return {};
  // Uniform steps: OpenFOAM's and SPH's are, but for the last one before a write time, which
  // some solvers shorten; linear interpolation onto as many uniform steps.
  const double t0 = times.front(), T = times.back() - t0, dt = T / static_cast<double>(n - 1);
  std::vector<double> u(n);
  for (std::size_t i = 0, j = 0; i < n; ++i) {
    const double t = t0 + dt * static_cast<double>(i);
    while (j + 2 < n && times[j + 1] <= t) ++j;
    const double a = std::clamp((t - times[j]) / (times[j + 1] - times[j]), 0.0, 1.0);
    u[i] = values[j] + a * (values[j + 1] - values[j]);
  }
  // The linear trend out (a slow drift leaks into every bin otherwise), then the Hann window.
  double st = 0, su = 0, stt = 0, stu = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i);
    st += x;
    su += u[i];
    stt += x * x;
    stu += x * u[i];
  }
  const double dn = static_cast<double>(n);
  const double slope = (dn * stu - st * su) / (dn * stt - st * st), mean = (su - slope * st) / dn;
  // Zero-padded 8x or more: the peaks' frequencies to 1/8 of the resolution 1/T.
  std::size_t m = 1;
  while (m < 8 * n) m *= 2;
  std::vector<double> in(m, 0.0);
  double windowSum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = 0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(i) / (dn - 1.0));
    in[i] = w * (u[i] - mean - slope * static_cast<double>(i));
    windowSum += w;
  }
  std::vector<std::complex<double>> out(m / 2 + 1);
  {
    // FFTW's planner is not thread-safe.
    static std::mutex planner;
    std::lock_guard<std::mutex> lock(planner);
    fftw_plan plan = fftw_plan_dft_r2c_1d(
        static_cast<int>(m), in.data(), reinterpret_cast<fftw_complex*>(out.data()), FFTW_ESTIMATE);
    fftw_execute(plan);
    fftw_destroy_plan(plan);
  }
  std::vector<double> amplitude(out.size());
  for (std::size_t k = 0; k < out.size(); ++k) amplitude[k] = 2.0 * std::abs(out[k]) / windowSum;
  const double df = 1.0 / (static_cast<double>(m) * dt);
  // The Hann window's main lobe is 2/T either side of a frequency.
  const auto lobe = static_cast<std::size_t>(std::ceil(2.0 / T / df));
  std::vector<SpectralPeak> peaks;
  for (std::size_t k = lobe + 1; k + 1 < amplitude.size(); ++k) {
    const std::size_t lo = k - lobe, hi = std::min(amplitude.size() - 1, k + lobe);
    if (amplitude[k] <= 0 ||
        *std::max_element(amplitude.begin() + static_cast<long>(lo),
                          amplitude.begin() + static_cast<long>(hi) + 1) > amplitude[k])
      continue;
    peaks.push_back({static_cast<double>(k) * df, amplitude[k]});
    k += lobe;  // a flat top counts once
  }
  std::sort(peaks.begin(), peaks.end(),
            [](const SpectralPeak& a, const SpectralPeak& b) { return a.amplitude > b.amplitude; });
  if (peaks.size() > static_cast<std::size_t>(count)) peaks.resize(static_cast<std::size_t>(count));
  return peaks;
}

std::vector<AcousticMode> acousticModes(double mach) {
  // Multiples (a, b) of 2 pi: P4's modes and U3's dilatational (1, 3) (centre_spectrum.hpp).
  const int waves[][2] = {{2, 0}, {2, 2}, {1, 3}, {4, 0}, {2, 4}};
  std::vector<AcousticMode> modes;
  for (const auto& w : waves) {
    const double k = 2.0 * kPi * std::hypot(w[0], w[1]);
    modes.push_back({k, k / (2.0 * kPi * mach), w[0] != 1});
  }
  return modes;
}

}  // namespace wctgv::metrics
