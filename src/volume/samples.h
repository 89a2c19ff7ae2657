// What the volume readers share (internal to the volume module): the error
// style, sample types and their decoding, inflating, base64, the grid checks
// and the small text parsing of the headers. Every reader checks each count
// a header gives against the bytes that follow before it allocates for it,
// so no file can make it read out of bounds or allocate without bound.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "photic/volume/volume.h"

namespace photic::volume_io {

// Throws InputError "PATH: problem".
[[noreturn]] void fail(const std::string& path, const std::string& problem);

// The largest volume read: 1024³ samples (4 GiB of floats). Larger scans are
// rare and would not fit the isosurface's working memory anyway.
inline constexpr std::size_t kMaxVoxels = std::size_t(1) << 30;

// The whole file (the common checks of readVolume already passed for the
// file named by the user; a MetaImage data file gets the same checks here).
std::string readFileBytes(const std::string& path);

// ---- samples ------------------------------------------------------------------

enum class SampleType { UInt8, Int8, UInt16, Int16, UInt32, Int32, Float32, Float64 };

int sampleSize(SampleType t);
// A format's own names of the eight types, in SampleType's order.
using SampleTypeNames = std::array<std::string_view, 8>;
// Ours: Volume::sampleType and RawVolumeHeader's names.
inline constexpr SampleTypeNames kSampleTypeNames = {"uint8",  "int8",  "uint16",  "int16",
                                                     "uint32", "int32", "float32", "float64"};
std::string sampleTypeName(SampleType t);
std::optional<SampleType> sampleTypeIn(const SampleTypeNames& names, std::string_view name);
// The names as a list for an error message ("a b c").
std::string listed(const SampleTypeNames& names);

// A double as the nearest float, ±infinity beyond float's range (a
// conversion C++ leaves undefined).
float toFloat(double v);

// Decodes exactly `count` samples from `bytes`; the caller has checked that
// bytes holds count * sampleSize(type).
std::vector<float> decodeSamples(std::string_view bytes, SampleType type, bool bigEndian, std::size_t count);
// The same after checking the size: fewer bytes is "truncated: expected N
// bytes of data, found M", more is a mismatch naming both (a wrong header
// is the usual cause, so it is not read as far as it goes).
std::vector<float> decodeExactly(const std::string& path, std::string_view bytes, SampleType type, bool bigEndian,
                                 std::size_t count);
// ASCII numbers separated by whitespace, each a number in full ("nan"
// allowed: no data): `count` of them, and nothing after them unless
// `restFollows` (a legacy VTK file's further sections).
std::vector<float> parseAsciiSamples(const std::string& path, std::string_view text, std::size_t count,
                                     bool restFollows);

// Unsigned and float scalars of a binary header, bounds-checked by the caller.
std::uint64_t unsignedAt(std::string_view bytes, std::size_t offset, int size, bool bigEndian);

// ---- streams ------------------------------------------------------------------

// A zlib or gzip stream (told apart by its first bytes) inflated in full.
// More than maxBytes out, a truncated or damaged stream: InputError
// naming `what` (e.g. "compressed data").
std::string inflateStream(const std::string& path, std::string_view compressed, std::size_t maxBytes,
                          const std::string& what);
bool isGzip(std::string_view bytes);

// Base64 with whitespace skipped; independently padded pieces one after the
// other (as VTK writes a header and its data) decode as their concatenation.
std::string decodeBase64(const std::string& path, std::string_view text);

// ---- the grid -----------------------------------------------------------------

// dims each ≥ 1 and their product within kMaxVoxels; spacing finite and
// positive; origin finite; each axis finite and non-zero (normalised here).
void checkGrid(const std::string& path, Volume& volume);

// ---- header text --------------------------------------------------------------

std::string_view trim(std::string_view s);
std::string lower(std::string_view s);
std::vector<std::string_view> words(std::string_view s);
std::optional<double> parseReal(std::string_view token);
std::optional<long long> parseInteger(std::string_view token);
// Exactly n numbers in `text`; nullopt if there are more, fewer or a bad one.
std::optional<std::vector<double>> parseReals(std::string_view text, std::size_t n);
// Exactly 3 integers, or exactly 3 finite reals: the dims, spacing, origin
// of a header field, or an InputError naming the field and what it holds.
std::array<int, 3> dimsField(const std::string& path, std::string_view field, std::string_view text);
Vec3 vectorField(const std::string& path, std::string_view field, std::string_view text);
// Printable, one line, short: a quotation of the file for an error message.
std::string quote(std::string_view text);

// "KEY = value" (MetaImage) or "KEY=value" (INRIMAGE): key and value trimmed,
// nullopt for a line without '='.
std::optional<std::pair<std::string_view, std::string_view>> keyValue(std::string_view line);

// Lines of a text header in order, with the offset just past each; `next`
// is where the following line starts.
struct LineCursor {
  std::string_view bytes;
  std::size_t next = 0;
  // The next line without its '\n' (and '\r'); nullopt at the end.
  std::optional<std::string_view> line();
};

}  // namespace photic::volume_io
