// H5Part and PySPH's .hdf5 output through HDF5's own C API (it handles the datasets' types,
// chunking and gzip filters). H5Part: groups Step#k of 1-D datasets, the step's TimeValue an
// attribute of its group. PySPH: particles/<array>/arrays/<property>, the time in solver_data's
// attribute t.
#include <hdf5.h>

#include <algorithm>
#include <filesystem>
#include <functional>

#include "core/error.hpp"
#include "particles/readers.hpp"

namespace wctgv::particles {
namespace {

// One HDF5 identifier, closed by the function that fits its kind.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle& operator=(Handle&&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

Handle openFile(const std::string& file) {
  // HDF5 prints its error stack on stderr by default; the toolkit reports one line itself.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw IoError(file + ": cannot read (no such file)");
  Handle f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!f.ok()) throw InputError(file + ": not an HDF5 file (or a damaged one)");
  return f;
}

std::vector<std::string> members(hid_t group) {
  std::vector<std::string> names;
  H5G_info_t info;
  if (H5Gget_info(group, &info) < 0) return names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t n = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0,
                                         H5P_DEFAULT);
    if (n < 0) continue;
    std::string name(static_cast<std::size_t>(n) + 1, '\0');
    H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(),
                       H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(n));
    names.push_back(name);
  }
  return names;
}

bool isGroup(hid_t parent, const std::string& name) {
  H5O_info_t info;
#if H5_VERSION_GE(1, 12, 0)
  if (H5Oget_info_by_name3(parent, name.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0)
    return false;
#else
  if (H5Oget_info_by_name(parent, name.c_str(), &info, H5P_DEFAULT) < 0) return false;
#endif
  return info.type == H5O_TYPE_GROUP;
}

// A numeric scalar (or one-element) attribute, converted to double by HDF5.
std::optional<double> numberAttribute(hid_t object, const char* name) {
  if (H5Aexists(object, name) <= 0) return std::nullopt;
  Handle a(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
  if (!a.ok()) return std::nullopt;
  Handle type(H5Aget_type(a.get()), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) return std::nullopt;
  Handle space(H5Aget_space(a.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) return std::nullopt;
  double v = 0.0;
  if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0) return std::nullopt;
  return v;
}

// Every numeric dataset of `group` as an array: a 1-D one of n values (n / `stride` tuples of
// `stride` components where `strideOf` gives one), an n x k one of k components. Empty datasets
// (PySPH's properties that are not stored) are left out.
void readDatasets(hid_t group, const std::string& where, Frame& frame,
                  const std::function<int(hid_t)>& strideOf) {
  for (const std::string& name : members(group)) {
    if (isGroup(group, name)) continue;
    Handle d(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!d.ok()) continue;
    Handle type(H5Dget_type(d.get()), H5Tclose);
    const H5T_class_t cls = H5Tget_class(type.get());
    if (cls != H5T_FLOAT && cls != H5T_INTEGER) continue;
    Handle space(H5Dget_space(d.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 1 || rank > 2) continue;
    hsize_t dims[2] = {0, 1};
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    const std::size_t total = static_cast<std::size_t>(dims[0] * dims[1]);
    if (total == 0) continue;
    Array a;
    a.components = rank == 2 ? static_cast<int>(dims[1]) : std::max(1, strideOf(d.get()));
    a.values.resize(total);
    if (H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.values.data()) < 0)
      throw InputError(frame.source + ": dataset " + where + "/" + name + " cannot be read");
    frame.arrays[name] = std::move(a);
  }
}

// The particle count: x's length where there is an x, else the first array's tuples.
void countParticles(Frame& frame) {
  const auto x = frame.arrays.find("x");
  const Array* a = x != frame.arrays.end()       ? &x->second
                   : frame.arrays.empty() ? nullptr
                                          : &frame.arrays.begin()->second;
  if (!a) throw InputError(frame.source + ": no numeric particle data");
  frame.count = a->values.size() / static_cast<std::size_t>(a->components);
}

std::string stepName(int step) { return "Step#" + std::to_string(step); }

}  // namespace

std::vector<H5PartStep> h5partSteps(const std::string& file) {
  const Handle f = openFile(file);
  std::vector<H5PartStep> steps;
  for (const std::string& name : members(f.get())) {
    if (name.rfind("Step#", 0) != 0 || !isGroup(f.get(), name)) continue;
    const std::string k = name.substr(5);
    if (k.empty() || k.size() > 9 || k.find_first_not_of("0123456789") != std::string::npos)
      continue;
    H5PartStep s;
    s.step = std::stoi(k);
    Handle g(H5Gopen2(f.get(), name.c_str(), H5P_DEFAULT), H5Gclose);
    for (const char* attr : {"TimeValue", "Time", "time"})
      if (!s.time) s.time = numberAttribute(g.get(), attr);
    steps.push_back(s);
  }
  if (steps.empty())
    throw InputError(file + ": no Step#k group (not an H5Part file" +
                     (H5Lexists(f.get(), "particles", H5P_DEFAULT) > 0
                          ? std::string("; its 'particles' group is PySPH's: --format pysph)")
                          : std::string(")")));
  std::sort(steps.begin(), steps.end(),
            [](const H5PartStep& a, const H5PartStep& b) { return a.step < b.step; });
  return steps;
}

Frame readH5PartStep(const std::string& file, int step) {
  const Handle f = openFile(file);
  const std::string name = stepName(step);
  if (H5Lexists(f.get(), name.c_str(), H5P_DEFAULT) <= 0 || !isGroup(f.get(), name))
    throw InputError(file + ": no group " + name);
  Handle g(H5Gopen2(f.get(), name.c_str(), H5P_DEFAULT), H5Gclose);
  Frame frame;
  frame.source = file + ":" + name;
  for (const char* attr : {"TimeValue", "Time", "time"})
    if (!frame.time) frame.time = numberAttribute(g.get(), attr);
  readDatasets(g.get(), name, frame, [](hid_t) { return 1; });
  countParticles(frame);
  return frame;
}

Frame readPysph(const std::string& file, const std::string& particleArray) {
  const Handle f = openFile(file);
  if (H5Lexists(f.get(), "particles", H5P_DEFAULT) <= 0 || !isGroup(f.get(), "particles"))
    throw InputError(file + ": no group 'particles' (not a PySPH output file)");
  Handle particles(H5Gopen2(f.get(), "particles", H5P_DEFAULT), H5Gclose);
  std::vector<std::string> names;
  for (const std::string& n : members(particles.get()))
    if (isGroup(particles.get(), n)) names.push_back(n);
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  std::string chosen = particleArray;
  if (chosen.empty()) {
    if (names.size() == 1) chosen = names[0];
    else if (std::find(names.begin(), names.end(), "fluid") != names.end()) chosen = "fluid";
    else if (names.empty()) throw InputError(file + ": no particle array in 'particles'");
    else
      throw InputError(file + ": particle arrays " + list +
                       " and none is 'fluid': name the one to measure");
  } else if (std::find(names.begin(), names.end(), chosen) == names.end()) {
    throw InputError(file + ": no particle array '" + chosen + "' (the file has " + list + ")");
  }
  Frame frame;
  frame.source = names.size() == 1 ? file : file + " (particle array " + chosen + ")";
  const std::string arrays = "particles/" + chosen + "/arrays";
  if (H5Lexists(particles.get(), (chosen + "/arrays").c_str(), H5P_DEFAULT) <= 0)
    throw InputError(file + ": no group " + arrays);
  Handle g(H5Gopen2(f.get(), arrays.c_str(), H5P_DEFAULT), H5Gclose);
  // PySPH keeps a property of k values per particle flat, with a 'stride' attribute of k.
  readDatasets(g.get(), arrays, frame, [](hid_t d) {
    const auto s = numberAttribute(d, "stride");
    return s && *s >= 1 && *s <= 1024 ? static_cast<int>(*s) : 1;
  });
  countParticles(frame);
  if (H5Lexists(f.get(), "solver_data", H5P_DEFAULT) > 0) {
    Handle s(H5Oopen(f.get(), "solver_data", H5P_DEFAULT), H5Oclose);
    if (s.ok()) frame.time = numberAttribute(s.get(), "t");
  }
  return frame;
}

}  // namespace wctgv::particles
