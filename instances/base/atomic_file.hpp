// Output files appear complete or not at all.
//
// Every output is written to a temporary file beside its destination and renamed over it only
// after the last byte is flushed, so a crash, an exception or Ctrl-C never leaves a half-written
// file for the next stage (or the next night of experiments) to read.
//
// What the destination may be:
// - missing or a regular file: replaced by rename(2) as above;
// - a symbolic link (to a regular file or to a missing file): the link is kept and the file it
//   names is written, as the shell's `>` does (the temporary file goes beside the link's target);
//   a link loop is an InputError;
// - a character device or a FIFO (`--out /dev/null`, `/dev/stdout`, `>(gzip > f)`): rename would
//   replace the node itself by a regular file (as root, /dev/null), so the bytes are kept in
//   memory and written into the node in place at commit(); a FIFO with no reader is an InputError
//   instead of a hang, and a short write (`/dev/full`) is one too;
// - a directory, a block device or a socket: refused with an InputError.
#pragma once

#include <cstdio>
#include <functional>
#include <ostream>
#include <string>

namespace osvp {

class AtomicFile {
 public:
  // Creates the temporary file; throws InputError naming `path` if it cannot.
  explicit AtomicFile(std::string path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  // Removes the temporary file unless commit() succeeded.
  ~AtomicFile();

  [[nodiscard]] std::FILE* file() { return file_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  // Flushes, closes and renames onto the destination; throws InputError on failure.
  void commit();

 private:
  void commit_in_place();

  std::string path_;         // as given, for messages
  std::string destination_;  // path_ with symbolic links resolved
  std::string temp_path_;    // empty when writing in place
  std::FILE* file_ = nullptr;
  char* memory_ = nullptr;  // the in-place buffer (open_memstream)
  std::size_t memory_size_ = 0;
  bool committed_ = false;
};

// Writes `content` (or what `write` streams) to `path` atomically.
void write_file_atomically(const std::string& path, const std::string& content);
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

}  // namespace osvp
