// What the tests that run the programs (photic-render, photic-compare,
// photic) share: reading a whole file and quoting a word for /bin/sh.
#pragma once
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace photic::testing {

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Single quotes, with embedded ones closed, escaped and reopened.
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace photic::testing
