// Files written whole or not at all: the bytes go to a temporary file in the
// destination's folder, which is renamed over the destination once it is
// complete, so an error (a full disk, a killed process) never leaves a
// half-written file under the name asked for. A destination that is not a
// regular file (/dev/null, a pipe) is written in place instead.
#pragma once

#include <cstdio>
#include <string>

namespace seat_app {

class AtomicFile {
 public:
  // Creates PATH's folder/.NAME.XXXXXX; ok() says whether it could.
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  bool ok() const { return file_ != nullptr; }
  FILE* get() const { return file_; }
  // Closes and renames it to the path. False with *error ("cannot write
  // PATH: reason"); the temporary file is gone either way.
  bool commit(std::string* error);
  // "cannot write PATH: reason" for a file that could not be opened.
  std::string open_error() const;

 private:
  std::string path_, temporary_;
  FILE* file_ = nullptr;
  int open_errno_ = 0;
};

// The bytes as the whole of PATH. False with *error.
bool write_file_atomically(const std::string& path, const void* data, size_t size,
                           std::string* error);

}  // namespace seat_app
