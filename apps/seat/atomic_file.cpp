#include "atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace seat_app {
namespace {

// mkstemp makes the file 0600; a finished file gets what a plain fopen
// would give it (0666 less the umask).
void give_default_mode(int fd) {
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
}

}  // namespace

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  // A destination that exists and is not a regular file (/dev/null, a
  // pipe, a terminal) is written in place: renaming a temporary file over
  // it would replace the device with a plain file.
  struct stat st;
  if (stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
    file_ = std::fopen(path.c_str(), "wb");
    if (file_ == nullptr) open_errno_ = errno;
    return;
  }
  const size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  std::vector<char> pattern(folder.begin(), folder.end());
  const std::string tail = "." + name + ".XXXXXX";
  pattern.insert(pattern.end(), tail.begin(), tail.end());
  pattern.push_back('\0');
  const int fd = name.empty() ? -1 : mkstemp(pattern.data());
  if (fd < 0) {
    open_errno_ = name.empty() ? EISDIR : errno;
    return;
  }
  give_default_mode(fd);
  temporary_ = pattern.data();
  file_ = fdopen(fd, "wb");
  if (file_ == nullptr) {
    open_errno_ = errno;
    close(fd);
    std::remove(temporary_.c_str());
  }
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) std::fclose(file_);
  if (!temporary_.empty()) std::remove(temporary_.c_str());
}

std::string AtomicFile::open_error() const {
  return "cannot write " + path_ + ": " + std::strerror(open_errno_ != 0 ? open_errno_ : EIO);
}

bool AtomicFile::commit(std::string* error) {
  if (file_ == nullptr) {
    *error = open_error();
    return false;
  }
  const bool written = std::ferror(file_) == 0;
  const int closed = std::fclose(file_);
  file_ = nullptr;
  const int saved = errno;
  if (!written || closed != 0) {
    *error = "cannot write " + path_ + ": " + std::strerror(written ? saved : EIO);
    return false;
  }
  if (temporary_.empty()) return true;  // written in place
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    *error = "cannot write " + path_ + ": " + std::strerror(errno);
    return false;
  }
  temporary_.clear();
  return true;
}

bool write_file_atomically(const std::string& path, const void* data, size_t size,
                           std::string* error) {
  AtomicFile file(path);
  if (!file.ok()) {
    *error = file.open_error();
    return false;
  }
  std::fwrite(data, 1, size, file.get());
  return file.commit(error);
}

}  // namespace seat_app
