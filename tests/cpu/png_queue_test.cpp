// The PNG queue (image/png_queue.hpp): files are written in the order pushed, whoever encoded
// them (the idle-priority worker, or the pushing thread when the worker falls behind: images
// that take longer to encode than the queue waits make it so), and an error names its file.
#include "image/png_queue.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

namespace motorka {
namespace {

// Noise does not pack as runs: each image is compressed twice (runs, then libdeflate), tens of
// milliseconds, longer than the queue waits for its worker.
Image8 noise(uint32_t seed) {
  std::mt19937 random(seed);
  Image8 image(1200, 900);
  for (uint8_t& b : image.rgba) b = uint8_t(random());
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

TEST(PngQueue, WritesInOrderWhoeverEncodes) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("motorka_png_queue_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::vector<Image8> images;
  for (uint32_t k = 0; k < 8; ++k) images.push_back(noise(k));
  {
    PngQueue files(1);
    for (size_t k = 0; k < images.size(); ++k) {
      files.push((dir / ("frame_" + std::to_string(k) + ".png")).string(), images[k]);
      files.push((dir / "same.png").string(), images[k]);  // one path: the last pushed must be what stays
    }
    files.finish();
  }
  for (size_t k = 0; k < images.size(); ++k) {
    EXPECT_EQ(readImage((dir / ("frame_" + std::to_string(k) + ".png")).string()).rgba, images[k].rgba) << k;
  }
  EXPECT_EQ(readImage((dir / "same.png").string()).rgba, images.back().rgba);
  std::filesystem::remove_all(dir);
}

TEST(PngQueue, AnErrorNamesItsFileAndEndsTheQueue) {
  PngQueue files;
  Image8 image(8, 8);
  files.push("/nonexistent-motorka-dir/a.png", image);
  try {
    files.finish();
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-motorka-dir/a.png"), std::string::npos) << e.what();
  }
  files.finish();  // nothing left
}

}  // namespace
}  // namespace motorka
