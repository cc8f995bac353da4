#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "foam/case_reader.hpp"
#include "foam/case_writer.hpp"
#include "foam/centre_probes.hpp"
#include "metrics/centre_history.hpp"
#include "metrics/centre_spectrum.hpp"
#include "metrics/error_table.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::metrics {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

constexpr double kPi = 3.14159265358979323846;

Scene scene(int n) {
  Scene s;
  s.cells = n;
  s.scales.length = 2.0;
  s.scales.velocity = 3.0;
  s.scales.density = 1000.0;
  s.scales.pRef = 1e5;
  s.scales.mach = 0.1;
  s.scales.reynolds = 100;
  s.endTime = 0.1;
  s.writeInterval = 0.1;
  return s;
}

TEST(CentreHistory, TheCsvRoundTripsAndABadOneNamesItsLine) {
  TempDir tmp;
  const CentreHistory h{{0, 0.5, 1e-17, 0.500940789473684}, {0.0025, 0.49, -3e-5, 0.4999}};
  const std::string csv = centreCsv(h);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "time,pCentre,pMean,pCentreExact");
  EXPECT_NE(csv.find("\n0,0.5,1e-17,0.500940789473684\n"), std::string::npos) << csv;
  writeFileAtomic(tmp / "centre.csv", csv);
  const CentreHistory back = readCentreCsv(tmp / "centre.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].time, 0.0025);
  EXPECT_EQ(back[1].pMean, -3e-5);
  EXPECT_EQ(back[1].pCentreExact, 0.4999);
  writeFileAtomic(tmp / "bad.csv", "time,pCentre,pMean,pCentreExact\n0,1,2\n");
  expectError<InputError>(
      [&] { readCentreCsv(tmp / "bad.csv"); },
      tmp / "bad.csv" + ":2: expected 4 numbers separated by commas, got '0,1,2'");
  writeFileAtomic(tmp / "old.csv", "time,pCentre\n0,1\n");
  expectError<InputError>([&] { readCentreCsv(tmp / "old.csv"); },
                          tmp / "old.csv" +
                              ":1: expected the header 'time,pCentre,pMean,pCentreExact', got "
                              "'time,pCentre'");
}

// A history whose error is A sin(2 pi f t) F^2/2 over whole periods: its time-RMS is A / sqrt 2.
TEST(CentreHistory, TheNoiseIsTheTrapezoidalTimeRmsAndTheMeanFreeOneDropsTheMeans) {
  const Scene s = scene(16);
  const AnalyticExact exact(s.solutionParameters());
  const analytic::Solution sol(s.solutionParameters());
  const double A = 3e-3, f = 20, c = 2e-4;
  CentreHistory h;
  for (int i = 0; i <= 4000; ++i) {
    const double t = i * 1e-4, F = sol.decay(t);
    const double e = A * std::sin(2 * kPi * f * t) * 0.5 * F * F;
    h.push_back({t, exact.centrePressure(t) + e + c, c, exact.centrePressure(t)});
  }
  // The trapezoidal rule of a sampled sin^2 over whole periods is exact.
  EXPECT_NEAR(historyNoise(s, exact, h, true), A / std::sqrt(2.0), 1e-12);
  // With the mean left in: sqrt(A^2/2 + <(c / (F^2/2))^2>), F^2 from 1 to 0.92.
  const double total = historyNoise(s, exact, h);
  EXPECT_GT(total, std::sqrt(A * A / 2 + 4 * c * c));
  EXPECT_LT(total, std::sqrt(A * A / 2 + 4 * c * c / std::pow(sol.decay(0.4), 4)));
  EXPECT_TRUE(std::isnan(historyNoise(s, exact, {h[0]})));
}

// Two sinusoids and a drift over T = 1: the peaks at their frequencies and amplitudes, the
// stronger first, the drift and the window's side lobes no peak.
TEST(CentreSpectrum, FindsTheFrequenciesAndAmplitudesOfASyntheticHistory) {
  std::vector<double> t, v;
  for (int i = 0; i <= 2000; ++i) {
    // Steps of 5e-4 but for a shortened one every 200, as before a write time.
    const double ti = i * 5e-4 - (i % 200 == 199 ? 1e-4 : 0.0);
    t.push_back(ti);
    v.push_back(1e-2 * std::sin(2 * kPi * 20 * ti) + 4e-3 * std::cos(2 * kPi * 31.6 * ti + 0.3) +
                5e-3 * ti);
  }
  const auto peaks = spectrumPeaks(t, v);
  ASSERT_GE(peaks.size(), 2u);
  // The padded spectrum's bins are 1/8 of the resolution 1/T = 1 apart.
  EXPECT_NEAR(peaks[0].frequency, 20, 0.07);
  EXPECT_NEAR(peaks[0].amplitude, 1e-2, 2e-4);
  EXPECT_NEAR(peaks[1].frequency, 31.6, 0.07);
  EXPECT_NEAR(peaks[1].amplitude, 4e-3, 1e-4);
  for (std::size_t k = 2; k < peaks.size(); ++k) EXPECT_LT(peaks[k].amplitude, 1e-4);
  EXPECT_TRUE(spectrumPeaks({0, 1, 2}, {0, 1, 0}).empty());
}

TEST(CentreSpectrum, TheAcousticModesAreTheClassicStartsWavevectorsAtTheSoundSpeed) {
  const auto modes = acousticModes(0.1);
  ASSERT_EQ(modes.size(), 5u);
  // cos 2X + cos 2Y: |k| = 4 pi, c0 = 10, period 0.05 (issue 24).
  EXPECT_NEAR(modes[0].k, 4 * kPi, 1e-12);
  EXPECT_NEAR(modes[0].frequency, 20, 1e-12);
  EXPECT_NEAR(modes[1].frequency, 20 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(modes[2].frequency, 10 * std::sqrt(10.0), 1e-12);
  // U3's (1, 3) pattern c3X cY - cX c3Y is zero at the centre; the others' are not.
  EXPECT_FALSE(modes[2].atCentre);
  EXPECT_TRUE(modes[0].atCentre && modes[1].atCentre && modes[3].atCentre && modes[4].atCentre);
  EXPECT_NEAR(acousticModes(0.05)[0].frequency, 40, 1e-12);
}

// The probes' rows through the written field's operator: on the exact cell averages the
// history's error is the round-off alone, where the point value would differ by the operator's
// own O(h^4) (1e-2 at 16^2); probes elsewhere, or steps that differ, name the file.
TEST(CentreHistory, ProbeRowsAreTheWrittenFieldsOperatorOnTheProbedCells) {
  TempDir tmp;
  const Scene s = scene(16);
  foam::writeCase(tmp / "c", s, false);
  const foam::CaseReader reader(tmp / "c");
  const FvMesh fv(reader.mesh());
  const AnalyticExact exact(s.solutionParameters());
  const CentreStencil st = centreStencil(s, fv);
  ASSERT_EQ(st.cells.size(), 16u);
  EXPECT_TRUE(st.averages);

  // The initial state as written, and as timeErrors measures it.
  const foam::TimeDir zero{"0", 0.0};
  FieldSet f;
  f.U = reader.field(zero, "U").values;
  f.p = reader.field(zero, "p").values;
  const TimeErrors e = timeErrors(s, exact, fv, f, 0.0, "0", "c/0");
  std::vector<double> p(f.p.size());
  for (std::size_t c = 0; c < p.size(); ++c) p[c] = s.scales.fromPressure(f.p[c]);
  const CentreRow initial = meshRow(s, exact, st, fv, p, 0.0);
  EXPECT_EQ(initial.pCentre, e.pCentre);
  EXPECT_NEAR(initial.pMean, e.pMean, 1e-14);
  EXPECT_NEAR(initial.pCentre, initial.pCentreExact, 1e-12);
  EXPECT_GT(std::abs(e.pCentre - e.pCentreExact), 1e-3);

  foam::CentreFiles files;
  files.probesPath = "c/postProcessing/centreProbes/0/p";
  files.meanPath = "c/postProcessing/meanPressure/0/volFieldValue.dat";
  for (std::size_t i = 0; i < st.cells.size(); ++i)
    files.probes.locations.insert(files.probes.locations.end(),
                                  {st.x[i] * s.scales.length, st.y[i] * s.scales.length, 0.01});
  for (double t : {0.01, 0.02}) {
    std::vector<double> at(st.cells.size());
    exact.evaluate(t, st.x.data(), st.y.data(), at.size(), s.cellSize(), s.cellSize(),
                   {nullptr, nullptr, at.data()});
    for (double& v : at) v = s.scales.toPressure(v);
    files.probes.times.push_back(s.scales.toTime(t));
    files.probes.values.push_back(at);
    files.mean.times.push_back(s.scales.toTime(t));
    files.mean.values.push_back(s.scales.toPressure(1e-6));
  }
  const CentreHistory h = probeHistory(s, exact, st, files, initial);
  ASSERT_EQ(h.size(), 3u);
  EXPECT_NEAR(h[2].time, 0.02, 1e-15);
  EXPECT_NEAR(h[2].pCentre, h[2].pCentreExact, 1e-12);
  EXPECT_NEAR(h[2].pMean, 1e-6, 1e-12);

  foam::CentreFiles moved = files;
  moved.probes.locations[0] += 0.01;
  expectError<InputError>([&] { probeHistory(s, exact, st, moved, initial); },
                          "c/postProcessing/centreProbes/0/p: the probes are not at the 16 cell "
                          "centres nearest the domain centre that wctgv init writes (16 probes)");
  foam::CentreFiles skewed = files;
  skewed.mean.times[1] *= 1.5;
  expectError<InputError>([&] { probeHistory(s, exact, st, skewed, initial); },
                          "c/postProcessing/meanPressure/0/volFieldValue.dat: step 2 is at time");
}

// The particles' row is particleErrors' centre value and compare()'s mean, to the bit; on the
// exact field plus 1e-3 cos 2 pi x it reads the error's smoothed value at the centre.
TEST(CentreHistory, ParticleRowsAreTheWrittenTimesMeasure) {
  Scene s = scene(32);
  const AnalyticExact exact(s.solutionParameters());
  ParticleSamples P;
  const double t = 0.05;
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i) {
      P.x.push_back((i + 0.5) / 32 + 1e-3 * std::sin(j));
      P.y.push_back((j + 0.5) / 32);
    }
  const std::size_t n = P.size();
  P.u.resize(n);
  P.v.resize(n);
  P.p.resize(n);
  P.rho.resize(n);
  exact.evaluate(t, P.x.data(), P.y.data(), n, 0, 0,
                 {P.u.data(), P.v.data(), P.p.data(), P.rho.data()});
  for (std::size_t i = 0; i < n; ++i) {
    P.p[i] += 1e-3 * std::cos(2 * kPi * P.x[i]);
    P.volume.push_back((1.0 + 0.01 * std::sin(static_cast<double>(i))) / static_cast<double>(n));
  }
  const TimeErrors e = particleErrors(s, exact, P, t, "0.05");
  const CentreRow r = particleRow(s, exact, P, t);
  EXPECT_EQ(r.pCentre, e.pCentre);
  EXPECT_EQ(r.pMean, e.pMean);
  EXPECT_EQ(r.pCentreExact, e.pCentreExact);
  // cos 2 pi x at 0.5 is -1, smoothed over the kernel (h = 1.3/32 or so) by a few percent.
  EXPECT_NEAR(r.pCentre - r.pCentreExact, -1e-3, 5e-5);
}

// The spectral solution stepped as reference::solve steps it: at the written times its rows are
// the snapshots' centre values, and its mean stays the initial state's 0 (mass is conserved).
TEST(CentreHistory, TheReferencesHistoryIsItsStateAtEveryStep) {
  Scene s = scene(16);
  s.initialState = analytic::InitialState::Classic;
  reference::Options options;
  options.modes = 16;
  const std::vector<double> times{0.0, 0.01, 0.02};
  const reference::Run run = reference::solve(s.solutionParameters(), times, options, false);
  const AnalyticExact exact(s.solutionParameters());
  const CentreHistory h = referenceHistory(s.solutionParameters(), options, times, exact);
  ASSERT_EQ(h.size(), static_cast<std::size_t>(run.steps) + 1);
  EXPECT_GT(run.steps, 10);
  for (std::size_t k = 0; k < times.size(); ++k) {
    const auto it =
        std::find_if(h.begin(), h.end(), [&](const CentreRow& r) { return r.time == times[k]; });
    ASSERT_NE(it, h.end()) << times[k];
    EXPECT_NEAR(it->pCentre, run.snapshots[k].centrePressure(), 1e-13);
    EXPECT_EQ(it->pCentreExact, exact.centrePressure(times[k]));
  }
  for (const CentreRow& r : h) EXPECT_LT(std::abs(r.pMean), 1e-12) << r.time;
  // The classic start rings at once: the centre moves off the exact value within the span.
  EXPECT_GT(std::abs(h.back().pCentre - h.back().pCentreExact), 1e-4);
}

// summary.json with a history: the noise from it, the written times' beside it, the spectrum.
TEST(CentreHistory, TheSummaryTakesTheNoiseFromTheHistory) {
  TempDir tmp;
  const Scene s = scene(16);
  const AnalyticExact exact(s.solutionParameters());
  CentreHistory h;
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * 1e-4;
    h.push_back({t, exact.centrePressure(t) * (1 + 1e-2 * std::sin(2 * kPi * 100 * t)), 0,
                 exact.centrePressure(t)});
  }
  TimeErrors w;
  w.time = 0.1;
  w.pCentreExact = exact.centrePressure(0.1);
  w.pCentre = w.pCentreExact * 1.05;
  const std::string dir = writeErrorFiles(tmp / "c", "wctgv", "sonicLiquidFoam", s, {w}, exact, &h);
  EXPECT_EQ(readFile(dir + "/centre.csv"), centreCsv(h));
  const auto j = nlohmann::json::parse(readFile(dir + "/summary.json"));
  EXPECT_EQ(j["acousticNoiseFrom"], "history");
  EXPECT_DOUBLE_EQ(j["acousticNoise"].get<double>(), historyNoise(s, exact, h));
  EXPECT_DOUBLE_EQ(j["acousticNoiseSampled"].get<double>(), acousticNoise(s, {w}));
  EXPECT_DOUBLE_EQ(j["acousticNoiseSampledMeanFree"].get<double>(), acousticNoise(s, {w}, true));
  ASSERT_TRUE(j["centreSpectrum"]["peaks"].size() >= 1);
  EXPECT_NEAR(j["centreSpectrum"]["peaks"][0]["frequency"].get<double>(), 100, 0.5);
  EXPECT_EQ(j["centreSpectrum"]["acousticModes"].size(), 5u);
  // Measured again without one, the stale history goes.
  writeErrorFiles(tmp / "c", "wctgv", "sonicLiquidFoam", s, {w}, exact);
  EXPECT_FALSE(fs::exists(dir + "/centre.csv"));
}

}  // namespace
}  // namespace wctgv::metrics
