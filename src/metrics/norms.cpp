#include "metrics/norms.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace wctgv::metrics {

Norms errorNorms(const std::vector<double>& numeric, const std::vector<double>& exact,
                 const std::vector<double>& volumes, int components) {
  const auto k = static_cast<std::size_t>(components);
  WCTGV_ASSERT(numeric.size() == exact.size() && numeric.size() == volumes.size() * k,
               "one value per cell and component");
  double e1 = 0, e2 = 0, einf = 0, x1 = 0, x2 = 0, xinf = 0, vol = 0;
  for (std::size_t c = 0; c < volumes.size(); ++c) {
    double e = 0, x = 0;
    for (std::size_t d = 0; d < k; ++d) {
      const double diff = numeric[c * k + d] - exact[c * k + d];
      e += diff * diff;
      x += exact[c * k + d] * exact[c * k + d];
    }
    const double v = volumes[c];
    vol += v;
    e1 += std::sqrt(e) * v;
    e2 += e * v;
    einf = std::max(einf, std::sqrt(e));
    x1 += std::sqrt(x) * v;
    x2 += x * v;
    xinf = std::max(xinf, std::sqrt(x));
  }
  Norms n;
  n.l1 = e1 / vol;
  n.l2 = std::sqrt(e2 / vol);
  n.linf = einf;
  auto rel = [](double a, double b) { return b > 0 ? a / b : NAN; };
  n.l1Rel = rel(n.l1, x1 / vol);
  n.l2Rel = rel(n.l2, std::sqrt(x2 / vol));
  n.linfRel = rel(n.linf, xinf);
  return n;
}

}  // namespace wctgv::metrics
