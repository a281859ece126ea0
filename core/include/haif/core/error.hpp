#pragma once
// Error types. Every user-facing failure is one of these; the command line prints its message as
// one line and exits non-zero, so each message names the bad value and where it came from.
#include <stdexcept>
#include <string>

namespace haif {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A configuration value is unknown, mistyped or out of range.
class ConfigError : public Error {
 public:
  using Error::Error;
};

// A file (map, dataset, checkpoint, results) is missing, truncated or malformed.
class FormatError : public Error {
 public:
  using Error::Error;
};

// A command-line flag or a combination of flags makes no sense.
class UsageError : public Error {
 public:
  using Error::Error;
};

}  // namespace haif
