#include "instances/base/text_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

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

std::string read_text_file(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, f.get())) > 0) text.append(buffer, n);
  if (std::ferror(f.get())) throw InputError(path, 0, "cannot read (is it a directory?)");
  return text;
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
