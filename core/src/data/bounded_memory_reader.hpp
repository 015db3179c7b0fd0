#pragma once
// An in-memory input for OpenImageIO's plugins that never reads outside its bytes.
#include <algorithm>
#include <cstdint>
#include <cstring>

#include <OpenImageIO/filesystem.h>

namespace sosvr {

// OpenImageIO 2.4's memory reader does not refuse a negative offset: an EXR whose line offset table points before
// the file made it read from before the buffer (fuzz_image, a heap overflow under ASan). Reads outside the bytes
// return nothing, as at the end of a file.
class BoundedMemoryReader final : public OIIO::Filesystem::IOMemReader {
 public:
  using IOMemReader::IOMemReader;
  size_t read(void* buffer, size_t size) override {
    const size_t n = pread(buffer, size, m_pos);
    m_pos += static_cast<int64_t>(n);
    return n;
  }
  size_t pread(void* buffer, size_t size, int64_t offset) override {
    const auto length = static_cast<int64_t>(m_buf.size());
    if (offset < 0 || offset >= length) return 0;
    const size_t n = std::min(size, static_cast<size_t>(length - offset));
    std::memcpy(buffer, m_buf.data() + offset, n);
    return n;
  }
};

}  // namespace sosvr
