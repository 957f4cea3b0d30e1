#include "python/python_errors.h"

#include "util/error.h"

namespace py = pybind11;

namespace overcoat::python {

void bindErrors(py::module_& m) {
  // Never freed: the translator needs them until the interpreter is gone, and a reference
  // dropped after finalisation would crash the exit.
  static auto& error = *new py::exception<Error>(m, "Error", PyExc_RuntimeError);
  static auto& ioError = *new py::exception<IoError>(m, "IoError", error.ptr());
  static auto& formatError = *new py::exception<FormatError>(m, "FormatError", error.ptr());
  static auto& argumentError = *new py::exception<ArgumentError>(m, "ArgumentError", error.ptr());
  error.doc() = "Base of every error OverCoat raises on purpose; str() is the CLI's message.";
  ioError.doc() = "A file cannot be opened, read or written (missing, a directory, permissions).";
  formatError.doc() = "A file was read but its content is wrong (malformed, truncated, bad values).";
  argumentError.doc() = "An argument outside its documented range.";
  py::register_exception_translator([](std::exception_ptr p) {
    if (!p) return;
    const auto raise = [](const py::object& type, const Error& e) {
      py::object instance = type(e.what());
      instance.attr("file") = e.file();
      instance.attr("where") = e.where();
      instance.attr("problem") = e.problem();
      PyErr_SetObject(type.ptr(), instance.ptr());
    };
    try {
      std::rethrow_exception(p);
    } catch (const IoError& e) {
      raise(ioError, e);
    } catch (const FormatError& e) {
      raise(formatError, e);
    } catch (const ArgumentError& e) {
      raise(argumentError, e);
    } catch (const Error& e) {
      raise(error, e);
    }
  });
}

void throwValueError(const char* argument, const std::string& problem) {
  throw py::value_error(std::string(argument) + ": " + problem);
}

}  // namespace overcoat::python
