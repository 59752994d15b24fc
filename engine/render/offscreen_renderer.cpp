#include "render/offscreen_renderer.hpp"

#include "gpu/context.hpp"
#include "scene/adaptive_tessellation.hpp"

namespace motorka::render {

struct OffscreenRenderer::Impl {
  explicit Impl(const OffscreenOptions& options) : context(contextOptions(options)), renderer(context, options.pipelineCache) {}

  static gpu::ContextOptions contextOptions(const OffscreenOptions& options) {
    gpu::ContextOptions result = gpu::optionsFromEnvironment();
    result.validation = result.validation || options.validation;
    if (!options.device.empty()) result.device = options.device;
    return result;
  }

  gpu::Context context;  // destroyed after the renderer
  Renderer renderer;
};

OffscreenRenderer::OffscreenRenderer(const OffscreenOptions& options) : impl_(std::make_unique<Impl>(options)) {}
OffscreenRenderer::~OffscreenRenderer() = default;

Image8 OffscreenRenderer::render(Scene& scene, uint32_t width, uint32_t height, const RenderOptions& options) {
  if (height > 0) scene.camera.setAspect(float(width) / float(height));
  applyTargetErrors(scene, height);
  return impl_->renderer.render(scene, width, height, options);
}

const FrameStats& OffscreenRenderer::lastFrame() const { return impl_->renderer.lastFrame(); }
Renderer& OffscreenRenderer::renderer() { return impl_->renderer; }
std::string OffscreenRenderer::deviceName() const { return impl_->context.deviceName(); }
size_t OffscreenRenderer::validationMessages() const { return impl_->context.validationMessageCount(); }

}  // namespace motorka::render
