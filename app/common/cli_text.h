// What both command-line shells need to report errors alike: the usage error
// (exit code 2) and one-line, lower-case text helpers. Header-only: each shell
// is one small executable.
#pragma once
#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>

namespace photic::cli {

// A flag value that cannot be used: exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Messages are printed on one line, whatever a library put in them.
inline std::string oneLine(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

inline std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace photic::cli
