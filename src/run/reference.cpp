#include "run/reference.hpp"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <ostream>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/text.hpp"

namespace wctgv::run {
namespace {

using Json = nlohmann::json;
using cplx = std::complex<double>;

Json coefficients(const std::vector<cplx>& c) {
  std::vector<double> flat;
  flat.reserve(2 * c.size());
  for (const cplx& z : c) {
    flat.push_back(z.real());
    flat.push_back(z.imag());
  }
  return flat;
}

std::vector<cplx> coefficients(const Json& j, std::size_t count) {
  const auto flat = j.get<std::vector<double>>();
  if (flat.size() != 2 * count) throw std::runtime_error("coefficient count");
  std::vector<cplx> c(count);
  for (std::size_t i = 0; i < count; ++i) c[i] = cplx(flat[2 * i], flat[2 * i + 1]);
  return c;
}

// What a cached reference belongs to; equal keys give equal results bit for bit.
Json key(const analytic::Parameters& p, const reference::Options& o,
         const std::vector<double>& times, bool check) {
  return {{"eps", p.eps},
          {"nu", p.nu},
          {"form", analytic::toString(p.form)},
          {"state", analytic::toString(p.state)},
          {"modes", o.modes},
          {"courant", o.courant},
          {"check", check},
          {"times", times}};
}

Json toJson(const Json& k, const reference::Run& run) {
  Json j;
  j["key"] = k;
  j["selfCheck"] = run.selfCheck;
  j["checkModes"] = run.checkModes;
  j["steps"] = run.steps;
  Json shots = Json::array();
  for (const auto& s : run.snapshots)
    shots.push_back({{"time", s.time},
                     {"kmax", s.kmax},
                     {"q", coefficients(s.q)},
                     {"u", coefficients(s.u)},
                     {"v", coefficients(s.v)}});
  j["snapshots"] = shots;
  return j;
}

// The cached run if the file holds one for exactly this key; anything else (no file, an older
// layout, a different scene) is a miss, and the reference is solved again.
bool readCache(const std::string& path, const Json& k, const analytic::Parameters& p, int modes,
               reference::Run& run) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  try {
    const std::string bytes = readFile(path);
    const Json j = Json::from_cbor(bytes.begin(), bytes.end());
    if (j.at("key") != k) return false;
    run.selfCheck = j.at("selfCheck").is_null() ? std::nan("") : j.at("selfCheck").get<double>();
    run.checkModes = j.at("checkModes").get<int>();
    run.steps = j.at("steps").get<long>();
    run.snapshots.clear();
    for (const Json& s : j.at("snapshots")) {
      reference::Snapshot shot;
      shot.time = s.at("time").get<double>();
      shot.kmax = s.at("kmax").get<int>();
      shot.eps = p.eps;
      shot.modes = modes;
      const std::size_t count = static_cast<std::size_t>(2 * shot.kmax + 1) * (shot.kmax + 1);
      shot.q = coefficients(s.at("q"), count);
      shot.u = coefficients(s.at("u"), count);
      shot.v = coefficients(s.at("v"), count);
      run.snapshots.push_back(std::move(shot));
    }
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::string referenceCachePath(const std::string& casePath, const analytic::Parameters& p,
                               int modes, bool check) {
  return casePath + "/postProcessing/wctgv-reference/" + analytic::toString(p.form) + "-" +
         analytic::toString(p.state) + "-" + std::to_string(modes) + (check ? "" : "-unchecked") +
         ".cbor";
}

std::unique_ptr<metrics::Exact> exactSolution(metrics::Against against,
                                              const analytic::Parameters& parameters,
                                              const std::vector<double>& times,
                                              const std::string& casePath, std::ostream& log,
                                              const reference::Options& options, bool check) {
  if (against == metrics::Against::Analytic)
    return std::make_unique<metrics::AnalyticExact>(parameters);
  const Json k = key(parameters, options, times, check);
  const std::string path = referenceCachePath(casePath, parameters, options.modes, check);
  reference::Run run{{}, std::nan(""), 0, 0};
  if (readCache(path, k, parameters, options.modes, run)) {
    log << "reference: " << path << " reused (" << options.modes << "^2 modes, self-check "
        << scientificText(run.selfCheck) << ")\n";
  } else {
    const auto start = std::chrono::steady_clock::now();
    run = reference::solve(parameters, times, options, check);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    if (ec) throw IoError(path + ": cannot create its directory: " + ec.message());
    const std::vector<std::uint8_t> bytes = Json::to_cbor(toJson(k, run));
    writeFileAtomic(path,
                    std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    log << "reference: spectral, " << options.modes << "^2 modes, " << run.steps << " RK4 steps";
    if (check)
      log << ", self-check against " << run.checkModes << "^2 modes "
          << scientificText(run.selfCheck);
    log << " (" << formatNumber(std::round(seconds * 10) / 10) << " s) -> " << path << "\n";
  }
  if (check && !(run.selfCheck <= kReferenceTolerance))
    log << "wctgv: warning: the spectral reference is not converged: " << options.modes << "^2 and "
        << run.checkModes << "^2 modes differ by " << scientificText(run.selfCheck)
        << " (tolerance " << scientificText(kReferenceTolerance)
        << "); errors below that are not resolved\n";
  return std::make_unique<metrics::SpectralExact>(std::move(run));
}

}  // namespace wctgv::run
