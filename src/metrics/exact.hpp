// The solution a run is measured against: the first-order analytic WC-TGV (analytic/), or the
// pseudo-spectral solution of the full compressible equations (reference/), which has no model
// error. Both give the same quantities, so every metric is computed alike against either.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "analytic/wctgv_solution.hpp"
#include "reference/spectral.hpp"

namespace wctgv::metrics {

enum class Against { Analytic, Spectral };
const char* toString(Against against);  // "analytic" or "spectral"
// UsageError naming `what` and the choices for any other text.
Against parseAgainst(const std::string& text, const std::string& what);

class Exact {
 public:
  virtual ~Exact() = default;
  virtual Against kind() const = 0;
  // The reference's own error bound (the spectral self-check), NaN when it has none measured.
  virtual double selfCheck() const = 0;
  // Point values (widths 0) or the averages over the cells of widths dx, dy centred at the
  // points; a null destination skips that field.
  virtual void evaluate(double t, const double* x, const double* y, std::size_t n, double dx,
                        double dy, const analytic::FieldArrays& out) const = 0;
  virtual double kineticEnergy(double t) const = 0;  // per unit mass
  virtual double centrePressure(double t) const = 0;
  // The domain mean of p: the mean-free noise's reference.
  virtual double meanPressure(double t) const = 0;
};

class AnalyticExact : public Exact {
 public:
  explicit AnalyticExact(const analytic::Parameters& parameters) : solution_(parameters) {}
  Against kind() const override { return Against::Analytic; }
  double selfCheck() const override;
  void evaluate(double t, const double* x, const double* y, std::size_t n, double dx, double dy,
                const analytic::FieldArrays& out) const override;
  double kineticEnergy(double t) const override { return solution_.kineticEnergy(t); }
  double centrePressure(double t) const override { return solution_.centrePressure(t); }
  // Every term of p is a product of cosines of nonzero multiples of 2 pi x or 2 pi y (P0, P2,
  // P3, P4; the classic state's F^2 P0 too): each integrates to zero over the unit square.
  double meanPressure(double) const override { return 0.0; }

 private:
  analytic::Solution solution_;
};

// Snapshots at the times a case is measured at; asking for any other time is an InputError.
class SpectralExact : public Exact {
 public:
  explicit SpectralExact(reference::Run run) : run_(std::move(run)) {}
  Against kind() const override { return Against::Spectral; }
  double selfCheck() const override { return run_.selfCheck; }
  void evaluate(double t, const double* x, const double* y, std::size_t n, double dx, double dy,
                const analytic::FieldArrays& out) const override;
  double kineticEnergy(double t) const override { return at(t).kineticEnergy(); }
  double centrePressure(double t) const override { return at(t).centrePressure(); }
  double meanPressure(double t) const override { return meanPressure(at(t)); }
  const reference::Snapshot& at(double t) const;
  // The k = 0 mode of q = rho - 1, over eps: the mean of p = q / eps.
  static double meanPressure(const reference::Snapshot& s);

 private:
  reference::Run run_;
};

}  // namespace wctgv::metrics
