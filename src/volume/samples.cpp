#include "samples.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <type_traits>

#include "photic/core/error.h"

namespace photic::volume_io {

void fail(const std::string& path, const std::string& problem) { throw InputError(path + ": " + problem); }

std::string readFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot be opened for reading");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) fail(path, "read error");
  return bytes;
}

// ---- samples ------------------------------------------------------------------

float toFloat(double v) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (v > kMax) return std::numeric_limits<float>::infinity();
  if (v < -kMax) return -std::numeric_limits<float>::infinity();
  return float(v);
}

namespace {

constexpr int kSizes[] = {1, 1, 2, 2, 4, 4, 4, 8};

template <class T>
float sampleAt(const unsigned char* p, bool swap) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  T v;
  std::memcpy(&v, b, sizeof(T));
  if constexpr (std::is_same_v<T, double>) return toFloat(v);
  else return float(v);
}

template <class T>
void decodeAll(const unsigned char* p, bool swap, std::size_t count, float* out) {
  for (std::size_t n = 0; n < count; ++n) out[n] = sampleAt<T>(p + n * sizeof(T), swap);
}

std::string bytesCount(std::size_t n) { return std::to_string(n) + (n == 1 ? " byte" : " bytes"); }

}  // namespace

int sampleSize(SampleType t) { return kSizes[int(t)]; }
std::string sampleTypeName(SampleType t) { return std::string(kSampleTypeNames[std::size_t(t)]); }
std::optional<SampleType> sampleTypeIn(const SampleTypeNames& names, std::string_view name) {
  for (std::size_t t = 0; t < names.size(); ++t)
    if (name == names[t]) return SampleType(t);
  return std::nullopt;
}

std::string listed(const SampleTypeNames& names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ' ';
    out += n;
  }
  return out;
}


std::vector<float> decodeSamples(std::string_view bytes, SampleType type, bool bigEndian, std::size_t count) {
  std::vector<float> out(count);
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  const bool swap = bigEndian != (std::endian::native == std::endian::big);
  switch (type) {
    case SampleType::UInt8: decodeAll<std::uint8_t>(p, swap, count, out.data()); break;
    case SampleType::Int8: decodeAll<std::int8_t>(p, swap, count, out.data()); break;
    case SampleType::UInt16: decodeAll<std::uint16_t>(p, swap, count, out.data()); break;
    case SampleType::Int16: decodeAll<std::int16_t>(p, swap, count, out.data()); break;
    case SampleType::UInt32: decodeAll<std::uint32_t>(p, swap, count, out.data()); break;
    case SampleType::Int32: decodeAll<std::int32_t>(p, swap, count, out.data()); break;
    case SampleType::Float32: decodeAll<float>(p, swap, count, out.data()); break;
    case SampleType::Float64: decodeAll<double>(p, swap, count, out.data()); break;
  }
  return out;
}

std::vector<float> decodeExactly(const std::string& path, std::string_view bytes, SampleType type, bool bigEndian,
                                 std::size_t count) {
  const std::size_t expected = count * std::size_t(sampleSize(type));
  if (bytes.size() < expected)
    fail(path, "truncated: expected " + bytesCount(expected) + " of data, found " + std::to_string(bytes.size()));
  if (bytes.size() > expected)
    fail(path, "size mismatch: " + bytesCount(bytes.size()) + " of data where the header's dims and type make " +
                   std::to_string(expected) + " (a wrong header?)");
  return decodeSamples(bytes, type, bigEndian, count);
}

std::vector<float> parseAsciiSamples(const std::string& path, std::string_view text, std::size_t count,
                                     bool restFollows) {
  // Each number takes at least two characters with its separator, so a count
  // beyond that cannot be in the text: refuse before allocating for it.
  if (count > text.size() / 2 + 1)
    fail(path, "truncated: expected " + std::to_string(count) + " ASCII samples, the text holds fewer");
  std::vector<float> out;
  out.reserve(count);
  std::size_t pos = 0;
  while (true) {
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
    if (pos == text.size() || (restFollows && out.size() == count)) break;
    std::size_t end = pos;
    while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end]))) ++end;
    const std::string_view token = text.substr(pos, end - pos);
    pos = end;
    if (out.size() == count)
      fail(path, "size mismatch: more than the " + std::to_string(count) + " ASCII samples the header says");
    const std::string t = lower(token);
    if (t == "nan" || t == "-nan") {
      out.push_back(std::numeric_limits<float>::quiet_NaN());
      continue;
    }
    const std::optional<double> v = parseReal(token);
    if (!v) fail(path, "sample " + std::to_string(out.size()) + " is not a number: " + quote(token));
    out.push_back(toFloat(*v));
  }
  if (out.size() < count)
    fail(path, "truncated: expected " + std::to_string(count) + " ASCII samples, found " + std::to_string(out.size()));
  return out;
}

std::uint64_t unsignedAt(std::string_view bytes, std::size_t offset, int size, bool bigEndian) {
  std::uint64_t v = 0;
  for (int b = 0; b < size; ++b) {
    const auto byte = std::uint64_t(static_cast<unsigned char>(bytes[offset + std::size_t(bigEndian ? b : size - 1 - b)]));
    v = (v << 8) | byte;
  }
  return v;
}

// ---- streams ------------------------------------------------------------------

bool isGzip(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f && static_cast<unsigned char>(bytes[1]) == 0x8b;
}

std::string inflateStream(const std::string& path, std::string_view compressed, std::size_t maxBytes,
                          const std::string& what) {
  z_stream z{};
  // 15 + 32: a zlib or a gzip header, whichever the stream has.
  if (inflateInit2(&z, 15 + 32) != Z_OK) fail(path, "cannot start zlib");
  std::string out;
  std::size_t inPos = 0;
  int rc = Z_OK;
  char chunk[1 << 16];
  while (rc != Z_STREAM_END) {
    if (z.avail_in == 0 && inPos < compressed.size()) {
      const std::size_t n = std::min<std::size_t>(compressed.size() - inPos, 1u << 30);
      z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data() + inPos));
      z.avail_in = uInt(n);
      inPos += n;
    }
    z.next_out = reinterpret_cast<Bytef*>(chunk);
    z.avail_out = sizeof chunk;
    rc = inflate(&z, Z_NO_FLUSH);
    const std::size_t produced = sizeof chunk - z.avail_out;
    if (rc != Z_OK && rc != Z_STREAM_END && !(rc == Z_BUF_ERROR && produced > 0)) {
      inflateEnd(&z);
      if (rc == Z_BUF_ERROR) fail(path, "truncated " + what + ": the stream ends early");
      fail(path, "damaged " + what + " (zlib: " + (z.msg ? z.msg : "error " + std::to_string(rc)) + ")");
    }
    if (out.size() + produced > maxBytes) {
      inflateEnd(&z);
      fail(path, what + " inflates to more than the " + bytesCount(maxBytes) + " expected");
    }
    out.append(chunk, produced);
  }
  inflateEnd(&z);
  return out;
}

std::string decodeBase64(const std::string& path, std::string_view text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  out.reserve(text.size() / 4 * 3);
  int quad[4], have = 0, pads = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    if (c == '=') {
      if (have < 2) fail(path, "bad base64 data: '=' at character " + std::to_string(i));
      ++pads;
      quad[have++] = 0;
    } else {
      const int v = value(c);
      if (v < 0 || pads > 0) fail(path, "bad base64 data: " + quote(text.substr(i, 1)) + " at character " + std::to_string(i));
      quad[have++] = v;
    }
    if (have == 4) {
      const unsigned bits = unsigned(quad[0]) << 18 | unsigned(quad[1]) << 12 | unsigned(quad[2]) << 6 | unsigned(quad[3]);
      const char bytes[3] = {char(bits >> 16), char(bits >> 8 & 0xff), char(bits & 0xff)};
      out.append(bytes, std::size_t(3 - pads));
      have = 0;
      pads = 0;
    }
  }
  if (have != 0) fail(path, "truncated base64 data (" + std::to_string(have) + " characters left over)");
  return out;
}

// ---- the grid -----------------------------------------------------------------

void checkGrid(const std::string& path, Volume& v) {
  std::size_t count = 1;
  for (int a = 0; a < 3; ++a) {
    if (v.dims[a] < 1)
      fail(path, "bad dimensions " + std::to_string(v.dims[0]) + " x " + std::to_string(v.dims[1]) + " x " +
                     std::to_string(v.dims[2]) + " (each must be at least 1)");
    count *= std::size_t(v.dims[a]);  // below 2^30 * 2^31 after each step: no overflow
    if (count > kMaxVoxels)
      fail(path, "too large: " + std::to_string(v.dims[0]) + " x " + std::to_string(v.dims[1]) + " x " +
                     std::to_string(v.dims[2]) + " voxels exceed the limit of 1024^3 (" + std::to_string(kMaxVoxels) + ")");
  }
  const double s[3] = {v.spacing.x, v.spacing.y, v.spacing.z};
  for (double x : s)
    if (!std::isfinite(x) || x <= 0)
      fail(path, "bad spacing " + std::to_string(s[0]) + " " + std::to_string(s[1]) + " " + std::to_string(s[2]) +
                     " (each must be finite and positive)");
  if (!std::isfinite(v.origin.x) || !std::isfinite(v.origin.y) || !std::isfinite(v.origin.z))
    fail(path, "the origin is not finite");
  for (Vec3& axis : v.axes) {
    const double n = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
    if (!std::isfinite(n) || n < 1e-12) fail(path, "degenerate orientation: an axis direction is zero or not finite");
    axis = axis * (1.0 / n);
  }
}

// ---- header text --------------------------------------------------------------

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t pos = 0;
  while (pos < s.size()) {
    while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
    std::size_t end = pos;
    while (end < s.size() && !std::isspace(static_cast<unsigned char>(s[end]))) ++end;
    if (end > pos) out.push_back(s.substr(pos, end - pos));
    pos = end;
  }
  return out;
}

std::optional<double> parseReal(std::string_view t) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> parseInteger(std::string_view t) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  long long v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return v;
}

std::optional<std::vector<double>> parseReals(std::string_view text, std::size_t n) {
  const std::vector<std::string_view> w = words(text);
  if (w.size() != n) return std::nullopt;
  std::vector<double> out;
  for (std::string_view t : w) {
    const std::optional<double> v = parseReal(t);
    if (!v) return std::nullopt;
    out.push_back(*v);
  }
  return out;
}

std::array<int, 3> dimsField(const std::string& path, std::string_view field, std::string_view text) {
  const std::vector<std::string_view> w = words(text);
  std::array<int, 3> dims{};
  for (std::size_t a = 0; a < 3; ++a) {
    const std::optional<long long> v = a < w.size() ? parseInteger(w[a]) : std::nullopt;
    if (w.size() != 3 || !v || *v < 1 || *v > std::numeric_limits<int>::max())
      fail(path, std::string(field) + " must be 3 positive integers, not " + quote(text));
    dims[a] = int(*v);
  }
  return dims;
}

Vec3 vectorField(const std::string& path, std::string_view field, std::string_view text) {
  const std::optional<std::vector<double>> v = parseReals(text, 3);
  if (!v) fail(path, std::string(field) + " must be 3 finite numbers, not " + quote(text));
  return {(*v)[0], (*v)[1], (*v)[2]};
}

std::string quote(std::string_view text) {
  std::string out = "'";
  for (char c : text.substr(0, 40)) out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  if (text.size() > 40) out += "...";
  return out + "'";
}

std::optional<std::pair<std::string_view, std::string_view>> keyValue(std::string_view line) {
  const std::size_t eq = line.find('=');
  if (eq == std::string_view::npos) return std::nullopt;
  return std::pair{trim(line.substr(0, eq)), trim(line.substr(eq + 1))};
}

std::optional<std::string_view> LineCursor::line() {
  if (next >= bytes.size()) return std::nullopt;
  std::size_t eol = bytes.find('\n', next);
  if (eol == std::string_view::npos) eol = bytes.size();
  std::string_view l = bytes.substr(next, eol - next);
  next = eol + 1;
  if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
  return l;
}

}  // namespace photic::volume_io
