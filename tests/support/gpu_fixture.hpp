#pragma once
// A device test: lavapipe (or MOTORKA_TEST_DEVICE), the validation layer on, and a check after
// every test that the layer said nothing.
#include "gpu/context.hpp"
#include "image/compare.hpp"
#include "image/image.hpp"
#include "render/renderer.hpp"

#include <gtest/gtest.h>
#include <memory>
#include <string>

namespace motorka::test {

class GpuTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite();
  static void TearDownTestSuite();
  void TearDown() override;

  static gpu::Context& context() { return *context_; }
  static render::Renderer& renderer() { return *renderer_; }

 private:
  static std::unique_ptr<gpu::Context> context_;
  static std::unique_ptr<render::Renderer> renderer_;
  static std::shared_ptr<gpu::ValidationLog> log_;
};

// Pixels of two same-sized images that differ in any channel.
size_t differingPixels(const Image8& a, const Image8& b);

// Where tests write images worth looking at after a failure (the build tree's test output).
std::string testOutputPath(const std::string& fileName);

// The reference folder in the source tree (tests/references).
std::string referencePath(const std::string& fileName);

// MOTORKA_UPDATE_REFERENCES=1: tests write their references instead of checking them.
bool updatingReferences();

}  // namespace motorka::test
