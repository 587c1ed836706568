#include "instances/mesh/mesh_file_guard.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "instances/base/error.hpp"
#include "instances/base/text_reader.hpp"

namespace osvp {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

std::string lower_extension(const std::string& name) {
  std::string ext = std::filesystem::path(name).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Lines of a text with their 1-based numbers.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text, std::size_t pos = 0, std::int64_t line = 1)
      : text_(text), pos_(pos), line_(line) {}
  [[nodiscard]] bool at_end() const { return pos_ >= text_.size(); }
  [[nodiscard]] std::int64_t line() const { return line_; }
  [[nodiscard]] std::size_t position() const { return pos_; }
  // The next line without its end-of-line characters.
  std::string_view next() {
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    std::string_view out = text_.substr(pos_, end - pos_);
    while (!out.empty() && out.back() == '\r') out.remove_suffix(1);
    pos_ = end < text_.size() ? end + 1 : end;
    ++line_;
    return out;
  }

 private:
  std::string_view text_;
  std::size_t pos_;
  std::int64_t line_;
};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && is_space(line[k])) ++k;
    const std::size_t start = k;
    while (k < line.size() && !is_space(line[k])) ++k;
    if (k > start) out.push_back(line.substr(start, k - start));
  }
  return out;
}

// A line that holds data: not blank and not a '#' comment.
bool is_data_line(std::string_view line) {
  const auto first = std::find_if(line.begin(), line.end(), [](char c) { return !is_space(c); });
  return first != line.end() && *first != '#';
}

// assimp's OFF header: optional ST, C, N, 4, n prefixes (in this order), then OFF.
bool is_off_header(std::string_view token) {
  for (std::string_view prefix : {"ST", "C", "N", "4", "n"})
    if (token.substr(0, prefix.size()) == prefix) token.remove_prefix(prefix.size());
  return token == "OFF";
}

std::string_view first_token(std::string_view text) {
  std::size_t k = 0;
  while (k < text.size() && is_space(text[k])) ++k;
  std::size_t end = k;
  while (end < text.size() && !is_space(text[end])) ++end;
  return text.substr(k, end - k);
}

bool starts_with_ply_magic(std::string_view text) {
  return text.substr(0, 4) == "ply\n" || text.substr(0, 5) == "ply\r\n";
}

// ---- OFF ----

// The header's tokens in order, across lines, comments skipped.
class OffHeaderTokens {
 public:
  OffHeaderTokens(const std::string& name, std::string_view content)
      : name_(name), lines_(content) {}
  std::string_view next() {
    while (k_ >= tokens_.size()) {
      if (lines_.at_end())
        throw InputError(name_, lines_.line(), "OFF header: missing vertex and face counts");
      line_ = lines_.line();
      tokens_ = split(lines_.next());
      const auto comment = std::find_if(tokens_.begin(), tokens_.end(),
                                        [](std::string_view t) { return t.front() == '#'; });
      tokens_.erase(comment, tokens_.end());
      k_ = 0;
    }
    return tokens_[k_++];
  }
  std::int64_t count(const char* what) { return count_from(next(), what); }
  std::int64_t count_from(std::string_view t, const char* what) const {
    std::int64_t v = 0;
    if (!parse_int64(t, v) || v < 0)
      throw InputError(name_, line_,
                       std::string("OFF header: expected the ") + what + " count, found '" +
                           std::string(t.substr(0, 40)) + "'");
    return v;
  }
  [[nodiscard]] std::int64_t line() const { return line_; }
  // The data lines after the header's last line (the rest of that line is the edge count).
  LineCursor& data() { return lines_; }

 private:
  const std::string& name_;
  LineCursor lines_;
  std::vector<std::string_view> tokens_;
  std::size_t k_ = 0;
  std::int64_t line_ = 0;
};

void check_polygon_size(const std::string& name, std::int64_t number, std::int64_t k) {
  if (k > kMaxPolygonVertices)
    throw InputError(name, number,
                     "a face with " + std::to_string(k) + " vertices, more than the " +
                         std::to_string(kMaxPolygonVertices) +
                         " osvp triangulates (split the polygon into smaller faces)");
}

// A face line "k i_1 ... i_k [colour]": assimp replaces an index out of range by another vertex
// without a word, so the indices are checked here.
void check_off_face(const std::string& name, std::int64_t number, std::string_view line,
                    std::int64_t vertices) {
  const std::vector<std::string_view> t = split(line);
  std::int64_t k = 0;
  if (!parse_int64(t[0], k) || k < 0 || static_cast<std::size_t>(k) + 1 > t.size())
    throw InputError(name, number, "OFF face: expected a vertex count and that many indices");
  check_polygon_size(name, number, k);
  for (std::size_t j = 1; j <= static_cast<std::size_t>(k); ++j) {
    std::int64_t index = 0;
    if (!parse_int64(t[j], index) || index < 0 || index >= vertices)
      throw InputError(name, number,
                       "OFF face: vertex index '" + std::string(t[j].substr(0, 40)) +
                           "' is not in [0, " + std::to_string(vertices) + ")");
  }
}

void check_off(const std::string& name, std::string_view content) {
  OffHeaderTokens header(name, content);
  const std::string_view first = header.next();
  std::int64_t vertices = 0;
  if (is_off_header(first)) {
    if (first.size() >= 4 && first[first.size() - 4] == 'n') header.next();  // nOFF: dimension
    vertices = header.count("vertex");
  } else {  // the header keyword is optional
    vertices = header.count_from(first, "vertex");
  }
  const std::int64_t faces = header.count("face");
  const std::int64_t counts_line = header.line();
  const std::int64_t needed = vertices + faces;
  std::int64_t found = 0;
  LineCursor& lines = header.data();
  while (found < needed && !lines.at_end()) {
    const std::int64_t number = lines.line();
    const std::string_view line = lines.next();
    if (!is_data_line(line)) continue;
    if (found >= vertices) check_off_face(name, number, line, vertices);
    ++found;
  }
  if (found < needed)
    throw InputError(name, counts_line,
                     "OFF header claims " + std::to_string(vertices) + " vertices and " +
                         std::to_string(faces) + " faces, but only " + std::to_string(found) +
                         " data lines follow (truncated file?)");
}

// ---- PLY ----

struct PlyProperty {
  int size = 0;               // bytes of a scalar, or of a list's count
  int item_size = 0;          // bytes of a list item (0: a scalar)
  bool signed_count = false;  // a list's count type is signed
};

struct PlyElement {
  std::string name;
  std::int64_t count = 0;
  std::int64_t line = 0;
  std::vector<PlyProperty> properties;
};

int ply_type_size(std::string_view type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

bool is_ply_integer_type(std::string_view type) {
  return ply_type_size(type) > 0 && type.find("float") == std::string_view::npos &&
         type != "double";
}

struct PlyHeader {
  std::string format;
  std::vector<PlyElement> elements;
  std::size_t body = 0;        // offset of the first byte after end_header
  std::int64_t body_line = 0;  // its line number
};

PlyHeader read_ply_header(const std::string& name, std::string_view content) {
  LineCursor lines(content);
  lines.next();  // "ply"
  PlyHeader h;
  for (;;) {
    if (lines.at_end()) throw InputError(name, lines.line(), "PLY header: no end_header line");
    const std::int64_t number = lines.line();
    const std::vector<std::string_view> t = split(lines.next());
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    auto fail = [&](const std::string& problem) {
      throw InputError(name, number, "PLY header: " + problem);
    };
    if (t[0] == "end_header") break;
    if (t[0] == "format") {
      if (t.size() < 2) fail("format line without a format");
      h.format = std::string(t[1]);
    } else if (t[0] == "element") {
      std::int64_t count = 0;
      if (t.size() < 3 || !parse_int64(t[2], count) || count < 0)
        fail("element line needs a name and a count >= 0");
      h.elements.push_back({std::string(t[1]), count, number, {}});
    } else if (t[0] == "property") {
      if (h.elements.empty()) fail("property before any element");
      PlyProperty p;
      if (t.size() >= 5 && t[1] == "list") {
        if (!is_ply_integer_type(t[2]))
          fail("list count type '" + std::string(t[2]) + "' is not an integer type");
        p.size = ply_type_size(t[2]);
        p.signed_count =
            t[2] == "char" || t[2] == "short" || t[2] == "int" || t[2].substr(0, 3) == "int";
        p.item_size = ply_type_size(t[3]);
        if (p.item_size == 0) fail("unknown property type '" + std::string(t[3]) + "'");
      } else {
        if (t.size() < 3) fail("property line needs a type and a name");
        p.size = ply_type_size(t[1]);
        if (p.size == 0) fail("unknown property type '" + std::string(t[1]) + "'");
      }
      h.elements.back().properties.push_back(p);
    }
  }
  h.body = lines.position();
  h.body_line = lines.line();
  return h;
}

std::string claim_text(const PlyElement& e) {
  return "header claims " + std::to_string(e.count) + " '" + e.name + "' elements";
}

// One ASCII element line: assimp reserves a list's claimed length, so it must fit in the rest of
// the file ("0 " per item), and the line must hold exactly the values its properties take. A
// header that under-counts an element makes the next element's reader start on its surplus lines,
// which then have the wrong number of values (assimp aborts on the faces that result).
void check_ascii_element(const std::string& name, const PlyElement& e, std::int64_t line_number,
                         std::string_view line, std::size_t bytes_left) {
  const std::vector<std::string_view> tokens = split(line);
  std::size_t k = 0;
  for (const PlyProperty& p : e.properties) {
    if (k >= tokens.size()) {
      k = tokens.size() + 1;  // too few values
      break;
    }
    if (p.item_size == 0) {
      ++k;
      continue;
    }
    std::int64_t n = 0;
    if (!parse_int64(tokens[k], n) || n < 0 || static_cast<std::uint64_t>(n) > bytes_left / 2 + 1)
      throw InputError(name, line_number,
                       "PLY '" + e.name + "' list length '" + std::string(tokens[k].substr(0, 40)) +
                           "' is negative or longer than the rest of the file");
    if (e.name == "face") check_polygon_size(name, line_number, n);
    k += 1 + static_cast<std::size_t>(n);
  }
  if (k != tokens.size())
    throw InputError(name, line_number,
                     "PLY '" + e.name + "' element has " + std::to_string(tokens.size()) +
                         " values, but its properties " +
                         (k > tokens.size() ? "take more" : "take " + std::to_string(k)) +
                         " (does the header under-count an element?)");
}

void check_ply_ascii(const std::string& name, const PlyHeader& h, std::string_view content) {
  LineCursor lines(content, h.body, h.body_line);
  for (const PlyElement& e : h.elements) {
    std::int64_t found = 0;
    while (found < e.count && !lines.at_end()) {
      const std::int64_t number = lines.line();
      const std::size_t start = lines.position();
      const std::string_view line = lines.next();
      if (!is_data_line(line)) continue;
      ++found;
      check_ascii_element(name, e, number, line, content.size() - start);
    }
    if (found < e.count)
      throw InputError(name, e.line,
                       claim_text(e) + ", but only " + std::to_string(found) +
                           " data lines are left for them (truncated file?)");
  }
  while (!lines.at_end()) {
    const std::int64_t number = lines.line();
    if (is_data_line(lines.next()))
      throw InputError(name, number,
                       "data after the last element the header counts (does the header "
                       "under-count an element?)");
  }
}

std::uint64_t read_unsigned(std::string_view bytes, bool big_endian) {
  std::uint64_t v = 0;
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    const auto b = static_cast<unsigned char>(bytes[big_endian ? k : bytes.size() - 1 - k]);
    v = (v << 8) | b;
  }
  return v;
}

void check_ply_binary(const std::string& name, const PlyHeader& h, std::string_view content,
                      bool big_endian) {
  std::size_t pos = h.body;
  const std::size_t size = content.size();
  for (const PlyElement& e : h.elements) {
    auto truncated = [&](std::int64_t index) {
      throw InputError(name, e.line,
                       claim_text(e) + ", but the binary data end inside element " +
                           std::to_string(index) + " (truncated file?)");
    };
    if (e.count > 0 && e.properties.empty())
      throw InputError(name, e.line, claim_text(e) + " without any property");
    // Every element takes at least one byte: a cheap bound before the walk.
    if (static_cast<std::uint64_t>(e.count) > size - pos)
      throw InputError(name, e.line,
                       claim_text(e) + ", but only " + std::to_string(size - pos) +
                           " bytes of data are left for them (truncated file?)");
    for (std::int64_t k = 0; k < e.count; ++k) {
      for (const PlyProperty& p : e.properties) {
        if (static_cast<std::size_t>(p.size) > size - pos) truncated(k);
        if (p.item_size == 0) {
          pos += static_cast<std::size_t>(p.size);
          continue;
        }
        const std::uint64_t n =
            read_unsigned(content.substr(pos, static_cast<std::size_t>(p.size)), big_endian);
        if (p.signed_count && (n >> (8 * p.size - 1)) != 0)
          throw InputError(
              name, e.line,
              "PLY '" + e.name + "' element " + std::to_string(k) + " has a negative list length");
        pos += static_cast<std::size_t>(p.size);
        if (n > (size - pos) / static_cast<std::size_t>(p.item_size)) truncated(k);
        if (e.name == "face") check_polygon_size(name, e.line, static_cast<std::int64_t>(n));
        pos += static_cast<std::size_t>(n) * static_cast<std::size_t>(p.item_size);
      }
    }
  }
}

void check_ply(const std::string& name, std::string_view content) {
  if (!starts_with_ply_magic(content)) return;  // assimp rejects it
  const PlyHeader h = read_ply_header(name, content);
  if (h.format == "ascii") {
    check_ply_ascii(name, h, content);
  } else if (h.format == "binary_little_endian" || h.format == "binary_big_endian") {
    check_ply_binary(name, h, content, h.format == "binary_big_endian");
  } else {
    throw InputError(name, 2, "PLY header: unknown format '" + h.format + "'");
  }
}

// OBJ: "f v1 v2 ..." lines (a trailing backslash continues a line; such faces are counted per
// physical line, which only under-counts).
void check_obj_faces(const std::string& name, std::string_view content) {
  LineCursor lines(content);
  while (!lines.at_end()) {
    const std::int64_t number = lines.line();
    const std::string_view line = lines.next();
    if (line.size() < 2 || line[0] != 'f' || !is_space(line[1])) continue;
    check_polygon_size(name, number, static_cast<std::int64_t>(split(line).size()) - 1);
  }
}

}  // namespace

void check_polygon_sizes(const std::string& name, std::string_view content) {
  const std::string ext = lower_extension(name);
  if (ext == ".obj" ||
      (ext.empty() && counted_mesh_format(name, content) == CountedMeshFormat::kNone))
    check_obj_faces(name, content);
}

CountedMeshFormat counted_mesh_format(const std::string& name, std::string_view head) {
  const std::string ext = lower_extension(name);
  if (starts_with_ply_magic(head) || ext == ".ply") return CountedMeshFormat::kPly;
  if (ext == ".off" || is_off_header(first_token(head))) return CountedMeshFormat::kOff;
  return CountedMeshFormat::kNone;
}

void check_mesh_counts(const std::string& name, std::string_view content) {
  switch (counted_mesh_format(name, content)) {
    case CountedMeshFormat::kOff:
      check_off(name, content);
      return;
    case CountedMeshFormat::kPly:
      check_ply(name, content);
      return;
    case CountedMeshFormat::kNone:
      return;
  }
}

}  // namespace osvp
