#include "support/gpu_fixture.hpp"

#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace motorka::test {

std::unique_ptr<gpu::Context> GpuTest::context_;
std::unique_ptr<render::Renderer> GpuTest::renderer_;
std::shared_ptr<gpu::ValidationLog> GpuTest::log_;

void GpuTest::SetUpTestSuite() {
  gpu::ContextOptions options;
  options.validation = true;
  log_ = std::make_shared<gpu::ValidationLog>();
  options.log = log_;
  const char* device = std::getenv("MOTORKA_TEST_DEVICE");
  options.device = device && *device ? device : "llvmpipe";
  context_ = std::make_unique<gpu::Context>(options);
  renderer_ = std::make_unique<render::Renderer>(*context_);
}

void GpuTest::TearDownTestSuite() {
  size_t before = log_->count();
  renderer_.reset();
  context_.reset();
  // Destruction reports leaked objects; the log outlives the context to hear it.
  EXPECT_EQ(log_->count(), before) << "validation messages during device destruction (see stderr)";
}

void GpuTest::TearDown() {
  EXPECT_EQ(context_->validationMessageCount(), 0u) << "the validation layer reported messages (see stderr)";
}

std::string testOutputPath(const std::string& fileName) {
  std::filesystem::path dir = std::filesystem::current_path() / "test-output";
  std::filesystem::create_directories(dir);
  return (dir / fileName).string();
}

std::string referencePath(const std::string& fileName) { return std::string(MOTORKA_REFERENCE_DIR) + "/" + fileName; }

bool updatingReferences() {
  const char* v = std::getenv("MOTORKA_UPDATE_REFERENCES");
  return v && *v && std::strcmp(v, "0") != 0;
}

size_t differingPixels(const Image8& a, const Image8& b) {
  size_t off = 0;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x) off += a.at(x, y) != b.at(x, y);
  return off;
}

}  // namespace motorka::test
