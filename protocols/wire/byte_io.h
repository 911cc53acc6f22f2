#pragma once
// Big-endian reading and writing of the fixed-size fields network protocols use (RTDE, the
// primary interface, the OptoForce DAQ). The reader never reads past its span: a field that
// does not fit throws WireError, so a length or count from the wire cannot take a parser
// outside its buffer.
#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace testbed::protocols::wire {

// Writing and reading reverse the host's bytes, which is network order only on a little-endian
// host (x86-64, ARM64 as Linux runs them).
static_assert(std::endian::native == std::endian::little);

class WireError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using Bytes = std::vector<std::uint8_t>;
using ByteSpan = std::span<const std::uint8_t>;

// Appends to `out`, which may already hold bytes (a header written before the fields).
class ByteWriter {
 public:
  explicit ByteWriter(Bytes& out) : out_(out) {}
  template <class T>
  void put(T value) {
    out_.resize(out_.size() + sizeof(T));
    store(value, out_.data() + out_.size() - sizeof(T));
  }
  void put_bytes(std::string_view s) { out_.insert(out_.end(), s.begin(), s.end()); }
  // Overwrites the field at `offset` of `out`: a size written before its contents were known.
  template <class T>
  void patch(std::size_t offset, T value) {
    if (offset > out_.size() || sizeof(T) > out_.size() - offset) {
      throw WireError("patch: " + std::to_string(sizeof(T)) + " bytes at offset " +
                      std::to_string(offset) + " of " + std::to_string(out_.size()));
    }
    store(value, out_.data() + offset);
  }
  std::size_t size() const { return out_.size(); }

 private:
  // Most significant byte first: the host's bytes reversed (a little-endian host, see above).
  template <class T>
  static void store(T value, std::uint8_t* at) {
    static_assert(std::is_arithmetic_v<T>);
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T); ++i) at[i] = raw[sizeof(T) - 1 - i];
  }
  Bytes& out_;
};

class ByteReader {
 public:
  explicit ByteReader(ByteSpan data) : data_(data) {}
  template <class T>
  T get() {
    static_assert(std::is_arithmetic_v<T>);
    need(sizeof(T));
    std::uint8_t raw[sizeof(T)];
    for (std::size_t i = 0; i < sizeof(T); ++i) raw[sizeof(T) - 1 - i] = data_[pos_ + i];
    pos_ += sizeof(T);
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return value;
  }
  std::string get_string(std::size_t n) {
    need(n);
    std::string s(reinterpret_cast<const char*>(data_.data() + pos_), n);
    pos_ += n;
    return s;
  }
  std::string rest() { return get_string(remaining()); }
  void skip(std::size_t n) {
    need(n);
    pos_ += n;
  }
  std::size_t remaining() const { return data_.size() - pos_; }
  std::size_t position() const { return pos_; }

 private:
  void need(std::size_t n) const {
    if (n > remaining()) {
      throw WireError("truncated: " + std::to_string(n) + " bytes needed at offset " +
                      std::to_string(pos_) + ", " + std::to_string(remaining()) + " left");
    }
  }
  ByteSpan data_;
  std::size_t pos_ = 0;
};

}  // namespace testbed::protocols::wire
