#include "instances/base/text_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "instances/base/error.hpp"

namespace osvp {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

std::string quoted(std::string_view token) {
  constexpr std::size_t kMax = 40;
  std::string s(token.substr(0, kMax));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  if (token.size() > kMax) s += "...";
  return "'" + s + "'";
}

}  // namespace

bool parse_int64(std::string_view s, std::int64_t& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && ptr == end && !s.empty();
}

bool parse_finite_double(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, out, std::chars_format::general);
  return ec == std::errc() && ptr == end && !s.empty() && std::isfinite(out);
}

namespace {

std::string read_whole_file(const std::string& path, bool text_only) {
  // One open and one pass of read(2): pipes, FIFOs and <(...) work like files. A signal (Ctrl-C,
  // SIGTERM; installed without SA_RESTART) ends a wait for a FIFO's writer or for more bytes.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == EINTR) throw Interrupted();
    throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  }
  std::unique_ptr<int, void (*)(int*)> guard(new int(fd), [](int* p) {
    ::close(*p);
    delete p;
  });
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) throw InputError(path, 0, "is a directory");
  std::string text;
  if (S_ISREG(st.st_mode) && st.st_size > 0 &&
      static_cast<std::uint64_t>(st.st_size) <= kMaxInputBytes)
    text.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) throw Interrupted();
      throw InputError(path, 0, std::string("cannot read: ") + std::strerror(errno));
    }
    if (text.size() + static_cast<std::size_t>(n) > kMaxInputBytes)
      throw InputError(
          path, 0,
          "more than " + std::to_string(kMaxInputBytes >> 20) +
              " MiB of input (an endless stream such as /dev/zero?); not read further");
    // Text formats never hold a NUL byte: /dev/zero or a binary file given as an instance ends
    // here at once instead of after kMaxInputBytes.
    if (text_only) {
      const void* nul = std::memchr(buffer, '\0', static_cast<std::size_t>(n));
      if (nul != nullptr)
        throw InputError(
            path, 0,
            "not a text file (a NUL byte at offset " +
                std::to_string(text.size() +
                               static_cast<std::size_t>(static_cast<const char*>(nul) - buffer)) +
                ")");
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace

std::string read_text_file(const std::string& path) {
  return read_whole_file(path, true);
}

std::string read_file_bytes(const std::string& path) {
  return read_whole_file(path, false);
}

TextReader::TextReader(const std::string& path) : name_(path), text_(read_text_file(path)) {}

TextReader::TextReader(std::string name, std::string content)
    : name_(std::move(name)), text_(std::move(content)) {}

void TextReader::skip_whitespace() {
  while (pos_ < text_.size() && is_space(text_[pos_])) {
    if (text_[pos_] == '\n') ++line_;
    ++pos_;
  }
}

bool TextReader::at_end() {
  skip_whitespace();
  return pos_ >= text_.size();
}

std::string_view TextReader::token(std::string_view what) {
  skip_whitespace();
  token_line_ = line_;
  if (pos_ >= text_.size()) {
    // Report the last line that has content, where the reader expected more.
    const std::size_t last = text_.find_last_not_of(" \t\r\n\f\v");
    token_line_ = last == std::string::npos
                      ? 1
                      : 1 + std::count(text_.begin(),
                                       text_.begin() + static_cast<std::ptrdiff_t>(last), '\n');
    fail("unexpected end of file while reading " + std::string(what) + " (truncated file?)");
  }
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
  return std::string_view(text_).substr(start, pos_ - start);
}

std::string_view TextReader::token_on_line() {
  while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\r'))
    ++pos_;
  token_line_ = line_;
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
  return std::string_view(text_).substr(start, pos_ - start);
}

std::string_view TextReader::rest_of_line() {
  while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
  token_line_ = line_;
  const std::size_t start = pos_;
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  std::size_t end = pos_;
  while (end > start && (text_[end - 1] == '\r' || text_[end - 1] == ' ')) --end;
  return std::string_view(text_).substr(start, end - start);
}

void TextReader::skip_line() {
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  if (pos_ < text_.size()) {
    ++pos_;
    ++line_;
  }
}

void TextReader::skip_comments() {
  for (;;) {
    skip_whitespace();
    if (pos_ < text_.size() && text_[pos_] == '#') {
      skip_line();
    } else {
      return;
    }
  }
}

std::int64_t TextReader::integer(std::string_view what) {
  const std::string_view t = token(what);
  std::int64_t v;
  if (!parse_int64(t, v))
    fail("expected an integer for " + std::string(what) + ", found " + quoted(t));
  return v;
}

std::int64_t TextReader::integer_in(std::string_view what, std::int64_t lo, std::int64_t hi) {
  const std::int64_t v = integer(what);
  if (v < lo || v > hi)
    fail(std::string(what) + " " + std::to_string(v) + " is out of range [" + std::to_string(lo) +
         ", " + std::to_string(hi) + "]");
  return v;
}

double TextReader::finite_double(std::string_view what) {
  const std::string_view t = token(what);
  double v;
  if (!parse_finite_double(t, v))
    fail("expected a finite number for " + std::string(what) + ", found " + quoted(t));
  return v;
}

void TextReader::keyword(std::string_view expected) {
  const std::string_view t = token(std::string("'") + std::string(expected) + "'");
  if (t != expected) fail("expected '" + std::string(expected) + "', found " + quoted(t));
}

void TextReader::expect_end() {
  if (!at_end()) {
    const std::string_view t = token("trailing data");
    fail("unexpected trailing data " + quoted(t) + " (counts do not match the header?)");
  }
}

void TextReader::fail(const std::string& problem) const {
  throw InputError(name_, token_line_, problem);
}

void TextReader::fail_at_current_line(const std::string& problem) {
  token_line_ = line_;
  fail(problem);
}

}  // namespace osvp
