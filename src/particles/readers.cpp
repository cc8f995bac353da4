#include "particles/readers.hpp"

#include "core/error.hpp"
#include "core/fs.hpp"

namespace wctgv::particles {

Frame readFrame(const std::string& file, Format format, const std::string& particleArray) {
  if (format == Format::Auto) format = formatOfFile(file);
  if (format == Format::Auto)
    throw UsageError(file + ": the extension names no particle format (" + readExtensions() +
                     "): give the format");
  if (!info(format).read) throw InputError(file + ": " + info(format).notRead);
  switch (format) {
    case Format::Csv:
      return readCsv(readFile(file), file);
    case Format::Vtp:
    case Format::Vtu:
      return readVtkXml(readFile(file), file);
    case Format::Vtk:
      return readLegacyVtk(readFile(file), file);
    case Format::Pvd:
      throw InputError(file + ": a .pvd lists a series of files, not particles: read it as a series");
    case Format::H5Part: {
      const auto steps = h5partSteps(file);
      if (steps.size() != 1)
        throw InputError(file + ": " + std::to_string(steps.size()) +
                         " steps (Step#k groups): read it as a series");
      return readH5PartStep(file, steps[0].step);
    }
    case Format::Pysph:
      return readPysph(file, particleArray);
    default:
      break;
  }
  throw UsageError(file + ": unknown format");
}

}  // namespace wctgv::particles
