#include "particles/fields.hpp"

#include <cmath>
#include <optional>

#include "core/error.hpp"
#include "core/text.hpp"

namespace wctgv::particles {
namespace {

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// The spellings each field goes by in the codes the toolkit knows, in the order tried.
const std::map<std::string, std::vector<std::string>>& defaults() {
  static const std::map<std::string, std::vector<std::string>> d{
      {"x", {"x", "Points[0]", "Points:0", "Pos.x", "pos[0]"}},
      {"y", {"y", "Points[1]", "Points:1", "Pos.y", "pos[1]"}},
      {"u", {"u", "U[0]", "U:0", "velocity[0]", "Vel.x", "vel[0]"}},
      {"v", {"v", "U[1]", "U:1", "velocity[1]", "Vel.y", "vel[1]"}},
      {"p", {"p", "pressure", "Press"}},
      {"rho", {"rho", "density", "Rhop", "Rho"}},
      {"mass", {"m", "mass", "Mass"}},
      {"volume", {"volume", "Volume", "vol"}},
      {"h", {"h"}}};
  return d;
}

struct Lookup {
  const Array* array = nullptr;
  int component = 0;
  bool whole = false;  // found by its own name, not as a component
};

// An array by the file's name: itself when it is a scalar, else one component of a vector.
std::optional<Lookup> find(const Frame& frame, const std::string& name) {
  if (const auto it = frame.arrays.find(name); it != frame.arrays.end())
    return Lookup{&it->second, 0, true};
  std::string base;
  int k = -1;
  if (name.size() > 2 && name[name.size() - 2] == '.') {
    const char c = name.back();
    k = c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : -1;
    base = name.substr(0, name.size() - 2);
  } else if (name.size() > 3 && name.back() == ']') {
    const std::size_t open = name.rfind('[');
    if (open != std::string::npos && open > 0 && open + 2 < name.size()) {
      base = name.substr(0, open);
      const std::string digits = name.substr(open + 1, name.size() - open - 2);
      if (digits.size() < 4 && digits.find_first_not_of("0123456789") == std::string::npos)
        k = std::stoi(digits);
    }
  } else if (const std::size_t colon = name.rfind(':');
             colon != std::string::npos && colon > 0 && colon + 1 < name.size()) {
    const std::string digits = name.substr(colon + 1);
    if (digits.size() < 4 && digits.find_first_not_of("0123456789") == std::string::npos) {
      base = name.substr(0, colon);
      k = std::stoi(digits);
    }
  }
  if (k < 0) return std::nullopt;
  const auto it = frame.arrays.find(base);
  if (it == frame.arrays.end() || it->second.components <= k) return std::nullopt;
  return Lookup{&it->second, k, false};
}

std::string arrayList(const Frame& frame) {
  std::string list;
  int n = 0;
  for (const auto& [name, a] : frame.arrays) {
    if (++n > 24) return list + ", ...";
    list += (list.empty() ? "" : ", ") + name;
    if (a.components > 1) list += "(" + std::to_string(a.components) + ")";
  }
  return list.empty() ? "no arrays" : list;
}

std::vector<double> extract(const Frame& frame, const std::string& field,
                            const std::string& name, const Lookup& l) {
  const Array& a = *l.array;
  const std::size_t comps = static_cast<std::size_t>(a.components);
  if (a.values.size() != frame.count * comps)
    throw InputError(frame.source + ": array '" + name + "' (for " + field + ") has " +
                     std::to_string(a.values.size() / comps) + " values, expected " +
                     std::to_string(frame.count) + " (one per particle)");
  if (comps > 1 && l.whole)
    throw InputError(frame.source + ": array '" + name + "' (for " + field + ") has " +
                     std::to_string(comps) + " components: name one (" + name + "[0], " + name +
                     ".x)");
  std::vector<double> out(frame.count);
  for (std::size_t i = 0; i < frame.count; ++i) {
    const double v = a.values[i * comps + static_cast<std::size_t>(l.component)];
    if (!std::isfinite(v))
      throw InputError(frame.source + ": field " + field + ", particle " + std::to_string(i) +
                       ": " + (std::isnan(v) ? "NaN" : v > 0 ? "Inf" : "-Inf"));
    out[i] = v;
  }
  return out;
}

}  // namespace

const std::vector<std::string>& toolkitFields() {
  static const std::vector<std::string> f{"x", "y", "u", "v", "p", "rho", "mass", "volume", "h"};
  return f;
}

FieldMap parseFieldMap(const std::string& text, const std::string& what) {
  FieldMap map;
  if (trim(text).empty()) return map;
  std::string list;
  for (const std::string& f : toolkitFields()) list += (list.empty() ? "" : ", ") + f;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string entry =
        trim(text.substr(start, comma == std::string::npos ? comma : comma - start));
    const std::size_t eq = entry.find('=');
    const std::string ours = eq == std::string::npos ? "" : trim(entry.substr(0, eq));
    const std::string theirs = eq == std::string::npos ? "" : trim(entry.substr(eq + 1));
    if (ours.empty() || theirs.empty())
      throw UsageError(what + ": '" + printable(entry) + "': expected NAME=THEIRS (as u=Vel.x)");
    if (std::find(toolkitFields().begin(), toolkitFields().end(), ours) == toolkitFields().end()) {
      const std::string hint = closest(ours, toolkitFields());
      throw UsageError(what + ": '" + printable(ours) + "' is not a field (expected " + list + ")" +
                       (hint.empty() ? "" : "; did you mean " + hint + "?"));
    }
    if (!map.names.emplace(ours, theirs).second)
      throw UsageError(what + ": " + ours + " given twice");
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return map;
}

Resolved resolveFields(const Frame& frame, const FieldMap& map) {
  // The field's values, or empty when the file has none of its names.
  auto field = [&](const std::string& f) -> std::optional<std::vector<double>> {
    if (const auto it = map.names.find(f); it != map.names.end()) {
      const auto l = find(frame, it->second);
      if (!l)
        throw InputError(frame.source + ": no array '" + it->second + "' for " + f + " (--fields " +
                         f + "=" + it->second + "); the file has " + arrayList(frame));
      return extract(frame, f, it->second, *l);
    }
    for (const std::string& name : defaults().at(f))
      if (const auto l = find(frame, name)) return extract(frame, f, name, *l);
    return std::nullopt;
  };
  auto looked = [](const std::string& f) {
    std::string s;
    for (const std::string& n : defaults().at(f)) s += (s.empty() ? "" : ", ") + n;
    return s;
  };
  auto required = [&](const std::string& f) {
    auto v = field(f);
    if (!v)
      throw InputError(frame.source + ": no field for " + f + " (looked for " + looked(f) +
                       "; --fields " + f + "=NAME names it); the file has " + arrayList(frame));
    return std::move(*v);
  };
  Resolved r;
  r.x = required("x");
  r.y = required("y");
  r.u = required("u");
  r.v = required("v");
  auto optional = [&](const std::string& f, std::vector<double>& out) {
    if (auto v = field(f)) out = std::move(*v);
  };
  optional("p", r.p);
  optional("rho", r.rho);
  optional("mass", r.mass);
  optional("volume", r.volume);
  optional("h", r.h);
  if (r.p.empty() && r.rho.empty())
    throw InputError(frame.source + ": no field for p or rho (looked for " + looked("p") + ", " +
                     looked("rho") + "; --fields p=NAME names it); the file has " +
                     arrayList(frame));
  return r;
}

}  // namespace wctgv::particles
