#pragma once

#include <stdexcept>
#include <string>

namespace swarmtrack {

// Categories let the GUI map core messages to translated text.
enum class ErrorCode {
  kInvalidArgument,     // a parameter or option is out of range
  kFileNotFound,        // a path does not exist or cannot be opened
  kParse,               // a file's syntax is wrong (bad number, bad row)
  kValidation,          // well-formed content that violates a rule
  kUnsupportedVersion,  // a file written by a newer SwarmTrack
  kIo,                  // reading or writing failed mid-way
  kCancelled,           // the user stopped the work
  kInternal,            // a broken invariant: a bug in SwarmTrack
};

const char* ErrorCodeName(ErrorCode code);

// Where in a user's file a problem was found. Empty fields are unknown.
struct ErrorLocation {
  std::string file;  // path as the user gave it
  int line = 0;      // 1-based line number, 0 if not applicable
  std::string key;   // key or column name, e.g. "cameras[0].K"
};

// The one exception type of core/. what() gives "file:line: key: message".
class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message, ErrorLocation location = {});

  ErrorCode code() const { return code_; }
  const std::string& message() const { return message_; }
  const ErrorLocation& location() const { return location_; }

 private:
  ErrorCode code_;
  std::string message_;
  ErrorLocation location_;
};

[[noreturn]] void ThrowCheckFailure(const char* condition, const char* file, int line,
                                    const std::string& message);

}  // namespace swarmtrack

// Like CV_Assert: stays on in Release and throws swarmtrack::Error(kInternal).
#define ST_CHECK(condition, message)                                              \
  do {                                                                            \
    if (!(condition)) {                                                           \
      ::swarmtrack::ThrowCheckFailure(#condition, __FILE__, __LINE__, (message)); \
    }                                                                             \
  } while (false)
