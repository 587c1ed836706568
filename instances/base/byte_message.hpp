// The byte protocol of a message from a child process to its parent (instances/base/
// child_process.hpp): plain data in the machine's own layout, since both ends are the same binary.
//
// A message is a sequence of fields: a trivially copyable value as its bytes, a vector or a string
// as its length (std::uint64_t) followed by its elements. ByteReader reads the fields back in the
// order ByteWriter wrote them and checks every length against what is left, so a short or
// malformed message throws std::runtime_error instead of reading past its end. Costs are linear
// in the message.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace osvp {

class ByteWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&value);
    bytes_.append(p, sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& values) {
    put<std::uint64_t>(values.size());
    for (const T& v : values) put(v);
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_ += s;
  }
  [[nodiscard]] std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

// Reads what ByteWriter wrote; throws std::runtime_error on a short or malformed message.
class ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  template <class T>
  std::vector<T> get_vector() {
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - pos_) / sizeof(T)) fail();
    std::vector<T> out;
    out.reserve(n);
    for (std::uint64_t k = 0; k < n; ++k) out.push_back(get<T>());
    return out;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string out = bytes_.substr(pos_, n);
    pos_ += n;
    return out;
  }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - pos_) fail();
  }
  [[noreturn]] static void fail();
  const std::string& bytes_;
  std::size_t pos_ = 0;
};

}  // namespace osvp
