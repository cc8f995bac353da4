#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "foam/case_reader.hpp"
#include "foam/case_writer.hpp"
#include "foam/field_reader.hpp"
#include "foam/mesh.hpp"
#include "foam/scene_dict.hpp"
#include "metrics/case_errors.hpp"
#include "metrics/convergence.hpp"
#include "metrics/error_table.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::metrics {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

Scene scene(int n, CellValue value) {
  Scene s;
  s.cells = n;
  s.cellValue = value;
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

FieldSet initialFields(const std::string& dir) {
  const foam::CaseReader reader(dir);
  const foam::TimeDir zero{"0", 0.0};
  FieldSet f;
  f.U = reader.field(zero, "U").values;
  f.p = reader.field(zero, "p").values;
  return f;
}

TEST(CaseErrors, TheInitialStateHasZeroErrorBothWays) {
  for (CellValue value : {CellValue::Average, CellValue::Centre}) {
    TempDir tmp;
    const Scene s = scene(16, value);
    foam::writeCase(tmp / "c", s, false);
    const foam::CaseReader reader(tmp / "c");
    const FvMesh fv(reader.mesh());
    const TimeErrors e = timeErrors(s, AnalyticExact(s.solutionParameters()), fv,
                                    initialFields(tmp / "c"), 0.0, "0", "c/0");
    // Round-off of the dimensional round trip (p_ref = 1e5 against rho0 U0^2 = 9000).
    EXPECT_LT(e.U.linf, 1e-15) << toString(value);
    EXPECT_LT(e.p.linf, 1e-11) << toString(value);
    EXPECT_LT(e.pMeanFree.linf, 1e-11);
    EXPECT_LT(std::abs(e.massDrift), 1e-13);
    EXPECT_FALSE(e.hasRho);
  }
}

TEST(CaseErrors, AKnownPerturbationGivesTheKnownNorms) {
  TempDir tmp;
  const Scene s = scene(16, CellValue::Average);
  foam::writeCase(tmp / "c", s, false);
  const foam::CaseReader reader(tmp / "c");
  const FvMesh fv(reader.mesh());
  FieldSet f = initialFields(tmp / "c");
  // +delta (dimensionless) on the pressure everywhere: all p norms are delta, the mean-free ones
  // zero, and the mass (rho = 1 + eps p) grows by eps delta.
  const double delta = 1e-3;
  for (double& p : f.p) p += delta * s.scales.pressureScale();
  // A velocity error of 0.01 U0 in x on one cell of 256.
  f.U[3 * 37] += 0.01 * s.scales.velocity;
  const TimeErrors e = timeErrors(s, AnalyticExact(s.solutionParameters()), fv, f, 0.0, "0", "c/0");
  EXPECT_NEAR(e.p.l1, delta, 1e-12);
  EXPECT_NEAR(e.p.l2, delta, 1e-12);
  EXPECT_NEAR(e.p.linf, delta, 1e-12);
  EXPECT_LT(e.pMeanFree.linf, 1e-11);
  EXPECT_NEAR(e.massDrift, s.scales.eps() * delta, 1e-13);
  EXPECT_NEAR(e.U.linf, 0.01, 1e-14);
  EXPECT_NEAR(e.U.l1, 0.01 / 256, 1e-15);
  EXPECT_NEAR(e.U.l2, 0.01 / 16, 1e-15);
  // The relative L2 of U: the exact field's RMS speed is 1/sqrt(2) (times the averaging factor).
  EXPECT_NEAR(e.U.l2Rel, 0.01 / 16 * std::sqrt(2.0), 2e-5);
}

TEST(CaseErrors, VorticityAndCentrePressureConvergeAtSecondOrder) {
  std::vector<double> h, omega, centre, ke;
  for (int n : {16, 32, 64}) {
    TempDir tmp;
    Scene s = scene(n, CellValue::Centre);
    s.scales.pRef = 0.0;
    foam::writeCase(tmp / "c", s, false);
    const foam::CaseReader reader(tmp / "c");
    const FvMesh fv(reader.mesh());
    const TimeErrors e = timeErrors(s, AnalyticExact(s.solutionParameters()), fv,
                                    initialFields(tmp / "c"), 0.0, "0", "c/0");
    h.push_back(1.0 / n);
    omega.push_back(e.omega.l2);
    centre.push_back(std::abs(e.pCentreRelError));
    ke.push_back(std::abs(e.keRelError));
  }
  // Gauss gradient of exact point values: second order.
  EXPECT_NEAR(observedOrder(h, omega), 2.0, 0.05);
  // The centre value from a quadratic fit: better than second order.
  EXPECT_GT(observedOrder(h, centre), 2.5);
  EXPECT_LT(centre.back(), 1e-4);  // measured 3.5e-5 at 64 x 64
  // The kinetic energy of centre values does not change with h: the midpoint rule sums the
  // vortex's few harmonics exactly on these meshes (measured 2.769e-6 at each N; a wrong weight,
  // density or velocity in its sum moves it by orders more).
  for (double k : ke) EXPECT_NEAR(k, 2.769e-6, 1e-9);
}

TEST(CaseErrors, NaNIsANumericalErrorNamingCellAndField) {
  TempDir tmp;
  const Scene s = scene(8, CellValue::Average);
  foam::writeCase(tmp / "c", s, false);
  const foam::CaseReader reader(tmp / "c");
  const FvMesh fv(reader.mesh());
  FieldSet f = initialFields(tmp / "c");
  f.U[3 * 5 + 1] = NAN;
  expectError<NumericalError>(
      [&] { timeErrors(s, AnalyticExact(s.solutionParameters()), fv, f, 0.0, "0", "c/0.5"); },
      "c/0.5/U: NaN in cell 5 component 1");
  f = initialFields(tmp / "c");
  f.p[63] = INFINITY;
  expectError<NumericalError>(
      [&] { timeErrors(s, AnalyticExact(s.solutionParameters()), fv, f, 0.0, "0", "c/0.5"); },
      "c/0.5/p: Inf in cell 63");
}

TEST(ErrorTable, CsvHasOneColumnPerValueAndJsonTheLatestRow) {
  TimeErrors t;
  t.time = 0.25;
  t.U.l2 = 1.5e-3;
  t.hasRho = false;
  const std::string csv = errorsCsv({t});
  const auto header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("time,U_L1,U_L2,U_Linf,U_L1rel,U_L2rel,U_Linfrel,p_L1", 0), 0u) << header;
  EXPECT_NE(header.find(",pCentre_relerr,mass_drift"), std::string::npos);
  const std::string row = csv.substr(csv.find('\n') + 1);
  EXPECT_EQ(row.rfind("0.25,0,0.0015,", 0), 0u) << row;
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), std::count(header.begin(), header.end(), ','));
  EXPECT_NE(row.find("nan"), std::string::npos) << "rho norms are nan without a rho field";
  const Scene s8 = scene(8, CellValue::Average);
  t.pCentre = 0.3;
  t.pCentreExact = 0.2;
  const std::string json =
      summaryJson("c", "sonicLiquidFoam", s8, {t}, AnalyticExact(s8.solutionParameters()));
  EXPECT_NE(json.find("\"U_L2\": 0.0015"), std::string::npos) << json;
  EXPECT_NE(json.find("\"rho_L2\": null"), std::string::npos);
  // No history: the noise is the written times', and says so.
  const double F = analytic::Solution(s8.solutionParameters()).decay(0.25);
  const auto j = nlohmann::json::parse(json);
  EXPECT_DOUBLE_EQ(j["acousticNoise"].get<double>(), 0.1 / (0.5 * F * F));
  EXPECT_EQ(j["acousticNoiseSampled"], j["acousticNoise"]);
  EXPECT_EQ(j["acousticNoiseFrom"], "writes");
  EXPECT_FALSE(j.contains("centreSpectrum"));
}

TEST(Convergence, ObservedOrderIsTheLeastSquaresSlope) {
  EXPECT_NEAR(observedOrder({0.1, 0.05, 0.025}, {3e-2, 7.5e-3, 1.875e-3}), 2.0, 1e-12);
  // Scattered points: the slope of the fit, between the pairwise slopes.
  const double q = observedOrder({0.1, 0.05, 0.025}, {1e-2, 3e-3, 1e-3});
  EXPECT_GT(q, std::log(3.0) / std::log(2.0));
  EXPECT_LT(q, std::log(10.0 / 3.0) / std::log(2.0));
  EXPECT_TRUE(std::isnan(observedOrder({0.1}, {1e-2})));
  EXPECT_TRUE(std::isnan(observedOrder({0.1, 0.05}, {1e-2, 0.0})));
}

}  // namespace
}  // namespace wctgv::metrics
