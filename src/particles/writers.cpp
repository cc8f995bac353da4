#include "particles/writers.hpp"

#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/text.hpp"

namespace wctgv::particles {
namespace {

struct Column {
  std::string name;
  std::vector<double> values;
};

// The toolkit's names in the order every format lists them; others follow by name.
const std::vector<std::string>& canonicalOrder() {
  static const std::vector<std::string> order{"x", "y",   "z",    "u",      "v", "w",
                                              "p", "rho", "mass", "volume", "h"};
  return order;
}

void checkFrame(const Frame& f) {
  for (const auto& [name, a] : f.arrays)
    if (a.components < 1 || a.values.size() != f.count * static_cast<std::size_t>(a.components))
      throw std::invalid_argument("writeFrame: array '" + name + "' holds " +
                                  std::to_string(a.values.size()) + " values, not " +
                                  std::to_string(f.count) + " x " + std::to_string(a.components));
  if (!f.arrays.count("x") || !f.arrays.count("y"))
    throw std::invalid_argument("writeFrame: the frame has no x or no y");
}

// One column per component, in canonical order then by name; `skip` names left out.
std::vector<Column> columns(const Frame& f, const std::vector<std::string>& skip = {}) {
  auto skipped = [&](const std::string& n) {
    for (const auto& s : skip)
      if (s == n) return true;
    return false;
  };
  std::vector<std::string> names;
  for (const auto& n : canonicalOrder())
    if (f.arrays.count(n) && !skipped(n)) names.push_back(n);
  for (const auto& [n, a] : f.arrays) {
    bool canonical = false;
    for (const auto& c : canonicalOrder()) canonical = canonical || c == n;
    if (!canonical && !skipped(n)) names.push_back(n);
  }
  std::vector<Column> out;
  for (const auto& n : names) {
    const Array& a = f.arrays.at(n);
    if (a.components == 1) {
      out.push_back({n, a.values});
      continue;
    }
    for (int k = 0; k < a.components; ++k) {
      Column c{n + "_" + std::to_string(k), std::vector<double>(f.count)};
      for (std::size_t i = 0; i < f.count; ++i)
        c.values[i] =
            a.values[i * static_cast<std::size_t>(a.components) + static_cast<std::size_t>(k)];
      out.push_back(std::move(c));
    }
  }
  return out;
}

// The named scalar, or zeros where the frame has none (z, w of a 2-D frame).
std::vector<double> scalarOrZero(const Frame& f, const std::string& name) {
  const auto it = f.arrays.find(name);
  return it == f.arrays.end() ? std::vector<double>(f.count, 0.0) : it->second.values;
}

std::vector<double> interleave(const Frame& f, const char* a, const char* b, const char* c) {
  const auto x = scalarOrZero(f, a), y = scalarOrZero(f, b), z = scalarOrZero(f, c);
  std::vector<double> out(3 * f.count);
  for (std::size_t i = 0; i < f.count; ++i) {
    out[3 * i] = x[i];
    out[3 * i + 1] = y[i];
    out[3 * i + 2] = z[i];
  }
  return out;
}

std::string csvText(const Frame& f) {
  const auto cols = columns(f);
  std::string text;
  for (const auto& c : cols) text += (text.empty() ? "" : ",") + c.name;
  text += '\n';
  text.reserve(text.size() + f.count * cols.size() * 24);
  char buffer[32];
  for (std::size_t i = 0; i < f.count; ++i)
    for (std::size_t k = 0; k < cols.size(); ++k) {
      text.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, cols[k].values[i]).ptr);
      text += k + 1 < cols.size() ? ',' : '\n';
    }
  return text;
}

// VTK XML with raw appended data: each array's <DataArray> points at its block (a UInt64 byte
// count, then the values) in the one <AppendedData> section.
class Appended {
 public:
  template <class T>
  std::string array(const char* type, const std::string& name, int comps,
                    const std::vector<T>& values, const char* tuples = nullptr) {
    std::string tag = std::string("<DataArray type=\"") + type + "\" Name=\"" + name +
                      "\" NumberOfComponents=\"" + std::to_string(comps) + "\"" +
                      (tuples ? std::string(" NumberOfTuples=\"") + tuples + "\"" : "") +
                      " format=\"appended\" offset=\"" + std::to_string(data_.size()) + "\"/>\n";
    const std::uint64_t bytes = values.size() * sizeof(T);
    data_.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);
    data_.append(reinterpret_cast<const char*>(values.data()), bytes);
    return tag;
  }
  std::string section() const {
    return "<AppendedData encoding=\"raw\">\n_" + data_ + "\n</AppendedData>\n</VTKFile>\n";
  }

 private:
  std::string data_;
};

const char* kVtkHeader =
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"%s\" version=\"1.0\" byte_order=\"LittleEndian\" "
    "header_type=\"UInt64\">\n";

std::string vtkHeader(const std::string& type) {
  std::string h = kVtkHeader;
  h.replace(h.find("%s"), 2, type);
  return h;
}

std::string fieldData(Appended& data, const Frame& f) {
  if (!f.time) return "";
  return "<FieldData>\n" +
         data.array("Float64", "TimeValue", 1, std::vector<double>{*f.time}, "1") +
         "</FieldData>\n";
}

// U and every array but the coordinates, as point or cell data.
std::string attributeArrays(Appended& data, const Frame& f) {
  std::string xml = data.array("Float64", "U", 3, interleave(f, "u", "v", "w"));
  for (const auto& [name, a] : f.arrays) {
    if (name == "x" || name == "y" || name == "z") continue;
    xml += data.array("Float64", name, a.components, a.values);
  }
  return xml;
}

std::string vtpText(const Frame& f) {
  Appended data;
  const std::string n = std::to_string(f.count);
  std::string xml =
      vtkHeader("PolyData") + "<PolyData>\n" + fieldData(data, f) + "<Piece NumberOfPoints=\"" + n +
      "\" NumberOfVerts=\"" + n + "\">\n" + "<PointData Scalars=\"p\" Vectors=\"U\">\n" +
      attributeArrays(data, f) + "</PointData>\n<Points>\n" +
      data.array("Float64", "Points", 3, interleave(f, "x", "y", "z")) + "</Points>\n<Verts>\n";
  // One vertex cell per particle, so that ParaView draws them.
  std::vector<std::int64_t> connectivity(f.count), offsets(f.count);
  for (std::size_t i = 0; i < f.count; ++i) {
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  xml += data.array("Int64", "connectivity", 1, connectivity);
  xml += data.array("Int64", "offsets", 1, offsets);
  xml += "</Verts>\n</Piece>\n</PolyData>\n";
  return xml + data.section();
}

std::string vtiText(const std::string& path, const Frame& f) {
  const auto n = static_cast<std::size_t>(std::llround(std::sqrt(static_cast<double>(f.count))));
  const auto& x = f.arrays.at("x").values;
  const auto& y = f.arrays.at("y").values;
  const double d = n > 0 ? 2.0 * x[0] : 0.0;  // x[0] = d/2
  bool image = n > 0 && n * n == f.count && d > 0;
  for (std::size_t j = 0; image && j < n; ++j)
    for (std::size_t i = 0; image && i < n; ++i) {
      const double tol = 1e-9 * d;
      image = std::abs(x[j * n + i] - (static_cast<double>(i) + 0.5) * d) <= tol &&
              std::abs(y[j * n + i] - (static_cast<double>(j) + 0.5) * d) <= tol;
    }
  if (!image)
    throw UsageError(path + ": vti holds the cells of an N x N image from the origin; these " +
                     std::to_string(f.count) + " points are not (export --mesh centre|average)");
  Appended data;
  const std::string extent = "0 " + std::to_string(n) + " 0 " + std::to_string(n) + " 0 0";
  const std::string s = shortestText(d);
  std::string xml = vtkHeader("ImageData") + "<ImageData WholeExtent=\"" + extent +
                    "\" Origin=\"0 0 0\" Spacing=\"" + s + " " + s + " " + s + "\">\n" +
                    fieldData(data, f) + "<Piece Extent=\"" + extent + "\">\n" +
                    "<CellData Scalars=\"p\" Vectors=\"U\">\n" + attributeArrays(data, f) +
                    "</CellData>\n</Piece>\n</ImageData>\n";
  return xml + data.section();
}

// An HDF5 handle closed by its own function, and a check that names the file on failure.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& path, const char* what)
      : id_(id), close_(close) {
    if (id_ < 0) throw IoError(path + ": HDF5 cannot " + what);
  }
  ~Handle() { close_(id_); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void check(herr_t status, const std::string& path, const std::string& what) {
  if (status < 0) throw IoError(path + ": HDF5 cannot " + what);
}

// Built in memory (HDF5's core driver, no backing store) and written as one image, so that the
// file goes through the same temporary-and-rename as the others.
std::string h5partImage(const std::string& path, const Frame& f) {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, path, "create a property list");
  check(H5Pset_fapl_core(fapl, 1 << 20, 0), path, "use its core driver");
  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose, path,
              "create the file in memory");
  {
    Handle group(H5Gcreate2(file, "Step#0", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, path,
                 "create group Step#0");
    std::vector<Column> cols;
    for (const char* n : {"x", "y", "z", "u", "v", "w"}) cols.push_back({n, scalarOrZero(f, n)});
    for (auto& c : columns(f, {"x", "y", "z", "u", "v", "w"})) cols.push_back(std::move(c));
    const hsize_t dims[1] = {static_cast<hsize_t>(f.count)};
    Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose, path, "create a dataspace");
    for (const auto& c : cols) {
      Handle set(H5Dcreate2(group, c.name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT,
                            H5P_DEFAULT),
                 H5Dclose, path, ("create dataset Step#0/" + c.name).c_str());
      check(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.values.data()), path,
            "write dataset Step#0/" + c.name);
    }
    if (f.time) {
      Handle scalar(H5Screate(H5S_SCALAR), H5Sclose, path, "create a dataspace");
      Handle attr(H5Acreate2(group, "TimeValue", H5T_IEEE_F64LE, scalar, H5P_DEFAULT, H5P_DEFAULT),
                  H5Aclose, path, "create attribute TimeValue");
      check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &*f.time), path, "write attribute TimeValue");
    }
  }
  check(H5Fflush(file, H5F_SCOPE_GLOBAL), path, "flush the file");
  const ssize_t size = H5Fget_file_image(file, nullptr, 0);
  if (size < 0) throw IoError(path + ": HDF5 cannot give the file's image");
  std::string image(static_cast<std::size_t>(size), '\0');
  if (H5Fget_file_image(file, image.data(), image.size()) != size)
    throw IoError(path + ": HDF5 cannot give the file's image");
  return image;
}

}  // namespace

std::string writtenFormats() {
  return formatNames(isWritten);
}

void writeFrame(const std::string& path, Format format, const Frame& frame) {
  checkFrame(frame);
  switch (format) {
    case Format::Csv:
      writeFileAtomic(path, csvText(frame));
      return;
    case Format::Vtp:
      writeFileAtomic(path, vtpText(frame));
      return;
    case Format::Vti:
      writeFileAtomic(path, vtiText(path, frame));
      return;
    case Format::H5Part:
      writeFileAtomic(path, h5partImage(path, frame));
      return;
    default:
      throw UsageError(path + ": cannot write format '" + toString(format) + "' (writes " +
                       writtenFormats() + ")");
  }
}

}  // namespace wctgv::particles
