#include "instances/base/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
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

// `path` with symbolic links followed (the last component; the kernel follows the others). A
// missing destination is returned as it is.
std::string resolve_links(const std::string& path) {
  constexpr int kMaxLinks = 40;  // as the kernel's ELOOP limit
  fs::path p(path);
  for (int hop = 0;; ++hop) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p.string();
    if (hop == kMaxLinks)
      throw InputError(path, 0, "cannot write: " + std::string(std::strerror(ELOOP)));
    std::error_code ec;
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) throw InputError(path, 0, "cannot write: " + ec.message());
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw InputError("output path is empty");
  destination_ = resolve_links(path_);
  struct stat st {};
  if (::stat(destination_.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw InputError(path_, 0, "cannot write: is a directory");
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
      file_ = ::open_memstream(&memory_, &memory_size_);
      if (file_ == nullptr)
        throw InputError(path_, 0, std::string("cannot write: ") + std::strerror(errno));
      return;
    }
    if (!S_ISREG(st.st_mode))
      throw InputError(path_, 0,
                       "cannot write: not a regular file, character device or FIFO (refusing a "
                       "block device or socket)");
  }
  temp_path_ = temporary_sibling(destination_);
  const int fd = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd >= 0) file_ = ::fdopen(fd, "wb");
  if (file_ == nullptr) {
    const int saved_errno = errno;
    if (fd >= 0) {
      ::close(fd);
      std::remove(temp_path_.c_str());
    }
    throw InputError(path_, 0, std::string("cannot write: ") + std::strerror(saved_errno));
  }
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) std::fclose(file_);
  std::free(memory_);
  if (!committed_ && !temp_path_.empty()) std::remove(temp_path_.c_str());
}

void AtomicFile::commit() {
  if (temp_path_.empty()) {
    commit_in_place();
    return;
  }
  const bool write_ok = std::fflush(file_) == 0 && !std::ferror(file_);
  const int saved_errno = errno;
  const bool close_ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!write_ok || !close_ok)
    throw InputError(path_, 0, std::string("cannot write: ") + std::strerror(saved_errno));
  if (std::rename(temp_path_.c_str(), destination_.c_str()) != 0)
    throw InputError(path_, 0, std::string("cannot rename into place: ") + std::strerror(errno));
  committed_ = true;
}

void AtomicFile::commit_in_place() {
  const bool buffered = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!buffered) throw InputError(path_, 0, "cannot write: out of memory");
  struct stat st {};
  const bool fifo = ::stat(destination_.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
  // O_NONBLOCK: opening a FIFO for writing fails with ENXIO instead of waiting for a reader.
  const int fd = ::open(destination_.c_str(), O_WRONLY | O_CLOEXEC | (fifo ? O_NONBLOCK : 0));
  if (fd < 0)
    throw InputError(path_, 0,
                     errno == ENXIO ? std::string("cannot write: the FIFO has no reader")
                                    : std::string("cannot write: ") + std::strerror(errno));
  if (fifo) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::size_t done = 0;
  while (done < memory_size_) {
    const ssize_t n = ::write(fd, memory_ + done, memory_size_ - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int saved_errno = n < 0 ? errno : EIO;
      ::close(fd);
      throw InputError(path_, 0, std::string("cannot write: ") + std::strerror(saved_errno));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && errno != EINTR)
    throw InputError(path_, 0, std::string("cannot write: ") + std::strerror(errno));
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

}  // namespace osvp
