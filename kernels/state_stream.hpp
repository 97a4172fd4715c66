#pragma once
// The byte stream a checkpoint is made of (docs/output.md "Checkpoints"): each stage writes the state it
// keeps from step to step as tagged sections of plain values and arrays, and reads it back in the same
// order. Plain data only (no third-party headers), so a stage can save itself without depending on io/;
// io/checkpoint_file frames the stream with a header and a checksum and writes it atomically.
//
// Values are stored as their bytes (little-endian x86-64 and the same build: a checkpoint is refused by a
// different build anyway, so no conversion). Reading is bounds-checked: a short or inconsistent stream is a
// StateStreamError that says which section and item was expected, never a read past the end.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace icetank {

class StateStreamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StateWriter {
 public:
  // Starts a named section; the reader checks the name, so a stream read in the wrong order fails at once.
  void section(const std::string& name) { putString(name); }
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable<T>::value, "checkpoint values are plain data");
    const auto* p = reinterpret_cast<const unsigned char*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  template <class T>
  void putArray(const T* data, std::uint64_t count) {
    static_assert(std::is_trivially_copyable<T>::value, "checkpoint values are plain data");
    put(count);
    const auto* p = reinterpret_cast<const unsigned char*>(data);
    bytes_.insert(bytes_.end(), p, p + count * sizeof(T));
  }
  template <class T>
  void putVector(const std::vector<T>& v) { putArray(v.data(), v.size()); }
  void putString(const std::string& s) { putArray(s.data(), s.size()); }

  const std::vector<unsigned char>& bytes() const { return bytes_; }
  std::vector<unsigned char>& bytes() { return bytes_; }

 private:
  std::vector<unsigned char> bytes_;
};

class StateReader {
 public:
  StateReader(const unsigned char* data, std::size_t size) : data_(data), size_(size) {}

  // Checks that the next section is `name`.
  void section(const std::string& name) {
    where_ = name;
    const std::string got = getString();
    if (got != name) fail("section '" + name + "' expected, found '" + got.substr(0, 64) + "'");
  }
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable<T>::value, "checkpoint values are plain data");
    T value;
    take(&value, sizeof(T));
    return value;
  }
  template <class T>
  void get(T& value) { value = get<T>(); }
  // An array of at most `max_count` items (a bound from what the caller knows, against a corrupt count).
  template <class T>
  std::vector<T> getVector(std::uint64_t max_count = ~std::uint64_t(0)) {
    const std::uint64_t n = get<std::uint64_t>();
    if (n > max_count || n > (size_ - pos_) / sizeof(T))
      fail("an array of " + std::to_string(n) + " items does not fit the " + std::to_string(size_ - pos_) +
           " bytes left");
    std::vector<T> v(static_cast<std::size_t>(n));
    take(v.data(), n * sizeof(T));
    return v;
  }
  // An array whose length the caller knows: a different stored length is an error.
  template <class T>
  void getArray(T* out, std::uint64_t count) {
    const std::uint64_t n = get<std::uint64_t>();
    if (n != count) fail("an array of " + std::to_string(count) + " items expected, found " + std::to_string(n));
    take(out, count * sizeof(T));
  }
  std::string getString() {
    const std::vector<char> v = getVector<char>();
    return std::string(v.begin(), v.end());
  }
  bool atEnd() const { return pos_ == size_; }
  std::size_t remaining() const { return size_ - pos_; }
  [[noreturn]] void fail(const std::string& problem) const {
    throw StateStreamError("in section '" + where_ + "' at byte " + std::to_string(pos_) + ": " + problem);
  }

 private:
  void take(void* out, std::uint64_t n) {
    if (n > size_ - pos_) fail("the stream ends " + std::to_string(n - (size_ - pos_)) + " bytes too early");
    if (n > 0) std::memcpy(out, data_ + pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
  }
  const unsigned char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::string where_ = "start";
};

}  // namespace icetank
