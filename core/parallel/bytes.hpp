#pragma once
// Bytes of a message between ranks (core/parallel): values written as their
// exact bit patterns, so a double sent is the double received. Both ends are
// the same binary (the journal and the cache key already require it). Only
// numbers and enums are written whole: a struct's padding bytes are
// indeterminate, so equal structs could give other bytes (Metrics did, after
// its bool, in a clang build); a struct is written field by field
// (put_run_outcome, core/scenario/metric_columns.hpp).
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace raisc {

class ByteWriter {
 public:
  template <class T>
  ByteWriter& put(const T& v) {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>, "write a struct field by field (its padding)");
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
    return *this;
  }
  ByteWriter& put_text(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_ += s;
    return *this;
  }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

/// Reads what a ByteWriter wrote; a short message is a std::runtime_error.
class ByteReader {
 public:
  explicit ByteReader(const std::string& b) : b_(b) {}
  explicit ByteReader(std::string&&) = delete;  // it reads in place: the bytes must outlive it
  template <class T>
  T get() {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>, "read a struct field by field");
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string get_text() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s = b_.substr(at_, n);
    at_ += n;
    return s;
  }
  bool done() const { return at_ == b_.size(); }

 private:
  void need(std::uint64_t n) const {
    if (n > b_.size() - at_) throw std::runtime_error("raisc: a message between MPI ranks is shorter than its contents");
  }
  const std::string& b_;
  std::size_t at_ = 0;
};

}  // namespace raisc
