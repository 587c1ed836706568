// A directory of outputs that osvp owns, and may therefore replace files in.
//
// DIR is osvp's to write when it does not exist, is empty, or holds the marker file
// `.osvp-output`: the header line "osvp-output 1" and then the paths (relative to DIR, one a line)
// of the files osvp wrote into it. Anything else (a non-empty folder without the marker, a file,
// a device) is refused before any work starts, so `osvp plan -o ~/data` cannot touch ~/data.
//
// Invariants:
// - osvp never removes a file from DIR and replaces only files the marker lists (a listed file
//   the user has since replaced by a folder is refused, not removed);
// - a DIR that did not exist appears whole (staged in a sibling folder and renamed into place);
//   into an existing DIR the marker (old entries plus the new files) is written first, then each
//   staged file is renamed over its destination, so a crash in between leaves every file either
//   old or new and all of them listed;
// - one writer at a time: the constructor takes an exclusive flock(2) on the sibling lock file
//   `.NAME.tmp.lock` (released by the kernel if the process dies) and a second osvp writing the
//   same DIR gets a one-line InputError at once; the lock file is removed by the destructor.
// Costs: one directory listing of DIR and one rename per file written.
#pragma once

#include <functional>
#include <set>
#include <string>

namespace osvp {

inline constexpr const char* kOutputMarkerName = ".osvp-output";

class OutputDirectory {
 public:
  // Checks that `path` may be written (see above), creates its parent folders and takes the
  // lock; throws InputError naming `path` otherwise.
  explicit OutputDirectory(std::string path);
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  ~OutputDirectory();

  [[nodiscard]] const std::string& path() const { return path_; }

  // `fill` writes the outputs into a fresh staging folder (its argument); when it returns they are
  // moved into DIR as described above. If `fill` throws, nothing in DIR changes and the staging
  // folder is removed. Throws InputError if a staged file would replace one osvp did not write.
  void write(const std::function<void(const std::string& staging)>& fill);

 private:
  std::string path_;
  std::string lock_path_;
  int lock_fd_ = -1;
};

// The files the marker of `dir` lists (empty if it has none). Throws InputError for a marker
// that is not one.
std::set<std::string> marked_output_files(const std::string& dir);

// OutputDirectory(path).write(fill).
void write_directory_atomically(const std::string& path,
                                const std::function<void(const std::string& dir)>& fill);

}  // namespace osvp
