// A test-only program with a deliberate leak in device code: it renders a frame on lavapipe and
// loses a buffer it allocated for it. Under LeakSanitizer (the sanitizer build's device tests,
// with the driver and the validation layer kept loaded so that their own allocations can be
// suppressed by name) the leak must be reported: tests/lsan_probe_test.sh checks that it is.
#include "gpu/context.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

#include <cstdio>
#include <cstring>

namespace {

// The leak: a readback copy that nothing frees.
[[gnu::noinline]] void loseACopyOfTheFrame(const motorka::Image8& image) {
  auto* copy = new uint8_t[image.rgba.size()];
  std::memcpy(copy, image.rgba.data(), image.rgba.size());
  std::printf("leak_probe: lost %zu bytes at %p\n", image.rgba.size(), static_cast<void*>(copy));
}

}  // namespace

int main() {
  motorka::gpu::ContextOptions options;
  motorka::gpu::Context ctx(options);
  motorka::render::Renderer renderer(ctx);
  motorka::Scene scene = motorka::makeSliceScene(8);
  motorka::Image8 image = renderer.render(scene, 32, 32);
  loseACopyOfTheFrame(image);
  return 0;
}
