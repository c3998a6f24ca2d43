#include "lab/host/lab_worker_protocol.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>

#include <unistd.h>

namespace skinlab::lab_host {

namespace {

bool read_all(int fd, char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t r = read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

}  // namespace

bool read_frame(int fd, std::string& payload) {
  std::uint32_t n = 0;
  if (!read_all(fd, reinterpret_cast<char*>(&n), sizeof n)) return false;
  payload.resize(n);
  return read_all(fd, payload.data(), n);
}

bool write_all(int fd, std::string_view bytes) {
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t w = write(fd, p, left);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    left -= static_cast<std::size_t>(w);
  }
  return true;
}

bool write_frame(int fd, std::string_view payload) {
  const auto n = static_cast<std::uint32_t>(payload.size());
  std::string frame(reinterpret_cast<const char*>(&n), sizeof n);
  frame.append(payload);
  return write_all(fd, frame);
}

bool FrameAssembler::next(std::string& payload) {
  std::uint32_t n = 0;
  if (buffer_.size() < sizeof n) return false;
  std::memcpy(&n, buffer_.data(), sizeof n);
  if (buffer_.size() - sizeof n < n) return false;
  payload.assign(buffer_, sizeof n, n);
  buffer_.erase(0, sizeof n + n);
  return true;
}

}  // namespace skinlab::lab_host
