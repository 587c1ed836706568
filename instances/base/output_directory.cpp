#include "instances/base/output_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <vector>

#include "instances/base/atomic_file.hpp"
#include "instances/base/error.hpp"
#include "instances/base/text_reader.hpp"

namespace osvp {
namespace fs = std::filesystem;

namespace {

constexpr const char* kMarkerHeader = "osvp-output 1";

// "/a/b/" and "b" name the same folder; the absolute form gives every DIR a parent and a name.
fs::path absolute_folder(const std::string& path) {
  std::string s = path;
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return fs::absolute(s).lexically_normal();
}

std::string unique_suffix() {
  static std::atomic<std::uint64_t> counter{0};
  return std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
}

std::vector<std::string> staged_files(const fs::path& staging) {
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(staging))
    if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), staging).string());
  return files;
}

std::string marker_text(const std::set<std::string>& files) {
  std::string text = std::string(kMarkerHeader) + "\n";
  for (const auto& f : files) text += f + "\n";
  return text;
}

// A folder is osvp's if it is empty or marked; throws InputError naming `shown` otherwise.
void check_owned(const fs::path& dir, const std::string& shown) {
  std::error_code ec;
  const auto status = fs::status(dir, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(shown, 0, "cannot write output directory: " + ec.message());
  if (!fs::exists(status)) return;
  if (fs::is_regular_file(status))
    throw InputError(shown, 0, "cannot write output directory: a file of that name exists");
  if (!fs::is_directory(status))
    throw InputError(shown, 0, "cannot write output directory: it exists and is not a directory");
  if (fs::exists(dir / kOutputMarkerName)) {
    (void)marked_output_files(dir.string());
    return;
  }
  if (!fs::is_empty(dir, ec) || ec)
    throw InputError(shown, 0,
                     std::string("refusing to write into a non-empty directory that is not an osvp "
                                 "output (it has no ") +
                         kOutputMarkerName + " file); give a new or empty directory");
}

}  // namespace

std::set<std::string> marked_output_files(const std::string& dir) {
  const std::string marker = (fs::path(dir) / kOutputMarkerName).string();
  std::error_code ec;
  if (!fs::exists(marker, ec)) return {};
  if (!fs::is_regular_file(marker, ec))
    throw InputError(marker, 0, "the osvp output marker is not a regular file");
  const std::string text = read_text_file(marker);
  std::set<std::string> files;
  std::size_t start = 0;
  std::int64_t line = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string entry = text.substr(start, end - start);
    ++line;
    if (line == 1 && entry != kMarkerHeader)
      throw InputError(marker, 1,
                       std::string("expected '") + kMarkerHeader + "' (not an osvp output marker)");
    if (line > 1 && !entry.empty()) files.insert(entry);
    start = end + 1;
  }
  if (line == 0) throw InputError(marker, 1, "file is empty (not an osvp output marker)");
  return files;
}

OutputDirectory::OutputDirectory(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw InputError("output directory path is empty");
  const fs::path dir = absolute_folder(path_);
  if (dir.filename().empty() || dir == dir.root_path())
    throw InputError(path_, 0, "cannot write outputs into the root directory");
  check_owned(dir, path_);
  std::error_code ec;
  fs::create_directories(dir.parent_path(), ec);
  if (ec) throw InputError(path_, 0, "cannot create parent directory: " + ec.message());
  lock_path_ = (dir.parent_path() / ("." + dir.filename().string() + ".tmp.lock")).string();
  const int fd = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0)
    throw InputError(path_, 0, std::string("cannot create the lock file: ") + std::strerror(errno));
  struct stat held {
  }, named{};
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0 || ::fstat(fd, &held) != 0 ||
      ::stat(lock_path_.c_str(), &named) != 0 || held.st_ino != named.st_ino ||
      held.st_dev != named.st_dev) {
    ::close(fd);
    throw InputError(path_, 0, "another osvp process is writing this output directory");
  }
  lock_fd_ = fd;
  try {
    check_owned(dir, path_);  // again under the lock: another writer may have finished meanwhile
  } catch (...) {
    ::unlink(lock_path_.c_str());
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw;
  }
}

OutputDirectory::~OutputDirectory() {
  if (lock_fd_ < 0) return;
  ::unlink(lock_path_.c_str());  // while still holding it, so no other process locks a stale file
  ::close(lock_fd_);
}

void OutputDirectory::write(const std::function<void(const std::string& staging)>& fill) {
  const fs::path dir = absolute_folder(path_);
  std::error_code ec;
  const bool exists = fs::is_directory(dir, ec);
  // Staged beside a new DIR (renamed onto it whole), inside an existing one (same filesystem).
  const fs::path staging =
      exists ? dir / (std::string(kOutputMarkerName) + ".tmp." + unique_suffix())
             : dir.parent_path() / ("." + dir.filename().string() + ".tmp." + unique_suffix());
  if (!fs::create_directory(staging, ec) || ec)
    throw InputError(path_, 0,
                     "cannot create output directory: " + (ec ? ec.message() : "staging exists"));
  try {
    fill(staging.string());
    const std::vector<std::string> files = staged_files(staging);
    if (!exists) {
      write_file_atomically((staging / kOutputMarkerName).string(),
                            marker_text(std::set<std::string>(files.begin(), files.end())));
      fs::rename(staging, dir, ec);
      if (ec)
        throw InputError(path_, 0, "cannot move output directory into place: " + ec.message());
      return;
    }
    std::set<std::string> listed = marked_output_files(dir.string());
    for (const std::string& f : files) {
      const fs::path target = dir / f;
      const auto status = fs::symlink_status(target, ec);
      if (!fs::exists(status)) continue;
      if (listed.count(f) == 0)
        throw InputError(target.string(), 0,
                         std::string("exists and was not written by osvp (not listed in ") +
                             kOutputMarkerName + "); not replaced");
      if (fs::is_directory(status))
        throw InputError(target.string(), 0, "is a directory; not replaced");
    }
    listed.insert(files.begin(), files.end());
    write_file_atomically((dir / kOutputMarkerName).string(), marker_text(listed));
    for (const std::string& f : files) {
      const fs::path target = dir / f;
      fs::create_directories(target.parent_path(), ec);
      if (!ec) fs::rename(staging / f, target, ec);
      if (ec) throw InputError(target.string(), 0, "cannot move into place: " + ec.message());
    }
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
  fs::remove_all(staging, ec);
}

void write_directory_atomically(const std::string& path,
                                const std::function<void(const std::string& dir)>& fill) {
  OutputDirectory(path).write(fill);
}

}  // namespace osvp
