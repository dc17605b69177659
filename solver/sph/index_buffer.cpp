#include "solver/sph/index_buffer.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <new>
#include <utility>

namespace twinmix::sph {
namespace {

std::size_t page_bytes() {
  static const std::size_t bytes = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  return bytes;
}

std::size_t round_to_pages(std::size_t bytes) {
  const std::size_t page = page_bytes();
  return (bytes + page - 1) / page * page;
}

}  // namespace

IndexBuffer::IndexBuffer(IndexBuffer&& other) noexcept
    : n(std::exchange(other.n, 0)),
      data_(std::exchange(other.data_, nullptr)),
      capacity_(std::exchange(other.capacity_, 0)),
      high_water_(std::exchange(other.high_water_, 0)) {}

IndexBuffer& IndexBuffer::operator=(IndexBuffer&& other) noexcept {
  if (this != &other) {
    release();
    n = std::exchange(other.n, 0);
    data_ = std::exchange(other.data_, nullptr);
    capacity_ = std::exchange(other.capacity_, 0);
    high_water_ = std::exchange(other.high_water_, 0);
  }
  return *this;
}

IndexBuffer::~IndexBuffer() { release(); }

void IndexBuffer::release() {
  if (data_ != nullptr) munmap(data_, capacity_ * sizeof(std::uint32_t));
  data_ = nullptr, capacity_ = 0;
}

void IndexBuffer::grow(std::size_t at_least) {
  // An eighth ahead (address space only: pages not written are not resident), and at least 64 KiB,
  // so that a block's first build maps a few times, not once a page.
  const std::size_t want = std::max({at_least, capacity_ + capacity_ / 8, capacity_ + 16384});
  const std::size_t bytes = round_to_pages(want * sizeof(std::uint32_t));
  void* p = data_ == nullptr
                ? mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0)
                : mremap(data_, capacity_ * sizeof(std::uint32_t), bytes, MREMAP_MAYMOVE);
  if (p == MAP_FAILED) throw std::bad_alloc();
  data_ = static_cast<std::uint32_t*>(p);
  capacity_ = bytes / sizeof(std::uint32_t);
}

std::size_t IndexBuffer::resident_bytes() const {
  return std::min(capacity_ * sizeof(std::uint32_t), round_to_pages(high_water_ * sizeof(std::uint32_t)));
}

}  // namespace twinmix::sph
