#pragma once
// Frames between motorka and NumPy: an (h, w, 4) uint8 array is a copy of an Image8 (no memory is
// shared once a call returns), and (h, w, 3) or (h, w, 4) uint8 arrays are read back as images.
#include "image/image.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace motorka::python {

namespace py = pybind11;
using ImageArray = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>;

py::array_t<uint8_t> toArray(const Image8& image);
// Throws std::invalid_argument naming `what` unless the array is (h, w, 3) or (h, w, 4).
Image8 fromArray(const ImageArray& array, const char* what);

// flip, error_map, read_image, write_image, encode_png.
void bindImages(py::module_& m);

}  // namespace motorka::python
