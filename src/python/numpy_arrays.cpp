#include "python/numpy_arrays.h"

#include <cmath>
#include <sstream>

#include "python/python_errors.h"

namespace py = pybind11;

namespace overcoat::python {
namespace {

std::string shapeText(const py::array& a) {
  std::ostringstream os;
  os << "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) os << (k ? ", " : "") << a.shape(k);
  os << (a.ndim() == 1 ? ",)" : ")");
  return os.str();
}

}  // namespace

PointsView::PointsView(const py::object& object, const char* argument) {
  if (!py::isinstance<py::array>(object))
    throwValueError(argument, "expected a numpy array of shape (N, 3) and dtype float64, got " +
                                  py::type::of(object).attr("__name__").cast<std::string>());
  array_ = py::reinterpret_borrow<py::array>(object);
  const py::dtype dtype = array_.dtype();
  if (dtype.kind() != 'f' || dtype.itemsize() != 8)
    throwValueError(argument, "expected dtype float64, got " + dtype.attr("name").cast<std::string>());
  if (array_.ndim() != 2 || array_.shape(1) != 3)
    throwValueError(argument, "expected shape (N, 3), got " + shapeText(array_));
  base_ = static_cast<const char*>(array_.data());
  count_ = static_cast<std::size_t>(array_.shape(0));
  rowStride_ = array_.strides(0);
  columnStride_ = array_.strides(1);
  for (std::size_t i = 0; i < count_; ++i)
    if (!(*this)[i].allFinite()) throwValueError(argument, "row " + std::to_string(i) + " is not finite");
}

std::vector<Vec3> PointsView::toVector() const {
  std::vector<Vec3> out(count_);
  for (std::size_t i = 0; i < count_; ++i) out[i] = (*this)[i];
  return out;
}

py::array_t<double> pointsArray(const std::vector<Vec3>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  double* data = out.mutable_data();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) data[3 * i + k] = points[i][k];
  return out;
}

py::array_t<double> vectorArray(const Vec3& v) {
  py::array_t<double> out(py::ssize_t{3});
  for (int k = 0; k < 3; ++k) out.mutable_data()[k] = v[k];
  return out;
}

py::array_t<double> valuesArray(const std::vector<double>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

}  // namespace overcoat::python
