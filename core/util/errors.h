// The exception hierarchy for bad input and IO failures (caught at command boundaries).
#pragma once

#include <stdexcept>
#include <string>

namespace gc {

/// Base of every error GreenCage reports to the user; what() is one line naming file, line, problem.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Input that is malformed or invalid (bad file contents, NaN, open cage, wrong option value).
class InvalidInput : public Error {
 public:
  using Error::Error;
};

/// A file that cannot be opened, read or written.
class IoError : public Error {
 public:
  using Error::Error;
};

/// An operation stopped on request (e.g. a cancelled bind).
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

}  // namespace gc
