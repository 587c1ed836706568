#include "instances/base/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "instances/base/error.hpp"

namespace osvp {
namespace fs = std::filesystem;

namespace {

std::string temporary_sibling(const std::string& path) {
  const fs::path p(path);
  // The pid separates processes and the counter separates threads of one process that write
  // the same destination at once (parallel study runs filling one cache entry).
  static std::atomic<std::uint64_t> counter{0};
  const std::string name = "." + p.filename().string() + ".tmp." + std::to_string(::getpid()) +
                           "." + std::to_string(counter.fetch_add(1));
  return (p.parent_path() / name).string();
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw InputError("output path is empty");
  if (fs::is_directory(path_)) throw InputError(path_, 0, "cannot write: is a directory");
  temp_path_ = temporary_sibling(path_);
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (file_ == nullptr)
    throw InputError(path_, 0, std::string("cannot write: ") + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) std::fclose(file_);
  if (!committed_) std::remove(temp_path_.c_str());
}

void AtomicFile::commit() {
  const bool write_ok = std::fflush(file_) == 0 && !std::ferror(file_);
  const int saved_errno = errno;
  const bool close_ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!write_ok || !close_ok)
    throw InputError(path_, 0, std::string("cannot write: ") + std::strerror(saved_errno));
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0)
    throw InputError(path_, 0, std::string("cannot rename into place: ") + std::strerror(errno));
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicFile out(path);
  if (std::fwrite(content.data(), 1, content.size(), out.file()) != content.size())
    throw InputError(path, 0, std::string("cannot write: ") + std::strerror(errno));
  out.commit();
}

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  std::ostringstream buffer;
  write(buffer);
  write_file_atomically(path, buffer.str());
}

void write_directory_atomically(const std::string& path,
                                const std::function<void(const std::string& dir)>& fill) {
  const fs::path target(path);
  if (fs::exists(target) && !fs::is_directory(target))
    throw InputError(path, 0, "cannot write output directory: a file of that name exists");
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (ec) throw InputError(path, 0, "cannot create parent directory: " + ec.message());
  const std::string temp = temporary_sibling(path);
  fs::remove_all(temp, ec);
  if (!fs::create_directory(temp, ec) || ec)
    throw InputError(path, 0, "cannot create output directory: " + (ec ? ec.message() : "exists"));
  try {
    fill(temp);
  } catch (...) {
    fs::remove_all(temp, ec);
    throw;
  }
  // rename(2) cannot replace a non-empty directory: move the old one aside first.
  const std::string old = temp + ".old";
  const bool had_old = fs::exists(target);
  if (had_old) fs::rename(target, old, ec);
  if (ec) {
    fs::remove_all(temp);
    throw InputError(path, 0, "cannot replace existing output directory: " + ec.message());
  }
  fs::rename(temp, target, ec);
  if (ec) {
    if (had_old) fs::rename(old, target);
    fs::remove_all(temp);
    throw InputError(path, 0, "cannot move output directory into place: " + ec.message());
  }
  if (had_old) fs::remove_all(old, ec);
}

}  // namespace osvp
