#include "particles/readers.hpp"

#include "core/error.hpp"
#include "core/fs.hpp"

namespace wctgv::particles {

Frame readFrame(const std::string& file, Format format, const std::string& particleArray) {
  if (format == Format::Auto) format = formatOfFile(file);
  switch (format) {
    case Format::Auto:
      throw UsageError(file +
                       ": the extension names no particle format (.csv, .vtp, .vtu, .vtk, .pvd, "
                       ".h5part, .h5, .hdf5): give the format");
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
    case Format::Vti:
      throw InputError(file + ": VTK ImageData (.vti) is what the toolkit writes for mesh codes, "
                              "not a particle file it reads");
    case Format::Npz:
      // numpy.savez of Python dicts: the particle arrays are pickled objects inside the zip,
      // which only a Python unpickler reads.
      throw InputError(file +
                       ": PySPH's .npz output (pickled Python objects) is not read; run PySPH "
                       "with h5py installed, which writes .hdf5");
  }
  throw UsageError(file + ": unknown format");
}

}  // namespace wctgv::particles
