// motorka: one executable, one subcommand per job.
#include "bench_command.hpp"
#include "check_command.hpp"
#include "compare_command.hpp"
#include "demo_command.hpp"
#include "input_limits.hpp"
#include "options.hpp"
#include "progress_line.hpp"
#include "render_command.hpp"
#include "image/output_file.hpp"
#include "gpu/error.hpp"
#include "scene_file/scene_file_error.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <malloc.h>

#ifndef MOTORKA_VERSION
#define MOTORKA_VERSION "0"
#endif

namespace {

// The words of argv quoted where the shell would need it ('...' around any but [A-Za-z0-9_./:,=+-]).
std::string shellCommandLine(int argc, char** argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    const std::string word = argv[i];
    const bool plain = !word.empty() && word.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                               "0123456789_./:,=+-") == std::string::npos;
    std::string quoted = "'";
    for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += (i ? " " : "") + (plain ? word : quoted + "'");
  }
  return line;
}

}  // namespace

int main(int argc, char** argv) {
  // lavapipe allocates and frees scratch memory for every draw on its own threads. With glibc's
  // default 128 KiB trim threshold each free hands those pages back to the kernel (madvise) and the
  // next frame faults them in again: a third of a small frame went to page faults (the peer
  // workload's 14k-triangle cat: 16 ms per frame, 5.7 ms with the pages kept). Up to 256 MiB of
  // free heap is kept instead (a sequence keeps its frames there too: keepFramesInHeap).
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  // A stopped run removes its temporary files; a closed pipe is an error to report, not a silent death.
  motorka::installOutputCleanup();
  using namespace motorka::app;
  CLI::App app{"motorka: a small, exact Vulkan 3D engine (the course's 3D motorka on Vulkan 1.3)", "motorka"};
  app.set_version_flag("--version", "motorka " MOTORKA_VERSION);
  app.require_subcommand(1);

  GlobalOptions global;
  global.commandLine = shellCommandLine(argc, argv);
  app.add_flag("--verbose,-v", global.verbose,
               "Print the Vulkan devices found and the one chosen (render: and each frame's statistics)");
  app.add_flag("--validation", global.validation, "Enable the Khronos validation layer (or MOTORKA_VALIDATION=1)");
  app.add_option("--device", global.device, "Use the device whose name contains NAME (or MOTORKA_DEVICE)");
  app.footer("Environment: MOTORKA_DEVICE=NAME forces a device, MOTORKA_VALIDATION=1 enables validation.\n"
             "Run 'motorka SUBCOMMAND --help' for a subcommand's options.");

  RenderCommandOptions render;
  addRenderCommand(app, render);
  DemoOptions demo;
  addDemoCommand(app, demo);
  BenchOptions bench;
  addBenchCommand(app, bench);
  CompareOptions compare;
  addCompareCommand(app, compare);
  CheckOptions check;
  addCheckCommand(app, check);
  // Files from strangers: where their named files may lie and what they may make, for every command.
  InputLimitOptions limits;
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) addInputLimitOptions(*command, limits);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "motorka: error: %s (see motorka --help)\n", e.what());
    return 2;
  }

  try {
    applyInputLimits(limits);
    if (app.got_subcommand("render")) return runRender(global, render);
    if (app.got_subcommand("demo")) return runDemo(global, demo);
    if (app.got_subcommand("bench")) return runBench(global, bench);
    if (app.got_subcommand("compare")) return runCompare(compare);
    if (app.got_subcommand("check")) return runCheck(global, check);
  } catch (const motorka::scenefile::SceneFileError& e) {
    endProgressLine();
    std::fprintf(stderr, "%s\n", e.what());  // FILE:LINE:COLUMN: PATH: what is wrong, as compilers write it
    return 1;
  } catch (const motorka::gpu::VulkanError& e) {
    endProgressLine();
    std::fprintf(stderr, "motorka: error: %s\n", e.what());
    // For the fault-injection sweeps (tests/fault_sweep_test.py): where in motorka the call failed,
    // so that they can check that no two failure sites print the same line.
    if (const char* siteFile = std::getenv("MOTORKA_ERROR_SITE_FILE"); siteFile && *siteFile) {
      if (std::FILE* f = std::fopen(siteFile, "w")) {
        std::fprintf(f, "%s\n", e.site().c_str());
        std::fclose(f);
      }
    }
    return 1;
  } catch (const std::bad_alloc&) {
    endProgressLine();
    // What was being made is named where it is known (meshes, textures, glTF, scene files); this
    // is what is left: the process's limit or the machine's memory ran out elsewhere.
    std::fprintf(stderr, "motorka: error: out of memory (the process's limit or the machine's memory is reached)\n");
    return 1;
  } catch (const std::exception& e) {
    endProgressLine();
    std::fprintf(stderr, "motorka: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
