// The logging Ceres is compiled against, made silent and stateless
// (docs/dependencies.md, "Logging"): the glog symbols Debian's libceres.a
// and the Ceres templates in src/ call are defined here, and libseat links no
// glog or gflags at all. Nothing reads the environment, nothing is written anywhere, and
// nothing is shared between threads: a VLOG site asks InitVLOG3__ each time
// and is told no, without the site flag glog would cache (a write other
// threads read unlocked), and every message goes to the calling thread's own
// stream, which discards it. A failed Ceres CHECK still ends the process, as
// with glog; the stages check their inputs before they build a problem.
#define GLOG_EXPORT __attribute__((visibility("hidden")))
#include <glog/logging.h>

#include <cstdlib>
#include <sstream>
#include <string>

namespace fLI {
GLOG_EXPORT google::int32 FLAGS_v = 0;  // read by no one: InitVLOG3__ ignores it
}  // namespace fLI

namespace google {
namespace {

// An ostream without a buffer has badbit set, so every << returns at once.
std::ostream& discarding_stream() {
  thread_local std::ostream stream(nullptr);
  return stream;
}

}  // namespace

bool InitVLOG3__(SiteFlag*, int32*, const char*, int32) { return false; }

LogMessageTime::LogMessageTime() : time_struct_(), timestamp_(0), usecs_(0), gmtoffset_(0) {}

LogMessage::LogMessage(const char*, int) : allocated_(nullptr), data_(nullptr) {}

LogMessage::LogMessage(const char*, int, LogSeverity) : allocated_(nullptr), data_(nullptr) {}

LogMessage::~LogMessage() {}

std::ostream& LogMessage::stream() { return discarding_stream(); }

LogMessageFatal::LogMessageFatal(const char* file, int line) : LogMessage(file, line) {}

LogMessageFatal::LogMessageFatal(const char* file, int line, const CheckOpString&)
    : LogMessage(file, line) {}

LogMessageFatal::~LogMessageFatal() { std::abort(); }

namespace base {

CheckOpMessageBuilder::CheckOpMessageBuilder(const char* exprtext)
    : stream_(new std::ostringstream) {
  *stream_ << exprtext << " (";
}

CheckOpMessageBuilder::~CheckOpMessageBuilder() { delete stream_; }

std::ostream* CheckOpMessageBuilder::ForVar2() {
  *stream_ << " vs. ";
  return stream_;
}

std::string* CheckOpMessageBuilder::NewString() {
  *stream_ << ")";
  return new std::string(stream_->str());
}

}  // namespace base
}  // namespace google
