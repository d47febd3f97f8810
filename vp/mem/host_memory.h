// Backing store of a memory model: one contiguous host mapping reserved
// with MAP_NORESERVE, so a 512 MiB DDR costs host memory only for the pages
// the simulation touches (zero-filled on first touch). Contiguous storage is
// what DMI and, later, the ISS's direct RAM mapping need.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace vp {

class HostMemory {
 public:
  explicit HostMemory(uint64_t size);
  ~HostMemory();
  HostMemory(const HostMemory&) = delete;
  HostMemory& operator=(const HostMemory&) = delete;

  uint64_t size() const { return size_; }
  uint8_t* data() { return data_; }
  const uint8_t* data() const { return data_; }
  bool contains(uint64_t offset, uint64_t length) const {
    return offset <= size_ && length <= size_ - offset;
  }
  void read(uint64_t offset, void* dst, size_t length) const;
  void write(uint64_t offset, const void* src, size_t length);
  // Copies a whole file to `offset`; throws std::runtime_error naming the
  // file if it cannot be read or does not fit.
  uint64_t load_file(const std::string& path, uint64_t offset);

 private:
  uint64_t size_;
  uint8_t* data_;
};

}  // namespace vp
