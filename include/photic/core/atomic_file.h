// Never a half-written output: every file is written to a temporary sibling
// and renamed over the target only once the writer has succeeded.
#pragma once
#include <functional>
#include <string>

namespace photic {

// Calls write(tmpPath) with a temporary path in the target's directory that
// keeps the target's extension (so format-by-extension writers still work),
// then renames it onto `path`. If write throws, or the rename fails, the
// temporary file is removed and an InputError naming `path` is thrown; an
// existing file at `path` is left untouched.
void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string& tmpPath)>& write);

// Convenience for text/binary payloads held in memory.
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace photic
