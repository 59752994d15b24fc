#include "render_command.hpp"

#include "gpu/context.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace motorka::app {

void addRenderCommand(CLI::App& app, RenderOptions& options) {
  CLI::App* render = app.add_subcommand("render", "Render a frame headless and write it as a PNG");
  render->add_option("--out,-o", options.out, "Output PNG file")->capture_default_str();
  render->add_option("--size", options.size, "Image size WxH")->capture_default_str();
  render->add_option("--tess", options.tessellation, "Tessellation of curved surfaces (N = M)")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
}

int runRender(const GlobalOptions& global, const RenderOptions& options) {
  Size size = parseSize(options.size);
  gpu::ContextOptions contextOptions = gpu::optionsFromEnvironment();
  contextOptions.verbose = global.verbose;
  contextOptions.validation = contextOptions.validation || global.validation;
  if (!global.device.empty()) contextOptions.device = global.device;

  auto start = std::chrono::steady_clock::now();
  gpu::Context ctx(contextOptions);
  render::Renderer renderer(ctx);
  Scene scene = makeSliceScene(options.tessellation);
  scene.camera.aspect = float(size.width) / float(size.height);
  Image8 image = renderer.render(scene, size.width, size.height);
  writePng(options.out, image);
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  std::printf("wrote %s (%ux%u, %zu triangles, %s, %.0f ms)\n", std::filesystem::absolute(options.out).c_str(),
              size.width, size.height, renderer.lastFrame().triangles, ctx.deviceName().c_str(), ms);
  if (ctx.validationMessageCount() > 0) {
    std::fprintf(stderr, "motorka: %zu validation message(s)\n", ctx.validationMessageCount());
    return 3;
  }
  return 0;
}

}  // namespace motorka::app
