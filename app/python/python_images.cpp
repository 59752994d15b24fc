#include "python_images.hpp"

#include "image/error_map.hpp"
#include "image/flip.hpp"
#include "image/png_encode.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

namespace motorka::python {

py::array_t<uint8_t> toArray(const Image8& image) {
  py::array_t<uint8_t> array({py::ssize_t(image.height), py::ssize_t(image.width), py::ssize_t(4)});
  std::memcpy(array.mutable_data(), image.rgba.data(), image.rgba.size());
  return array;
}

Image8 fromArray(const ImageArray& array, const char* what) {
  if (array.ndim() != 3 || (array.shape(2) != 3 && array.shape(2) != 4) || array.shape(0) < 1 || array.shape(1) < 1) {
    throw std::invalid_argument(std::string(what) + " is not an image: an array of shape (height, width, 3 or 4) of uint8 is");
  }
  Image8 image(uint32_t(array.shape(1)), uint32_t(array.shape(0)));
  const size_t channels = size_t(array.shape(2)), pixels = size_t(image.width) * image.height;
  const uint8_t* in = array.data();
  for (size_t i = 0; i < pixels; ++i) {
    for (size_t c = 0; c < 4; ++c) image.rgba[i * 4 + c] = c < channels ? in[i * channels + c] : 255;
  }
  return image;
}

namespace {

FlipResult fromMap(const py::array_t<float, py::array::c_style | py::array::forcecast>& map) {
  if (map.ndim() != 2) throw std::invalid_argument("a FLIP map is an array of shape (height, width), as flip() returns");
  FlipResult r;
  r.perPixel.assign(map.data(), map.data() + map.size());
  return r;
}

}  // namespace

void bindImages(py::module_& m) {
  m.def(
      "flip",
      [](const ImageArray& reference, const ImageArray& test) {
        const Image8 a = fromArray(reference, "the reference"), b = fromArray(test, "the test image");
        FlipResult result;
        {
          py::gil_scoped_release free;
          result = flip(a, b);
        }
        py::array_t<float> map({py::ssize_t(a.height), py::ssize_t(a.width)});
        std::memcpy(map.mutable_data(), result.perPixel.data(), result.perPixel.size() * sizeof(float));
        return py::make_tuple(result.mean, map);
      },
      py::arg("reference"), py::arg("test"));
  m.def(
      "error_map",
      [](const py::array_t<float, py::array::c_style | py::array::forcecast>& map) {
        const FlipResult r = fromMap(map);
        return toArray(errorMap(r, uint32_t(map.shape(1)), uint32_t(map.shape(0))));
      },
      py::arg("flip_map"));
  m.def("read_image", [](const std::string& path) { return toArray(readImage(path)); }, py::arg("path"));
  m.def(
      "write_image", [](const std::string& path, const ImageArray& image) { writePng(path, fromArray(image, "the image")); },
      py::arg("path"), py::arg("image"));
  m.def(
      "encode_png",
      [](const ImageArray& image) {
        const std::vector<uint8_t> bytes = encodePng(fromArray(image, "the image"));
        return py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
      },
      py::arg("image"));
}

}  // namespace motorka::python
