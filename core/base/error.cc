#include "core/base/error.h"

#include <sstream>

namespace swarmtrack {
namespace {

std::string FormatWhat(const std::string& message, const ErrorLocation& location) {
  std::ostringstream out;
  if (!location.file.empty()) {
    out << location.file;
    if (location.line > 0) out << ':' << location.line;
    out << ": ";
  } else if (location.line > 0) {
    out << "line " << location.line << ": ";
  }
  if (!location.key.empty()) out << location.key << ": ";
  out << message;
  return out.str();
}

}  // namespace

const char* ErrorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArgument: return "invalid argument";
    case ErrorCode::kFileNotFound: return "file not found";
    case ErrorCode::kParse: return "parse error";
    case ErrorCode::kValidation: return "validation error";
    case ErrorCode::kUnsupportedVersion: return "unsupported version";
    case ErrorCode::kIo: return "i/o error";
    case ErrorCode::kCancelled: return "cancelled";
    case ErrorCode::kInternal: return "internal error";
  }
  return "error";
}

Error::Error(ErrorCode code, const std::string& message, ErrorLocation location)
    : std::runtime_error(FormatWhat(message, location)),
      code_(code),
      message_(message),
      location_(std::move(location)) {}

void ThrowCheckFailure(const char* condition, const char* file, int line,
                       const std::string& message) {
  std::ostringstream out;
  out << "check failed: " << condition << " (" << file << ':' << line << ")";
  if (!message.empty()) out << ": " << message;
  throw Error(ErrorCode::kInternal, out.str());
}

}  // namespace swarmtrack
