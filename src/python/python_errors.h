#pragma once
// Our typed errors (util/error.h) as Python exceptions: overcoat.Error and its subclasses
// IoError, FormatError and ArgumentError, each with the message the CLI prints and the
// attributes `file`, `where` and `problem`.

#include <pybind11/pybind11.h>

#include <string>

namespace overcoat::python {

// Registers the exception classes on `m` and the translator that raises them.
void bindErrors(pybind11::module_& m);

// Raises ValueError("`argument`: problem"): what a bad array or value from Python gets.
[[noreturn]] void throwValueError(const char* argument, const std::string& problem);

}  // namespace overcoat::python
