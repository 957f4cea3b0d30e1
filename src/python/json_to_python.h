#pragma once
// nlohmann JSON as Python objects (dict, list, str, int, float, bool, None): the dicts the
// module returns are the CLI's JSON output, key for key.

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace overcoat::python {

pybind11::object toPython(const nlohmann::json& json);

}  // namespace overcoat::python
