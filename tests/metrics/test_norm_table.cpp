#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "metrics/norm_table.hpp"

namespace wctgv::metrics {
namespace {

// The table every command prints: the time's name, then the table columns in errors.csv's
// order, each at least as wide as -1.234e-05; "-" where the solver gave no such field.
TEST(TimesTable, OneAlignedLinePerTimeWithADashForAFieldTheSolverDidNotGive) {
  TimeErrors a;
  a.timeName = "0.05";
  a.U.l2 = 1.5e-4;
  a.p.l2 = 2.5e-3;
  a.pMeanFree.l2 = 2.25e-3;
  a.omega.l2 = 3.0e-2;
  a.hasOmega = true;
  a.keRelError = -6.41e-3;
  a.pCentre = 1.01;
  a.pCentreExact = 1.0;
  a.pCentreRelError = 1.0e-2;
  TimeErrors b = a;
  b.timeName = "0.1";
  b.rho.l2 = 4.0e-6;
  b.hasRho = true;
  b.hasOmega = false;
  const std::string table = timesTable({a, b});
  EXPECT_EQ(table,
            "  time         U_L2        p_L2        pMeanFree_L2  rho_L2      omega_L2    ke_relerr "
            "  pCentre_relerr\n"
            "  0.05         1.500e-04   2.500e-03   2.250e-03     -           3.000e-02   -6.410e-03"
            "  1.000e-02\n"
            "  0.1          1.500e-04   2.500e-03   2.250e-03     4.000e-06   -           -6.410e-03"
            "  1.000e-02\n");
  EXPECT_EQ(timesTable({}).find('\n'), table.find('\n'));  // the header alone
}

}  // namespace
}  // namespace wctgv::metrics
