// motorka's Python module, `motorka._motorka` (the package `motorka` wraps it: app/python/motorka).
// Every frame goes through the code `render` runs (render_setup.hpp), so that a frame from Python
// equals the command line's PNG of the same options. The GIL is released while a frame renders,
// a reference is cast and a bench runs; one Renderer is used by one thread at a time (a mutex
// makes a second thread wait).
#include "bench_command.hpp"
#include "check_suite.hpp"
#include "context_options.hpp"
#include "gpu/context.hpp"
#include "image/input_paths.hpp"
#include "python_images.hpp"
#include "python_scene.hpp"
#include "reference/reference_renderer.hpp"
#include "render/renderer.hpp"
#include "scene/work_budget.hpp"
#include "scene_file/gltf_loader.hpp"
#include "scene_file/scene_file_error.hpp"

#include <CLI/CLI.hpp>
#include <memory>
#include <mutex>
#include <pybind11/stl.h>

namespace motorka::python {
namespace {

using Args = std::vector<std::pair<std::string, std::string>>;

class Renderer {
 public:
  Renderer(const std::string& device, bool validation) {
    app::GlobalOptions global;
    global.device = device;
    global.validation = validation;
    ctx_ = std::make_unique<gpu::Context>(app::contextOptions(global));
    renderer_ = std::make_unique<render::Renderer>(*ctx_, app::pipelineCachePath(*ctx_));
  }

  py::tuple render(const SceneSource& scene, const Args& args) {
    app::RenderCommandOptions options = app::parseRenderArgs(args);
    app::DrawnFrame frame;
    {
      py::gil_scoped_release free;
      std::lock_guard<std::mutex> one(mutex_);
      app::RenderSetup setup = scene.setup(options);
      frame = app::drawFrame(*renderer_, options, setup, true);
    }
    const render::FrameStats& s = frame.stats;
    py::dict stats;
    stats["triangles"] = s.triangles;
    stats["draws"] = s.drawCalls;
    stats["culled"] = s.culledDraws;
    stats["instanced"] = s.instancedObjects;
    stats["shadow_views"] = s.shadowViews;
    stats["gpu_ms"] = s.gpuMilliseconds >= 0 ? py::object(py::float_(s.gpuMilliseconds)) : py::object(py::none());
    stats["drawn_with"] = frame.drawnWith;
    stats["validation_messages"] = ctx_->validationMessageCount();
    return py::make_tuple(toArray(frame.image), stats);
  }

  std::string deviceName() const { return ctx_->deviceName(); }
  std::string driver() const { return ctx_->driverDescription(); }
  size_t validationMessages() const { return ctx_->validationMessageCount(); }

 private:
  std::unique_ptr<gpu::Context> ctx_;
  std::unique_ptr<render::Renderer> renderer_;
  std::mutex mutex_;
};

py::array_t<uint8_t> reference(const SceneSource& scene, const Args& args) {
  app::RenderCommandOptions options = app::parseRenderArgs(args);
  Image8 image;
  {
    py::gil_scoped_release free;
    app::RenderSetup setup = scene.setup(options);
    setup.scene.animate(0.0, options.time);
    image = reference::toImage(reference::render(setup.scene, setup.size.width, setup.size.height));
  }
  return toArray(image);
}

// `motorka bench` itself, its options as on the command line: the same rows, in `--out`.
int bench(const std::vector<std::string>& words) {
  CLI::App app{"bench"};
  app::BenchOptions options;
  app::addBenchCommand(app, options);
  std::vector<std::string> args = {"bench"};
  args.insert(args.end(), words.begin(), words.end());
  std::reverse(args.begin(), args.end());  // CLI11 takes its arguments last first
  app.parse(args);
  app::GlobalOptions global;
  global.commandLine = "motorka.bench()";
  py::gil_scoped_release free;
  return app::runBench(global, options);
}

}  // namespace
}  // namespace motorka::python

PYBIND11_MODULE(_motorka, m) {
  using namespace motorka::python;
  m.doc() = "motorka's engine: frames, references and FLIP as NumPy arrays (use the package `motorka`)";
  m.attr("__version__") = MOTORKA_VERSION;
  // motorka's one-line messages, as the Python exceptions a caller expects for each.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const CLI::ParseError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const motorka::scenefile::SceneFileError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const motorka::InputPathError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const motorka::BudgetError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const motorka::scenefile::GltfError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  py::class_<SceneSource>(m, "SceneSource")
      .def_static("builtin", &SceneSource::builtin, py::arg("name"))
      .def_static("load", &SceneSource::load, py::arg("path"))
      .def_static("from_text", &SceneSource::fromText, py::arg("text"), py::arg("folder"))
      .def("to_text", &SceneSource::toText)
      .def("describe", &SceneSource::describe);
  py::class_<Renderer>(m, "Renderer")
      .def(py::init<const std::string&, bool>(), py::arg("device"), py::arg("validation"))
      .def("render", &Renderer::render, py::arg("scene"), py::arg("args"))
      .def_property_readonly("device_name", &Renderer::deviceName)
      .def_property_readonly("driver", &Renderer::driver)
      .def_property_readonly("validation_messages", &Renderer::validationMessages);
  m.def("reference", &reference, py::arg("scene"), py::arg("args"));
  m.def("bench", &bench, py::arg("args"));
  bindImages(m);
}
