#include "fuzz_entry.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "foam/dictionary.hpp"
#include "foam/field_reader.hpp"
#include "foam/foam_file.hpp"
#include "foam/mesh.hpp"
#include "foam/mesh_reader.hpp"
#include "foam/scene_dict.hpp"
#include "particles/fields.hpp"
#include "particles/readers.hpp"

namespace wctgv::fuzz {
namespace {

namespace fs = std::filesystem;

void foamFile(std::string text) {
  foam::FoamFile f = foam::FoamFile::fromText(std::move(text), fileNameOf(Target::FoamFile));
  // The list readers are what the mesh and field readers are built on: drive each one the
  // class calls for, and the generic entry skipper on anything else.
  const std::string& c = f.foamClass();
  if (c == "vectorField") {
    f.readScalars(3, "points");
  } else if (c == "scalarField") {
    f.readScalars(1, "values");
  } else if (c == "labelList") {
    f.readLabels("labels");
  } else if (c == "faceList") {
    std::vector<std::int32_t> offsets, labels;
    f.readFaces(offsets, labels, "faces");
  } else if (c == "faceCompactList") {
    f.readLabels("offsets");
    f.readLabels("labels");
  } else {
    foam::Token t;
    while (f.tokens().next(t))
      if (!(t.kind == foam::Token::Kind::Punct && t.text == ";")) f.skipValue(t.text, t.line);
  }
}

void dictionary(std::string_view text) {
  const foam::Dictionary d = foam::Dictionary::parse(text, fileNameOf(Target::Dictionary));
  foam::sceneFromDict(d);
}

// readPolyMesh reads a directory: the input replaces the one file its header's `object` names
// (points when it names none) in a valid 6 x 6 mesh written once per process, so each polyMesh
// file is fuzzed against consistent companions and the cross-file checks are reached.
class MeshDir {
 public:
  MeshDir() {
    std::string pattern = (fs::temp_directory_path() / "wctgv-fuzz-mesh-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) std::abort();
    dir_ = pattern;
    foam::writePolyMesh(dir_, foam::periodicSquare(6, 1.0), FoamFormat::Ascii);
    for (const char* f : {"points", "faces", "owner", "neighbour", "boundary"}) {
      std::ifstream in(dir_ + "/" + f, std::ios::binary);
      reference_.push_back({f, std::string(std::istreambuf_iterator<char>(in), {})});
    }
  }
  ~MeshDir() {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  void run(const std::string& input) {
    std::string object = "points";
    try {
      const foam::FoamFile header = foam::FoamFile::fromText(input, "header");
      if (const auto* e = header.header().find("object"); e && e->value.size() == 1)
        for (const auto& [name, text] : reference_)
          if (e->value[0].text == name) object = name;
    } catch (const Error&) {
    }
    write(object, input);
    struct Restore {
      MeshDir& m;
      std::string object;
      ~Restore() {
        for (const auto& [name, text] : m.reference_)
          if (name == object) m.write(name, text);
      }
    } restore{*this, object};
    const foam::PolyMesh mesh = foam::readPolyMesh(dir_);
    foam::requirePeriodic2D(mesh, dir_);
  }

 private:
  void write(const std::string& name, const std::string& text) {
    std::ofstream out(dir_ + "/" + name, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  }
  std::string dir_;
  std::vector<std::pair<std::string, std::string>> reference_;
};

}  // namespace

const std::vector<Target>& allTargets() {
  static const std::vector<Target> all{Target::FoamFile,    Target::Field,  Target::Dictionary,
                                       Target::Mesh,        Target::ParticleCsv,
                                       Target::VtkXml,      Target::LegacyVtk};
  return all;
}

std::string name(Target target) {
  switch (target) {
    case Target::FoamFile:
      return "foam_file";
    case Target::Field:
      return "field";
    case Target::Dictionary:
      return "dictionary";
    case Target::Mesh:
      return "mesh";
    case Target::ParticleCsv:
      return "particle_csv";
    case Target::VtkXml:
      return "vtk_xml";
    case Target::LegacyVtk:
      return "legacy_vtk";
  }
  return "?";
}

std::string fileNameOf(Target target) {
  switch (target) {
    case Target::FoamFile:
      return "fuzz/constant/polyMesh/file";
    case Target::Field:
      return "fuzz/0/U";
    case Target::Dictionary:
      return "fuzz/system/wctgvDict";
    case Target::Mesh:
      return "wctgv-fuzz-mesh-";
    case Target::ParticleCsv:
      return "fuzz/particles.csv";
    case Target::VtkXml:
      return "fuzz/particles.vtp";
    case Target::LegacyVtk:
      return "fuzz/particles.vtk";
  }
  return "?";
}

std::optional<Rejection> run(Target target, const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    switch (target) {
      case Target::FoamFile:
        foamFile(std::move(text));
        break;
      case Target::Field:
        foam::parseField(std::move(text), fileNameOf(Target::Field));
        break;
      case Target::Dictionary:
        dictionary(text);
        break;
      case Target::Mesh: {
        static MeshDir mesh;
        mesh.run(text);
        break;
      }
      // Each particle reader, then the field resolver on what it read (its lookups of vector
      // components and its length checks see the reader's arrays as they come).
      case Target::ParticleCsv:
        particles::resolveFields(particles::readCsv(text, fileNameOf(target)));
        break;
      case Target::VtkXml:
        if (text.find("\"Collection\"") != std::string::npos)
          particles::readPvd(text, fileNameOf(target));
        else
          particles::resolveFields(particles::readVtkXml(text, fileNameOf(target)));
        break;
      case Target::LegacyVtk:
        particles::resolveFields(particles::readLegacyVtk(text, fileNameOf(target)));
        break;
    }
  } catch (const Error& e) {
    return Rejection{e.exitCode(), e.what()};
  }
  return std::nullopt;
}

}  // namespace wctgv::fuzz
