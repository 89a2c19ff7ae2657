// Internal to the stages that read PNG files: whether a PNG file is whole,
// from its chunk lengths alone. libpng decodes a file cut short up to where
// it ends and fails there with a longjmp, which leaks what OpenImageIO's
// reader holds and prints "libpng error" to stderr; checking the chunks
// against the file's size first reports the truncation without decoding.
#pragma once
#include <string>

namespace photic::detail {

// Whether the file starts with the 8-byte PNG signature.
bool hasPngSignature(const std::string& path);

// "" when, after the signature, every chunk (4-byte length, 4-byte type,
// data, 4-byte CRC) lies inside the file up to an IEND chunk; otherwise the
// problem in a few words (e.g. "truncated PNG file (a chunk runs past the
// end of the file)"). CRCs and contents are left to the decoder.
std::string pngChunkProblem(const std::string& path);

}  // namespace photic::detail
