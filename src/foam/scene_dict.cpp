#include "foam/scene_dict.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "foam/format.hpp"

namespace wctgv::foam {
namespace {

// A Text value as a dictionary string; the tokenizer has no escapes, so a '"' cannot be written.
std::string quoted(const std::string& text) {
  WCTGV_ASSERT(text.find('"') == std::string::npos, "validated: no '\"' in a text field");
  return '"' + text + '"';
}

// "key             value;                  // doc"
template <class S>
void writeFields(std::string& t, const std::vector<Field<S>>& table, const S& s,
                 const std::string& indent,
                 const std::function<bool(const Field<S>&)>& skip = {}) {
  for (const auto& f : table) {
    if (skip && skip(f)) continue;
    std::string k = f.key;
    k.resize(std::max<std::size_t>(16, k.size() + 1), ' ');
    std::string v = (f.kind == FieldKind::Text ? quoted(f.text(s)) : f.text(s)) + ";";
    if (v.size() < 24) v.resize(24, ' ');  // a longer value (a command) is written whole
    t += indent + k + v + "// " + f.doc + "\n";
  }
}

// Each entry of the table from `d`, with the same checks as for flags, reported at the entry's
// line; `prefix` ("sph.") names the block in messages.
template <class S>
void readFields(const Dictionary& d, const std::vector<Field<S>>& table, S& s,
                const std::string& prefix) {
  for (const auto& f : table) {
    const char* key = f.key.c_str();
    if (f.optional && !d.find(key)) continue;
    switch (f.kind) {
      case FieldKind::Number: {
        const auto& e = d.require(key);
        if (f.infinity && e.value.size() == 1 && e.value[0].kind == Token::Kind::Word &&
            e.value[0].text == "inf")
          f.setNumber(s, std::numeric_limits<double>::infinity());
        else
          f.setNumber(s, d.scalar(key));
        break;
      }
      case FieldKind::Integer:
        f.setNumber(s, static_cast<double>(std::max(-1L, std::min(d.integer(key), 1L << 30))));
        break;
      case FieldKind::Switch: {
        const std::string word = d.word(key);
        if (word != "true" && word != "false")
          throw InputError(where(d, d.require(key)) + "expected true or false, got '" + word + "'");
        f.setNumber(s, word == "true" ? 1.0 : 0.0);
        break;
      }
      case FieldKind::Choice:
      case FieldKind::Text:
        try {
          f.setWord(s, d.word(key), prefix + f.key);
        } catch (const UsageError& e) {
          throw InputError(where(d, d.require(key)) + e.what());
        }
        break;
    }
  }
}

template <class S>
std::vector<std::string> keysOf(const std::vector<Field<S>>& table) {
  std::vector<std::string> keys;
  for (const auto& f : table) keys.push_back(f.key);
  return keys;
}

}  // namespace

std::string sceneDictPath(const std::string& casePath) {
  return casePath + "/system/wctgvDict";
}

std::string sceneDictText(const Scene& s) {
  std::string t = header("dictionary", "system", "wctgvDict");
  t += "// The scene of this case, written by `wctgv init`. Every later wctgv step reads it from\n"
       "// here. Times are dimensionless (units of length/velocity); the OpenFOAM files hold the\n"
       "// dimensional values derived from it.\n\n";
  writeFields(t, sceneFields(), s, "");
  for (const auto& block : sceneBlocks()) {
    t += "\n// " + block.comment + "\n" + block.name + "\n{\n";
    // Keys that mean nothing under the block's preset are not written: reading them back would
    // refuse a value other than the preset's.
    writeFields<Scene>(t, block.fields, s, "    ", [&](const Field<Scene>& f) {
      return block.ignored && !block.ignored(s, f.key).empty();
    });
    t += "}\n";
  }
  return t;
}

Scene sceneFromDict(const Dictionary& d) {
  std::vector<std::string> keys = keysOf(sceneFields());
  keys.insert(keys.begin(), "FoamFile");
  for (const auto& block : sceneBlocks()) keys.push_back(block.name);
  d.rejectUnknown(keys);
  Scene s;
  readFields(d, sceneFields(), s, "");
  for (const auto& block : sceneBlocks()) {
    if (!d.find(block.name)) continue;  // absent: the defaults
    const Dictionary& sub = d.subDict(block.name);
    sub.rejectUnknown(keysOf(block.fields));
    if (!block.presetKey.empty()) {
      // The preset key first: its value selects every other key's default.
      const Field<Scene>* key = findField(block.fields, block.presetKey);
      WCTGV_ASSERT(key, "a block's preset key is one of its fields");
      readFields(sub, std::vector<Field<Scene>>{*key}, s, block.name + ".");
      block.preset(s);
    }
    const Scene preset = s;
    readFields(sub, block.fields, s, block.name + ".");
    // A key the preset ignores is refused unless it says what the preset has anyway (a case file
    // written before the presets): no value that would silently change nothing.
    if (block.ignored)
      for (const auto& f : block.fields)
        if (const auto* e = sub.find(f.key); e && f.text(s) != f.text(preset))
          if (const std::string why = block.ignored(s, f.key); !why.empty())
            throw InputError(where(sub, *e) + block.name + "." + f.key + " " + why);
    try {
      block.validate(s);
    } catch (const InvalidParameter& e) {
      throw InputError(where(sub, sub.require(e.key())) + e.what());
    }
  }
  try {
    s.validate();
  } catch (const InvalidParameter& e) {
    throw InputError(where(d, d.require(e.key())) + e.what());
  }
  return s;
}

void writeScene(const std::string& casePath, const Scene& scene) {
  writeFileAtomic(sceneDictPath(casePath), sceneDictText(scene));
}

Scene readScene(const std::string& casePath) {
  return sceneFromDict(Dictionary::read(sceneDictPath(casePath)));
}

}  // namespace wctgv::foam
