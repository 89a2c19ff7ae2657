// Internal to src/scene: the two visitors over a description of a scene
// section's fields (see scene_style_json.cpp's describeStyle): one reads the
// fields through the checked Reader, one writes them into JSON, so a
// section's names are written once for both directions.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "json_reader.h"

namespace photic::detail {

// Reads the fields a description names; unknown keys fail at the end of
// each object (Reader::finish).
class ReadFields {
 public:
  explicit ReadFields(Reader& r) : r_(r) {}
  void number(const char* key, double& v) { r_.number(key, v); }
  void integer(const char* key, int& v) { r_.integer(key, v); }
  void flag(const char* key, bool& v) { r_.boolean(key, v); }
  void text(const char* key, std::string& v) { r_.string(key, v); }
  void seed(const char* key, std::uint64_t& v) {
    if (const json* j = r_.find(key)) {
      if (!j->is_number_unsigned()) r_.fail(r_.field(key) + " must be an integer >= 0 (got " + j->dump() + ")");
      v = j->get<std::uint64_t>();
    }
  }
  template <class Enum, class Parse>
  void name(const char* key, Enum& v, std::string (*)(Enum), Parse parse) {
    if (!r_.has(key)) return;
    std::string s;
    r_.string(key, s);
    try {
      v = parse(s);
    } catch (const std::exception& e) {
      r_.fail(r_.field(key) + ": " + e.what());
    }
  }
  void object(const char* key, const std::function<void(ReadFields&)>& describe) {
    const json* j = r_.find(key);
    if (!j) return;
    Reader sub(*j, r_.field(key), r_.file());
    ReadFields fields(sub);
    describe(fields);
    sub.finish();
  }
  // An array of [a, b] pairs into the members a and b of T.
  template <class T>
  void pairs(const char* key, std::vector<T>& v, double T::*a, double T::*b) {
    const json* j = r_.find(key);
    if (!j) return;
    if (!j->is_array()) r_.fail(r_.field(key) + " must be an array of [a, b] pairs");
    v.clear();
    for (std::size_t i = 0; i < j->size(); ++i) {
      const json& p = (*j)[i];
      const std::string name = r_.field(key) + "[" + std::to_string(i) + "]";
      if (!p.is_array() || p.size() != 2) r_.fail(name + " must be a pair of numbers");
      T t;
      t.*a = r_.toNumber(p[0], name + "[0]");
      t.*b = r_.toNumber(p[1], name + "[1]");
      v.push_back(t);
    }
  }
  Reader& reader() { return r_; }

 private:
  Reader& r_;
};

class WriteFields {
 public:
  void number(const char* key, double& v) { j_[key] = v; }
  void integer(const char* key, int& v) { j_[key] = v; }
  void flag(const char* key, bool& v) { j_[key] = v; }
  void text(const char* key, std::string& v) { j_[key] = v; }
  void seed(const char* key, std::uint64_t& v) { j_[key] = v; }
  template <class Enum, class Parse>
  void name(const char* key, Enum& v, std::string (*show)(Enum), Parse) {
    j_[key] = show(v);
  }
  void object(const char* key, const std::function<void(WriteFields&)>& describe) {
    WriteFields sub;
    describe(sub);
    j_[key] = std::move(sub.j_);
  }
  template <class T>
  void pairs(const char* key, std::vector<T>& v, double T::*a, double T::*b) {
    ojson list = ojson::array();
    for (const T& t : v) list.push_back({t.*a, t.*b});
    j_[key] = std::move(list);
  }
  ojson& json() { return j_; }

 private:
  ojson j_ = ojson::object();
};

}  // namespace photic::detail
