// Header-less .raw volumes: the caller's RawVolumeHeader says what the bytes
// are, so the file's size is the only check the data can get, and it must
// match exactly: a longer file almost always means wrong dims or type.
#include "readers.h"
#include "samples.h"

namespace photic::volume_io {

Volume readRaw(const std::string& path, std::string_view bytes, const RawVolumeHeader& header) {
  const std::optional<SampleType> type = sampleTypeIn(kSampleTypeNames, header.sampleType);
  if (!type) fail(path, "unsupported sample type " + quote(header.sampleType) + " (supported: " + listed(kSampleTypeNames) + ")");
  Volume v;
  v.dims = header.dims;
  v.spacing = header.spacing;
  checkGrid(path, v);
  if (bytes.size() < header.headerBytes)
    fail(path, "truncated: the file has " + std::to_string(bytes.size()) + " bytes, fewer than the " +
                   std::to_string(header.headerBytes) + " header bytes to skip");
  v.values = decodeExactly(path, bytes.substr(header.headerBytes), *type, header.bigEndian, v.voxelCount());
  v.sampleType = sampleTypeName(*type);
  return v;
}

}  // namespace photic::volume_io
