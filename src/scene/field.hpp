// One parameter of a parameter set (the Scene's top level, SphParams): its key and comment in
// system/wctgvDict, how its value is written and set, and for a number the range it must lie in.
// A set's table of fields is the one list of its keys: wctgvDict is written and read from it,
// unknown keys are rejected against it, and a study's parameter columns are its keys.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/text.hpp"

namespace wctgv {

// The interval a number must lie in; an infinite end means only "finite".
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool loOpen = false, hiOpen = false;

  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range leftOpen(double a, double b) { return {a, b, true, false}; }  // (a, b]
  static Range open(double a, double b) { return {a, b, true, true}; }
  static Range atLeast(double a) {
    return {a, std::numeric_limits<double>::infinity(), false, false};
  }
  static Range above(double a) { return {a, std::numeric_limits<double>::infinity(), true, false}; }

  bool contains(double v) const {
    return std::isfinite(v) && (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
  }
  // "a value in [0, 1]", "a finite value > 0".
  std::string text() const {
    if (std::isinf(hi)) return std::string("a finite value ") + (loOpen ? "> " : ">= ") + num(lo);
    return std::string("a value in ") + (loOpen ? "(" : "[") + num(lo) + ", " + num(hi) +
           (hiOpen ? ")" : "]");
  }

 private:
  static std::string num(double v) { return shortestText(v); }
};

enum class FieldKind { Number, Integer, Switch, Choice, Text };

template <class S>
struct Field {
  std::string key;  // in wctgvDict
  std::string doc;  // its comment there, one line
  FieldKind kind = FieldKind::Number;
  std::function<std::string(const S&)> text;  // as wctgvDict writes it
  // Number, Integer, Switch (0 or 1).
  std::function<void(S&, double)> setNumber;
  // Choice: the word; UsageError naming `what` and the choices on an unknown one. Text: the
  // string as given (wctgvDict writes it quoted).
  std::function<void(S&, const std::string& word, const std::string& what)> setWord;
  std::optional<Range> range;  // Number: what validation accepts
  bool infinity = false;       // Number: "inf" is a value (Reynolds: inviscid)
  bool foamOnly = false;       // only the OpenFOAM case reads it; the particle solver ignores it
  bool optional = false;       // may be absent from wctgvDict (added after cases were written)
  std::function<double(const S&)> number;  // Number, Integer, Switch
};

// A table's entry by key; nullptr when it has none.
template <class S>
const Field<S>* findField(const std::vector<Field<S>>& table, const std::string& key) {
  for (const auto& f : table)
    if (f.key == key) return &f;
  return nullptr;
}

// InvalidParameter naming `prefix + key` for the first number of `s` outside its range.
template <class S>
void checkRanges(const std::vector<Field<S>>& table, const S& s, const std::string& prefix) {
  for (const auto& f : table)
    if (f.range && !f.range->contains(f.number(s)))
      throw InvalidParameter(f.key, prefix + f.key + ": expected " + f.range->text() + ", got " +
                                        shortestText(f.number(s)));
}

namespace field {

// `ref(s)` is the member: s.delta, or s.scales.mach for a nested one.
template <class S, class Ref>
Field<S> number(const char* key, Ref ref, const char* doc, std::optional<Range> range = {}) {
  Field<S> f;
  f.key = key;
  f.doc = doc;
  f.kind = FieldKind::Number;
  f.range = range;
  f.number = [ref](const S& s) { return ref(const_cast<S&>(s)); };
  f.text = [ref](const S& s) {
    const double v = ref(const_cast<S&>(s));
    return std::isinf(v) && v > 0 ? std::string("inf") : shortestText(v);
  };
  f.setNumber = [ref](S& s, double v) { ref(s) = v; };
  return f;
}
template <class S>
Field<S> number(const char* key, double S::*m, const char* doc, std::optional<Range> range = {}) {
  return number<S>(
      key, [m](S& s) -> double& { return s.*m; }, doc, range);
}

// The same number, for which "inf" is also a value.
template <class S>
Field<S> orInfinity(Field<S> f) {
  f.infinity = true;
  return f;
}

// The same field, taking its default where wctgvDict lacks it: for a key added to a set, so that
// cases written before it still read.
template <class S>
Field<S> optional(Field<S> f) {
  f.optional = true;
  return f;
}

// The same field, read by the OpenFOAM case alone.
template <class S>
Field<S> foamOnly(Field<S> f) {
  f.foamOnly = true;
  return f;
}

template <class S>
Field<S> integer(const char* key, int S::*m, const char* doc) {
  Field<S> f;
  f.key = key;
  f.doc = doc;
  f.kind = FieldKind::Integer;
  f.number = [m](const S& s) { return static_cast<double>(s.*m); };
  f.text = [m](const S& s) { return std::to_string(s.*m); };
  f.setNumber = [m](S& s, double v) { s.*m = static_cast<int>(v); };
  return f;
}

template <class S>
Field<S> onOff(const char* key, bool S::*m, const char* doc) {
  Field<S> f;
  f.key = key;
  f.doc = doc;
  f.kind = FieldKind::Switch;
  f.number = [m](const S& s) { return s.*m ? 1.0 : 0.0; };
  f.text = [m](const S& s) { return std::string(s.*m ? "true" : "false"); };
  f.setNumber = [m](S& s, double v) { s.*m = v != 0.0; };
  return f;
}

// `name(value)` is the word of a value, `parse(word, what)` the value of a word.
template <class S, class E, class Name, class Parse>
Field<S> choice(const char* key, E S::*m, Name name, Parse parse, const char* doc) {
  Field<S> f;
  f.key = key;
  f.doc = doc;
  f.kind = FieldKind::Choice;
  f.text = [m, name](const S& s) { return std::string(name(s.*m)); };
  f.setWord = [m, parse](S& s, const std::string& word, const std::string& what) {
    s.*m = parse(word, what);
  };
  return f;
}

// A field of a nested set (Scene::sph's delta) as a field of the outer one, under its own key.
template <class S, class P>
Field<S> within(P S::*m, const Field<P>& f) {
  Field<S> g;
  g.key = f.key;
  g.doc = f.doc;
  g.kind = f.kind;
  g.range = f.range;
  g.infinity = f.infinity;
  g.foamOnly = f.foamOnly;
  g.optional = f.optional;
  if (f.text) g.text = [m, t = f.text](const S& s) { return t(s.*m); };
  if (f.number) g.number = [m, n = f.number](const S& s) { return n(s.*m); };
  if (f.setNumber) g.setNumber = [m, set = f.setNumber](S& s, double v) { set(s.*m, v); };
  if (f.setWord)
    g.setWord = [m, set = f.setWord](S& s, const std::string& w, const std::string& what) {
      set(s.*m, w, what);
    };
  return g;
}

// A free string: a command line, a list of names. Checked by the set's validate(), not here.
template <class S>
Field<S> text(const char* key, std::string S::*m, const std::string& doc) {
  Field<S> f;
  f.key = key;
  f.doc = doc;
  f.kind = FieldKind::Text;
  f.text = [m](const S& s) { return s.*m; };
  f.setWord = [m](S& s, const std::string& word, const std::string&) { s.*m = word; };
  return f;
}

}  // namespace field
}  // namespace wctgv
