// CSV particle files: one header line of column names, then one particle per line. The toolkit's
// own export (x,y,u,v,p,rho,mass,volume,h) and DualSPHysics' PartVTK/PartCSV output (';'
// separated, names with units such as "Vel.x [m/s]", a "Time" line above them) are both read:
// each column is one scalar array by its name without the units.
#include <charconv>
#include <cstring>
#include <string_view>

#include "core/error.hpp"
#include "core/text.hpp"
#include "particles/readers.hpp"

namespace wctgv::particles {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

// from_chars does not take a leading '+', which some writers (printf "%+e") put there.
const char* parseNumber(const char* p, const char* end, double& value) {
  if (p < end && *p == '+') ++p;
  const auto r = std::from_chars(p, end, value);
  return r.ec == std::errc() || r.ec == std::errc::result_out_of_range ? r.ptr : nullptr;
}

bool isNumber(std::string_view s) {
  s = trim(s);
  double v;
  const char* e = parseNumber(s.data(), s.data() + s.size(), v);
  return e && e == s.data() + s.size();
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t k = line.find(sep, start);
    out.push_back(trim(line.substr(start, k == std::string_view::npos ? k : k - start)));
    if (k == std::string_view::npos) break;
    start = k + 1;
  }
  // A separator closing every line (DualSPHysics) is no column.
  if (out.size() > 1 && out.back().empty()) out.pop_back();
  return out;
}

// "Time: 0.5", "# time = 0.5", "Time[s]:;0.5;": a line that gives the file's time.
std::optional<double> timeLine(std::string_view line) {
  line = trim(line);
  if (!line.empty() && line.front() == '#') line = trim(line.substr(1));
  if (line.size() < 4) return std::nullopt;
  std::string word(line.substr(0, 4));
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (word != "time") return std::nullopt;
  line.remove_prefix(4);
  if (!line.empty() && line.front() == '[') {
    const std::size_t k = line.find(']');
    if (k == std::string_view::npos) return std::nullopt;
    line.remove_prefix(k + 1);
  }
  line = trim(line);
  if (!line.empty() && (line.front() == ':' || line.front() == '=')) line = trim(line.substr(1));
  if (!line.empty() && (line.front() == ';' || line.front() == ',')) line = trim(line.substr(1));
  while (!line.empty() && (line.back() == ';' || line.back() == ',' || isBlank(line.back())))
    line.remove_suffix(1);
  if (line.empty() || !isNumber(line)) return std::nullopt;
  double t = 0.0;
  parseNumber(line.data(), line.data() + line.size(), t);
  return t;
}

// "Vel.x [m/s]" -> "Vel.x", "\"p\"" -> "p".
std::string columnName(std::string_view s) {
  s = trim(s);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = trim(s.substr(1, s.size() - 2));
  if (!s.empty() && s.back() == ']') {
    const std::size_t k = s.rfind('[');
    if (k != std::string_view::npos && k > 0) s = trim(s.substr(0, k));
  }
  return std::string(s);
}

}  // namespace

Frame readCsv(const std::string& text, const std::string& file) {
  Frame frame;
  frame.source = file;
  const char* p = text.data();
  const char* const end = p + text.size();
  long line = 0;
  auto next = [&](std::string_view& out) {
    if (p >= end) return false;
    const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
    const char* e = nl ? static_cast<const char*>(nl) : end;
    out = std::string_view(p, static_cast<std::size_t>(e - p));
    if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
    p = nl ? e + 1 : end;
    ++line;
    return true;
  };

  std::string_view header;
  bool found = false;
  while (next(header)) {
    if (const auto t = timeLine(header)) {
      frame.time = t;
      continue;
    }
    const std::string_view h = trim(header);
    if (h.empty() || h.front() == '#') continue;
    found = true;
    break;
  }
  if (!found) throw InputError(file + ": no header line (expected one line of column names)");
  const char sep = header.find(';') != std::string_view::npos    ? ';'
                   : header.find(',') != std::string_view::npos  ? ','
                   : header.find('\t') != std::string_view::npos ? '\t'
                                                                 : ',';
  const long headerLine = line;
  std::vector<std::string> names;
  for (std::string_view field : split(header, sep)) {
    if (isNumber(field))
      throw InputError(file, headerLine,
                       "expected a header line of column names, found the number '" +
                           printable(field) + "'");
    const std::string name = columnName(field);
    if (name.empty()) throw InputError(file, headerLine, "a column without a name in the header");
    for (const std::string& n : names)
      if (n == name) throw InputError(file, headerLine, "column '" + name + "' appears twice");
    names.push_back(name);
  }
  const std::size_t columns = names.size();
  std::vector<std::vector<double>> values(columns);
  {
    std::size_t lines = 0;
    for (const char* q = p; (q = static_cast<const char*>(
                                 std::memchr(q, '\n', static_cast<std::size_t>(end - q))));
         ++q)
      ++lines;
    for (auto& v : values) v.reserve(lines + 1);
  }

  std::string_view row;
  bool first = true;
  while (next(row)) {
    const std::string_view r = trim(row);
    if (r.empty() || r.front() == '#') continue;
    // A units line right under the names (DualSPHysics' "[m];[m];..."): no number in it.
    if (first) {
      first = false;
      bool anyNumber = false;
      for (std::string_view f : split(r, sep)) anyNumber = anyNumber || isNumber(f);
      if (!anyNumber) continue;
    }
    const char* q = row.data();
    const char* const e = row.data() + row.size();
    std::size_t j = 0;
    const char* last = q;  // where the last number read starts
    for (;; ++j) {
      while (q < e && isBlank(*q)) ++q;
      if (j == columns) {
        if (q < e && *q != sep) {  // "1.5q": the last number runs into something else
          const char* stop = q;
          while (stop < e && *stop != sep) ++stop;
          throw InputError(
              file, line,
              "column '" + names[j - 1] + "': expected a number, found '" +
                  printable(std::string_view(last, static_cast<std::size_t>(stop - last))) + "'");
        }
        // A separator closing the line, as in the header.
        if (q < e && *q == sep) ++q;
        while (q < e && isBlank(*q)) ++q;
        if (q != e) {
          throw InputError(file, line,
                           "expected " + std::to_string(columns) +
                               " values (the header's columns), found " +
                               std::to_string(split(row, sep).size()));
        }
        break;
      }
      double v = 0.0;
      const char* const start = q;
      last = q;
      const char* after = parseNumber(q, e, v);
      if (!after) {
        const char* stop = q;
        while (stop < e && *stop != sep) ++stop;
        if (q == stop && stop == e)
          throw InputError(file, line,
                           "expected " + std::to_string(columns) +
                               " values (the header's columns), found " + std::to_string(j));
        throw InputError(file, line,
                         "column '" + names[j] + "': expected a number, found '" +
                             printable(std::string_view(q, static_cast<std::size_t>(stop - q))) +
                             "'");
      }
      values[j].push_back(v);
      q = after;
      while (q < e && isBlank(*q)) ++q;
      if (j + 1 < columns) {
        if (q == e)
          throw InputError(file, line,
                           "expected " + std::to_string(columns) +
                               " values (the header's columns), found " + std::to_string(j + 1));
        if (*q != sep) {
          const char* stop = q;
          while (stop < e && *stop != sep) ++stop;
          throw InputError(
              file, line,
              "column '" + names[j] + "': expected a number, found '" +
                  printable(std::string_view(start, static_cast<std::size_t>(stop - start))) +
                  "'");
        }
        ++q;
      }
    }
  }
  if (values.empty() || values[0].empty())
    throw InputError(file + ": no particle rows after the header line");
  frame.count = values[0].size();
  for (std::size_t j = 0; j < columns; ++j) frame.arrays[names[j]] = Array{1, std::move(values[j])};
  return frame;
}

}  // namespace wctgv::particles
