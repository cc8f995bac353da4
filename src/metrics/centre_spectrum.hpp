// The amplitude spectrum of the centre-pressure error history, and the acoustic modes the theory
// predicts for it.
//
// A classic (incompressible) start misses the weakly-compressible solution's first-order terms
// (analytic/wctgv_solution.hpp): u lacks eps U3, whose dilatational part grad phi3 ~ c3X cY -
// cX c3Y is the wavevector 2 pi (1, 3) (and its images), and p lacks eps F^4 P4, whose modes are
// 2 pi (2, 0), (2, 2), (4, 0) and (2, 4). The first drives the O(Ma) pressure wave (p_t =
// -U0.grad P0 = O(1) at t = 0, over an acoustic period of O(Ma)); its own pattern is zero at the
// centre, but the vortex advects it into patterns that are not, so the centre rings at its
// frequency (the default study's classic 64^2 runs: strongest peaks at 31.4 and 30.5 against
// 31.6 predicted). They ring at f = c0 |k| / (2 pi), c0 = 1/Ma dimensionless: at Mach 0.1
// cos 2X + cos 2Y at f = 20 (period 0.05), where the wc start's residual rings (19.8, 19.7).
#pragma once

#include <vector>

namespace wctgv::metrics {

struct SpectralPeak {
  double frequency = 0;  // in 1 / (dimensionless time)
  double amplitude = 0;  // of the sinusoid, in the history's units
};

// The strongest `count` peaks of the amplitude spectrum of `values` at `times` (ascending,
// nearly uniform steps; linearly resampled onto uniform ones), strongest first. Its mean is
// removed and it is Hann-windowed, so that the amplitude of a sinusoid A sin(2 pi f t) that spans
// many periods reads A; a peak is the largest value within the window's main lobe (2/T either
// side) and above it, so that the mean's lobe and the side lobes are not peaks. Empty for
// fewer than 8 samples.
std::vector<SpectralPeak> spectrumPeaks(const std::vector<double>& times,
                                        const std::vector<double>& values, int count = 5);

struct AcousticMode {
  double k = 0;          // |k|
  double frequency = 0;  // c0 |k| / (2 pi)
  // Its standing-wave pattern is not zero at the centre: false for (1, 3), which the centre hears
  // only through the vortex's advection of it (above).
  bool atCentre = true;
};
// The classic start's acoustic modes (above), ascending in |k|.
std::vector<AcousticMode> acousticModes(double mach);

}  // namespace wctgv::metrics
