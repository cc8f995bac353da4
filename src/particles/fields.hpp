// The toolkit's fields (x, y, u, v, p, rho, mass, volume, h) found in a Frame under the names
// another code gives them: the user's --fields map first, else the names common codes use
// (PySPH, DualSPHysics, VTK writers, the toolkit's own export).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "particles/frame.hpp"

namespace wctgv::particles {

// toolkit name -> the file's name. A file's name "NAME.x" (.y, .z), "NAME[k]" or "NAME:k" is
// one component of a vector array NAME, or a scalar column of exactly that name.
struct FieldMap {
  std::map<std::string, std::string> names;
};

// "u=Vel.x,v=Vel.y,p=Press" (empty text: no entries). UsageError "WHAT: ..." on an entry that is
// not NAME=THEIRS, a name that is not a toolkit field, or one given twice.
FieldMap parseFieldMap(const std::string& text, const std::string& what);

const std::vector<std::string>& toolkitFields();  // x y u v p rho mass volume h

struct Resolved {
  std::vector<double> x, y, u, v;
  std::vector<double> p, rho, mass, volume, h;  // empty where the file has none
};

// x, y, u, v and at least one of p and rho are required; every value finite. InputError
// "SOURCE: ..." (the frame's source) for a missing field, an array of the wrong length, or
// "SOURCE: field p, particle 17: NaN" (particles counted from 0 in the file's order).
Resolved resolveFields(const Frame& frame, const FieldMap& map = {});

}  // namespace wctgv::particles
