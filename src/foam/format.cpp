#include "foam/format.hpp"

#include "core/text.hpp"

namespace wctgv::foam {

std::string number(double value) {
  return shortestText(value);
}

std::string header(const std::string& foamClass, const std::string& location,
                   const std::string& object, const std::string& format, const std::string& note) {
  std::string s =
      "/*--------------------------------*- C++ -*----------------------------------*\\\n"
      "  Written by wctgv (weakly-compressible Taylor-Green vortex, SPHERIC Test 22)\n"
      "\\*---------------------------------------------------------------------------*/\n"
      "FoamFile\n{\n    version     2.0;\n    format      " +
      format + ";\n";
  if (format == "binary") s += "    arch        \"LSB;label=32;scalar=64\";\n";
  s += "    class       " + foamClass + ";\n";
  if (!note.empty()) s += "    note        \"" + note + "\";\n";
  if (!location.empty()) s += "    location    \"" + location + "\";\n";
  s += "    object      " + object +
       ";\n}\n"
       "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
  return s;
}

}  // namespace wctgv::foam
