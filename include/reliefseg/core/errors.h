#pragma once

#include <stdexcept>
#include <string>

namespace reliefseg {

/// Base of every exception the library throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The caller's input is unusable: a malformed or unreadable file, NaN coordinates, an
/// out-of-range index, contradictory options, a point off the mesh. The message names the file,
/// line, element or parameter at fault.
class InvalidInput : public Error {
 public:
  using Error::Error;
};

/// An output could not be written (permissions, disk full, rename failed).
class IoError : public Error {
 public:
  using Error::Error;
};

/// A numerical method failed (factorisation not positive definite, no convergence).
class SolverError : public Error {
 public:
  using Error::Error;
};

}  // namespace reliefseg
