// Output files appear complete or not at all.
//
// Every output is written to a temporary file beside its destination and renamed over it only
// after the last byte is flushed, so a crash, an exception or Ctrl-C never leaves a half-written
// file for the next stage (or the next night of experiments) to read.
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
  std::string path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// Writes `content` (or what `write` streams) to `path` atomically.
void write_file_atomically(const std::string& path, const std::string& content);
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

// Replaces directory `path` by a fully written one: `fill` writes into a fresh temporary
// directory that is renamed onto `path` only when `fill` returns.
void write_directory_atomically(const std::string& path,
                                const std::function<void(const std::string& dir)>& fill);

}  // namespace osvp
