#pragma once
// The lab's values as bytes, between the viewer and its lab worker
// (lab_pipeline.hpp), both this build's programs on one machine: native byte
// order, plain copies of glm's types. Unlike core/io/model_wire.hpp's reader this
// one takes any number, NaN included: a student's wrong function may return one,
// and the viewer shows it rather than refusing the answer. Counts are still
// checked against the bytes left, so a reply cut short never allocates more than
// it holds; the first problem sticks and later reads give zeros.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace skinlab::lab_host {

class WireWriter {
 public:
  WireWriter() = default;
  // Writes into `storage`, emptied, its capacity kept (take() gives it back).
  explicit WireWriter(std::string&& storage) : out_(std::move(storage)) { out_.clear(); }
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void array(const std::vector<T>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    if constexpr (std::is_trivially_copyable_v<T>) {
      if (!v.empty()) out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    } else {
      for (const T& x : v) array(x);  // a vector of vectors (an animation's keys)
    }
  }
  void string(std::string_view s) {
    pod(static_cast<std::uint64_t>(s.size()));
    out_.append(s);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class WireReader {
 public:
  explicit WireReader(std::string_view bytes) : bytes_(bytes) {}
  bool ok() const { return ok_; }

  // Reads into `v` (the writer's pod(v) read back: one field list serves both).
  template <class T>
  void pod(T& v) {
    v = pod<T>();
  }
  template <class T>
  T pod() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v{};
    if (!ok_ || bytes_.size() - pos_ < sizeof v) {
      ok_ = false;
      return v;
    }
    std::memcpy(&v, bytes_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  template <class T>
  void array(std::vector<T>& v) {
    const auto n = pod<std::uint64_t>();
    v.clear();
    if constexpr (std::is_trivially_copyable_v<T>) {
      if (!ok_ || n > (bytes_.size() - pos_) / sizeof(T)) {
        ok_ = ok_ && n == 0;
        return;
      }
      v.resize(static_cast<std::size_t>(n));
      if (n > 0) std::memcpy(v.data(), bytes_.data() + pos_, v.size() * sizeof(T));
      pos_ += v.size() * sizeof(T);
    } else {
      if (!ok_ || n > (bytes_.size() - pos_) / sizeof(std::uint64_t)) {
        ok_ = ok_ && n == 0;
        return;
      }
      v.resize(static_cast<std::size_t>(n));
      for (T& x : v) array(x);
    }
  }
  // Into `s`, its capacity kept (a fault's text read on every answer allocates once).
  void string(std::string& s) {
    const auto n = pod<std::uint64_t>();
    if (!ok_ || n > bytes_.size() - pos_) {
      ok_ = false;
      s.clear();
      return;
    }
    s.assign(bytes_.data() + pos_, static_cast<std::size_t>(n));
    pos_ += s.size();
  }
  std::string string() {
    const auto n = pod<std::uint64_t>();
    if (!ok_ || n > bytes_.size() - pos_) {
      ok_ = false;
      return {};
    }
    std::string s(bytes_.substr(pos_, static_cast<std::size_t>(n)));
    pos_ += s.size();
    return s;
  }

 private:
  std::string_view bytes_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace skinlab::lab_host
