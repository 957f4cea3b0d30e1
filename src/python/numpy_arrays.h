#pragma once
// Numpy arrays in and out of the module. Inputs are checked before any work: an argument
// that is not a float64 array of the right shape with finite values raises ValueError
// naming it. Points are read in place (any strides); results are allocated once and
// written in place.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include "geometry/vec3.h"

namespace overcoat::python {

// An (N, 3) float64 array read in place. Valid while the array it came from is alive.
class PointsView {
 public:
  // Checks `array` (dtype float64, shape (N, 3), every value finite); raises ValueError
  // naming `argument` otherwise.
  PointsView(const pybind11::object& array, const char* argument);
  std::size_t size() const { return count_; }
  Vec3 operator[](std::size_t i) const {
    const char* row = base_ + static_cast<std::ptrdiff_t>(i) * rowStride_;
    return {at(row, 0), at(row, 1), at(row, 2)};
  }
  std::vector<Vec3> toVector() const;

 private:
  double at(const char* row, std::ptrdiff_t k) const {
    return *reinterpret_cast<const double*>(row + k * columnStride_);
  }
  pybind11::array array_;  // keeps the data alive
  const char* base_ = nullptr;
  std::size_t count_ = 0;
  std::ptrdiff_t rowStride_ = 0, columnStride_ = 0;  // bytes
};

// A new (n, 3) float64 array of the points.
pybind11::array_t<double> pointsArray(const std::vector<Vec3>& points);
// A new (3,) float64 array.
pybind11::array_t<double> vectorArray(const Vec3& v);
// A new (n,) float64 array.
pybind11::array_t<double> valuesArray(const std::vector<double>& values);

}  // namespace overcoat::python
