#include "bounded_lines.h"

#include <stdexcept>
#include <utility>

namespace seat_app {

BoundedLines::BoundedLines(std::istream& in, std::string name, size_t max_line_bytes)
    : in_(in), name_(std::move(name)), max_(max_line_bytes), buffer_(max_line_bytes + 2) {}

bool BoundedLines::next(std::string& line) {
  line.clear();
  if (!in_.good()) return false;
  // getline stops after max_ + 1 characters: a line that fills them is too long.
  in_.getline(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  const std::streamsize got = in_.gcount();
  if (got == 0 && in_.eof()) return false;
  ++number_;
  if (in_.fail() && !in_.eof()) {
    throw std::runtime_error(name_ + ":" + std::to_string(number_) + ": a line longer than " +
                             std::to_string(max_) + " bytes (is this a text file of this format?)");
  }
  if (in_.bad()) throw std::runtime_error(name_ + ": read error");
  line.assign(buffer_.data(), static_cast<size_t>(in_.eof() ? got : got - 1));
  if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files
  return true;
}

std::string read_bounded_text(std::istream& in, const std::string& name, size_t max_bytes) {
  std::string text;
  char chunk[65536];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      throw std::runtime_error(name + ": larger than " + std::to_string(max_bytes >> 20) +
                               " MiB, more than any body of this format");
    }
  }
  if (in.bad()) throw std::runtime_error(name + ": read error");
  return text;
}

}  // namespace seat_app
