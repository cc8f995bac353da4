// What OpenFOAM wrote into a case: its time directories and fields on the mesh, serial or
// decomposed. A decomposed case (processor*/ beside the case's own constant/polyMesh, as
// decomposePar leaves it) is read directly: each processor's fields are scattered to the global
// cells through its cellProcAddressing, so no reconstructPar is needed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "foam/field_reader.hpp"
#include "foam/mesh.hpp"

namespace wctgv::foam {

struct TimeDir {
  std::string name;  // as OpenFOAM named it ("0.05")
  double value;      // dimensional time
};

// The subdirectories of `dir` whose names are numbers, sorted by value.
std::vector<TimeDir> listTimes(const std::string& dir);

// OpenFOAM's -time syntax: comma- or space-separated items, each a time ("0.1"), a range
// ("0.1:0.5", ":0.5", "0.5:"), "latest" or "all". Times match to 1e-9 relative, as OpenFOAM's
// time comparisons do. UsageError naming --time for a malformed item or one that matches nothing.
std::vector<TimeDir> selectTimes(const std::vector<TimeDir>& times, const std::string& spec);

// The time (dimensional) of an OpenFOAM solver's log's last "Time = X" line, the one it prints at
// each step: how far a running solver has come, or where a dead one died; none before the first.
std::optional<double> lastLoggedTime(const std::string& logPath);

class CaseReader {
 public:
  explicit CaseReader(std::string casePath);  // reads the mesh

  const std::string& path() const { return path_; }
  bool decomposed() const { return processors_ > 0; }
  int processors() const { return processors_; }
  const PolyMesh& mesh() const { return mesh_; }
  const std::vector<TimeDir>& times() const { return times_; }

  bool hasField(const TimeDir& time, const std::string& name) const;
  // The field on the global cells (components per cell). InputError when a file's list does not
  // have one value per cell of its mesh.
  FieldFile field(const TimeDir& time, const std::string& name) const;

 private:
  std::string fieldPath(int processor, const TimeDir& time, const std::string& name) const;
  std::string path_;
  int processors_ = 0;
  PolyMesh mesh_;
  std::vector<std::vector<label>> cellAddressing_;  // per processor: local cell -> global cell
  std::vector<TimeDir> times_;
};

}  // namespace wctgv::foam
