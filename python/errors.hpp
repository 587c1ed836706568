// osvp's exceptions as Python's, with the command line's one-line messages (without "osvp: ").
//
//   InputError about a file that cannot be opened, read or written  -> OSError
//              (FileNotFoundError when the file does not exist)
//   any other InputError (a bad value, a malformed line)             -> ValueError
//   Interrupted (Ctrl-C)                                             -> KeyboardInterrupt
//   CheckFailure (the checker rejected a result: a bug in osvp)     -> osvp.CheckFailure
//                                                                       (a RuntimeError)
// std::bad_alloc becomes MemoryError and other exceptions RuntimeError (pybind11's defaults).
#pragma once

#include <pybind11/pybind11.h>

#include "instances/base/error.hpp"

namespace osvp::python {

// True for an InputError about the file itself (line 0: it does not exist, or "cannot ..."
// open, read or write it), not about its content.
bool is_file_access_error(const InputError& error);

}  // namespace osvp::python
