#include "foam/case_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/time.hpp"
#include "foam/foam_file.hpp"
#include "foam/mesh_reader.hpp"

namespace wctgv::foam {
namespace {

namespace fs = std::filesystem;

bool parseTime(const std::string& s, double& value) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), value);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(value);
}

}  // namespace

std::optional<double> lastLoggedTime(const std::string& logPath) {
  return lastNumberAfter(logPath, "Time = ");
}

std::vector<TimeDir> listTimes(const std::string& dir) {
  std::vector<TimeDir> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_directory()) continue;
    const std::string name = e.path().filename().string();
    double v;
    if (parseTime(name, v)) out.push_back({name, v});
  }
  if (ec) throw IoError(dir + ": cannot list: " + ec.message());
  std::sort(out.begin(), out.end(),
            [](const TimeDir& a, const TimeDir& b) { return a.value < b.value; });
  return out;
}

std::vector<TimeDir> selectTimes(const std::vector<TimeDir>& times, const std::string& spec) {
  std::string items = spec;
  std::replace(items.begin(), items.end(), ',', ' ');
  std::istringstream in(items);
  std::vector<bool> chosen(times.size(), false);
  bool any = false;
  for (std::string item; in >> item;) {
    any = true;
    bool matched = false;
    auto mark = [&](std::size_t i) {
      chosen[i] = true;
      matched = true;
    };
    if (item == "all") {
      for (std::size_t i = 0; i < times.size(); ++i) mark(i);
    } else if (item == "latest") {
      if (!times.empty()) mark(times.size() - 1);
    } else if (const auto colon = item.find(':'); colon != std::string::npos) {
      const std::string lo = item.substr(0, colon), hi = item.substr(colon + 1);
      double a = -INFINITY, b = INFINITY;
      if ((!lo.empty() && !parseTime(lo, a)) || (!hi.empty() && !parseTime(hi, b)))
        throw UsageError("--time: expected a range like 0.1:0.5, got '" + item + "'");
      for (std::size_t i = 0; i < times.size(); ++i)
        if ((times[i].value >= a || sameTime(times[i].value, a)) &&
            (times[i].value <= b || sameTime(times[i].value, b)))
          mark(i);
    } else {
      double v;
      if (!parseTime(item, v))
        throw UsageError("--time: expected a time, a range a:b, 'latest' or 'all', got '" + item +
                         "'");
      for (std::size_t i = 0; i < times.size(); ++i)
        if (sameTime(times[i].value, v)) mark(i);
    }
    if (!matched) throw UsageError("--time: '" + item + "' matches no time directory");
  }
  if (!any) throw UsageError("--time: empty selection");
  std::vector<TimeDir> out;
  for (std::size_t i = 0; i < times.size(); ++i)
    if (chosen[i]) out.push_back(times[i]);
  return out;
}

CaseReader::CaseReader(std::string casePath) : path_(std::move(casePath)) {
  std::error_code ec;
  if (!fs::is_directory(path_, ec)) throw IoError(path_ + ": no such case directory");
  while (fs::is_directory(path_ + "/processor" + std::to_string(processors_), ec)) ++processors_;
  const std::string meshDir = path_ + "/constant/polyMesh";
  if (!fs::exists(meshDir + "/owner", ec) && !fs::exists(meshDir + "/owner.gz", ec))
    throw IoError(meshDir +
                  ": no mesh (a decomposed case needs the undecomposed mesh beside its "
                  "processor directories, as decomposePar leaves it)");
  mesh_ = readPolyMesh(meshDir);
  requirePeriodic2D(mesh_, meshDir);
  for (int p = 0; p < processors_; ++p) {
    FoamFile f = FoamFile::open(path_ + "/processor" + std::to_string(p) +
                                "/constant/polyMesh/cellProcAddressing");
    const auto labels = f.readLabels("cellProcAddressing");
    for (label c : labels)
      if (c >= mesh_.cells)
        throw InputError(f.path() + ": cell " + std::to_string(c) + " is not one of the " +
                         std::to_string(mesh_.cells) + " cells of the case's mesh");
    cellAddressing_.push_back(labels);
  }
  if (processors_ > 0) {
    // Every global cell on exactly one processor, or merged fields would hold stale zeros.
    std::vector<int> owner(static_cast<std::size_t>(mesh_.cells), -1);
    for (int p = 0; p < processors_; ++p)
      for (label c : cellAddressing_[static_cast<std::size_t>(p)]) {
        int& o = owner[static_cast<std::size_t>(c)];
        if (o >= 0)
          throw InputError(path_ + "/processor" + std::to_string(p) +
                           "/constant/polyMesh/cellProcAddressing: cell " + std::to_string(c) +
                           " is also on processor " + std::to_string(o));
        o = p;
      }
    for (std::size_t c = 0; c < owner.size(); ++c)
      if (owner[c] < 0)
        throw InputError(path_ + "/processor*/constant/polyMesh/cellProcAddressing: cell " +
                         std::to_string(c) + " of the case's mesh is on no processor");
  }
  times_ = listTimes(processors_ > 0 ? path_ + "/processor0" : path_);
}

std::string CaseReader::fieldPath(int processor, const TimeDir& time,
                                  const std::string& name) const {
  return processor < 0
             ? path_ + "/" + time.name + "/" + name
             : path_ + "/processor" + std::to_string(processor) + "/" + time.name + "/" + name;
}

bool CaseReader::hasField(const TimeDir& time, const std::string& name) const {
  std::error_code ec;
  const std::string p = fieldPath(decomposed() ? 0 : -1, time, name);
  return fs::exists(p, ec) || fs::exists(p + ".gz", ec);
}

FieldFile CaseReader::field(const TimeDir& time, const std::string& name) const {
  auto checked = [](FieldFile f, std::size_t cells) {
    if (!f.uniform && f.size() != cells)
      throw InputError(f.file + ": internalField has " + std::to_string(f.size()) +
                       " values, expected one per cell (" + std::to_string(cells) + ")");
    if (f.uniform) {  // spread, so callers see one value per cell either way
      std::vector<double> v;
      v.reserve(cells * static_cast<std::size_t>(f.components));
      for (std::size_t c = 0; c < cells; ++c) v.insert(v.end(), f.values.begin(), f.values.end());
      f.values = std::move(v);
      f.uniform = false;
    }
    return f;
  };
  const auto cells = static_cast<std::size_t>(mesh_.cells);
  if (!decomposed()) return checked(readField(fieldPath(-1, time, name)), cells);

  FieldFile global;
  for (int p = 0; p < processors_; ++p) {
    const auto& map = cellAddressing_[static_cast<std::size_t>(p)];
    FieldFile local = checked(readField(fieldPath(p, time, name)), map.size());
    if (p == 0) {
      global = local;
      global.file =
          fieldPath(-1, time, name) + " (from " + std::to_string(processors_) + " processors)";
      global.values.assign(cells * static_cast<std::size_t>(local.components), 0.0);
    } else if (local.components != global.components) {
      throw InputError(local.file + ": " + local.foamClass + " where processor0 has " +
                       global.foamClass);
    }
    const auto k = static_cast<std::size_t>(local.components);
    for (std::size_t c = 0; c < map.size(); ++c)
      for (std::size_t d = 0; d < k; ++d)
        global.values[static_cast<std::size_t>(map[c]) * k + d] = local.values[c * k + d];
  }
  return global;
}

}  // namespace wctgv::foam
