#include "host_memory.h"

#include <sys/mman.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace vp {

HostMemory::HostMemory(uint64_t size) : size_(size), data_(nullptr) {
  void* p = ::mmap(nullptr, size, PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED) {
    throw std::runtime_error("cannot reserve " + std::to_string(size) +
                             " bytes of host memory: " + std::strerror(errno));
  }
  data_ = static_cast<uint8_t*>(p);
}

HostMemory::~HostMemory() {
  ::munmap(data_, size_);
}

void HostMemory::read(uint64_t offset, void* dst, size_t length) const {
  if (!contains(offset, length)) throw std::out_of_range("HostMemory::read out of range");
  std::memcpy(dst, data_ + offset, length);
}

void HostMemory::write(uint64_t offset, const void* src, size_t length) {
  if (!contains(offset, length)) throw std::out_of_range("HostMemory::write out of range");
  std::memcpy(data_ + offset, src, length);
}

uint64_t HostMemory::load_file(const std::string& path, uint64_t offset) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  const auto end = in.tellg();
  if (end < 0) throw std::runtime_error(path + ": cannot determine the file size");
  const uint64_t length = static_cast<uint64_t>(end);
  if (!contains(offset, length)) {
    throw std::runtime_error(path + ": " + std::to_string(length) + " bytes do not fit at offset " +
                             std::to_string(offset));
  }
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(data_ + offset), static_cast<std::streamsize>(length))) {
    throw std::runtime_error(path + ": read failed");
  }
  return length;
}

}  // namespace vp
