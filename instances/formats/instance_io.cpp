#include "instances/formats/instance_io.hpp"

#include <filesystem>
#include <sstream>

#include "instances/base/atomic_file.hpp"
#include "instances/base/error.hpp"
#include "instances/base/text_reader.hpp"
#include "instances/formats/matrix_market.hpp"
#include "instances/formats/mps_lp_format.hpp"
#include "instances/formats/native_format.hpp"
#include "instances/formats/orlib_format.hpp"

namespace osvp {
namespace {

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

}  // namespace

std::optional<InstanceFormat> instance_format_from_name(const std::string& name) {
  return value_of(kInstanceFormatNames, name);
}

std::string instance_format_name(InstanceFormat format) {
  return std::string(name_of(kInstanceFormatNames, format));
}

std::vector<std::string> instance_format_names() {
  return names_of(kInstanceFormatNames);
}

InstanceFormat detect_input_format(const std::string& path, std::string_view content) {
  std::string head(content.substr(0, 64));
  const std::size_t start = head.find_first_not_of(" \t\r\n");
  head = start == std::string::npos ? "" : head.substr(start);
  if (starts_with(head, kNativeMagic)) return InstanceFormat::kNative;
  if (starts_with(head, "#"))
    return InstanceFormat::kNative;  // only the native format has comments
  if (starts_with(head, "%%MatrixMarket")) return InstanceFormat::kMatrixMarket;
  const std::string name = std::filesystem::path(path).filename().string();
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".osvp") return InstanceFormat::kNative;
  if (ext == ".mtx") return InstanceFormat::kMatrixMarket;
  if (ext == ".mps") return InstanceFormat::kMps;
  if (ext == ".lp") return InstanceFormat::kLp;
  if (starts_with(name, "data.") || starts_with(name, "stn")) return InstanceFormat::kSteiner;
  if (starts_with(name, "rail")) return InstanceFormat::kOrlibRail;
  return InstanceFormat::kOrlibRows;
}

InstanceFormat detect_input_format(const std::string& path) {
  return detect_input_format(path, read_text_file(path));
}

InstanceFormat detect_output_format(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".osvp") return InstanceFormat::kNative;
  if (ext == ".txt") return InstanceFormat::kOrlibRows;
  if (ext == ".mps") return InstanceFormat::kMps;
  if (ext == ".lp") return InstanceFormat::kLp;
  if (ext == ".mtx") return InstanceFormat::kMatrixMarket;
  throw InputError(path, 0,
                   "cannot tell the output format from the extension '" + ext +
                       "' (use .osvp, .txt, .mps, .lp or .mtx, or --to FORMAT)");
}

Instance read_instance(const std::string& path, std::optional<InstanceFormat> format) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, 0, "is a directory, not an instance file");
  if (!std::filesystem::exists(path, ec) && !ec) throw InputError(path, 0, "no such file");
  // Read once and sniff the bytes, so a pipe or <(...) is read like a file.
  std::string content = read_text_file(path);
  const InstanceFormat f = format ? *format : detect_input_format(path, content);
  switch (f) {
    case InstanceFormat::kMatrixMarket:
      if (content.find_first_not_of(" \t\r\n") == std::string::npos)
        throw InputError(path, 0, "file is empty");
      return read_matrix_market_text(path, content);
    case InstanceFormat::kMps:
    case InstanceFormat::kLp:
      throw InputError(path, 0, "osvp writes MPS and LP files but does not read them (use .osvp)");
    default:
      break;
  }
  TextReader reader(path, std::move(content));
  if (reader.at_end()) throw InputError(path, 0, "file is empty");
  switch (f) {
    case InstanceFormat::kNative:
      return read_native_instance(reader);
    case InstanceFormat::kOrlibRows:
      return read_orlib_rows(reader);
    case InstanceFormat::kOrlibRail:
      return read_orlib_rail(reader);
    case InstanceFormat::kSteiner:
      return read_steiner(reader);
    default:
      throw InputError(path, 0, "unsupported input format");
  }
}

void write_instance(const Instance& instance, const std::string& path,
                    std::optional<InstanceFormat> format) {
  // Not value_or: its argument is evaluated first, and the extension must not matter with --to.
  const InstanceFormat f = format ? *format : detect_output_format(path);
  if (f == InstanceFormat::kMatrixMarket) {
    write_matrix_market(instance, path);
    return;
  }
  std::ostringstream out;
  switch (f) {
    case InstanceFormat::kNative:
      write_native_instance(instance, out);
      break;
    case InstanceFormat::kOrlibRows:
      write_orlib_rows(instance, out);
      break;
    case InstanceFormat::kMps:
      write_free_mps(instance, out);
      break;
    case InstanceFormat::kLp:
      write_cplex_lp(instance, out);
      break;
    default:
      throw InputError(path, 0, "osvp cannot write the " + instance_format_name(f) + " format");
  }
  write_file_atomically(path, out.str());
}

}  // namespace osvp
