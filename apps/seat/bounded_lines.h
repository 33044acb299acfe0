// Reading text files with a bound (the fixture and BVH readers): a line
// longer than the limit, or a file with more lines than the format can
// have, is an error at once, so a garbage or endless file (a link to
// /dev/zero) fails in milliseconds instead of filling memory.
#pragma once

#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace seat_app {

class BoundedLines {
 public:
  // name: the file, for messages ("NAME:LINE: ...").
  BoundedLines(std::istream& in, std::string name, size_t max_line_bytes);

  // The next line without its "\n" (and "\r"); false at the end. Throws
  // std::runtime_error for a line longer than the limit or a read error.
  bool next(std::string& line);
  size_t number() const { return number_; }  // of the line last read, 1-based
  const std::string& name() const { return name_; }

 private:
  std::istream& in_;
  std::string name_;
  size_t max_;
  size_t number_ = 0;
  std::vector<char> buffer_;
};

// The whole stream as text, at most max_bytes (else std::runtime_error).
std::string read_bounded_text(std::istream& in, const std::string& name, size_t max_bytes);

}  // namespace seat_app
