#pragma once
// The benchmark's sweep: which configurations it runs, and running them. Each configuration is
// timed (warm-up, then frames on a fixed time step) and its frame at kErrorTime is compared with
// the CPU ray-cast reference of the same frame.
#include "bench/statistics.hpp"
#include "options.hpp"
#include "scene_file/luxo_scene.hpp"
#include "scene/scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace motorka::gpu {
class Context;
}

namespace motorka::app {

struct Config {
  std::string scene;  // "sphere" (the highlight sphere), a built-in scene's name or a scene or glTF file's path
  ShadingMode mode;
  int n;  // N of every surface; 0 with targetError 0: the file's own (a scene of meshes only has no N)
  Size size;
  // The main sweep draws LuxoGrandpa without the second light's shadows (a shadow map would
  // multiply the geometry work by its seven views at every N); the shadow sweep compares them.
  ShadowTechnique shadows = ShadowTechnique::None;
  LampShadow lamp = LampShadow::Cone;
  double targetError = 0.0;  // > 0: tessellated per object for this error (n is then 0)
  double shadowDensity = 0.0;  // > 0: the shadow maps' texels per screen pixel for this row; 0: the rule's
  double maxFlip = 0.0;  // > 0: a budget row (bench --budgets): each object's mode and N planned for this mean FLIP
  // The course's model against the authored one: a Gouraud or Phong frame measured against the
  // pbr reference (the glTF's metallic-roughness BRDF), not its own mode's.
  bool againstPbr = false;
};

// A budget row's shading column is "budget" (its objects mix modes); a row against the pbr reference
// "<mode>_vs_pbr"; the others' their mode's name.
const char* rowShading(const Config& c);

struct Row {
  Config config;
  size_t triangles = 0;
  bench::Summary gpu, cpu, wall;
  std::vector<double> gpuSamples, wallSamples;  // every measured frame, ms (bench --compare tests them)
  bench::ImageError error;
  double peakLoss = -1, predictedLoss = -1;  // the sphere scene only
  std::string choice;                         // the adaptive tessellation's N per object; a budget's choices
  // Budget rows: the plan's predicted mean FLIP, how long planning took, the shadow density it chose,
  // and the cheapest uniform row of the same run within its budget (budgetAgainstUniform).
  double predictedFlip = -1, planSeconds = 0, budgetDensity = 0;
  double uniformMs = -1;
  std::string uniformRow;  // "phong N=32", empty: no uniform row within the budget
};

// What to sweep; empty lists mean the defaults (or --quick's).
struct SweepSelection {
  bool quick = false;
  std::vector<std::string> scenes;  // "sphere", built-in names, scene and glTF files (default sphere, luxo)
  std::vector<ShadingMode> modes;
  std::vector<int> tessellations;
  std::vector<Size> sizes;
  // LuxoGrandpa's shadow rows: the second light's techniques and the lamp's (empty: all). The
  // rows without any shadow are the tessellation sweep's, so none with cone is never repeated.
  std::vector<ShadowTechnique> shadows;
  std::vector<LampShadow> lampShadows;
  // More rows of the second light's map (lamp cone) at these densities: the map's own trade.
  std::vector<double> shadowDensities;
  bool adaptive = true;  // the rows with a per-object tessellation for targetError
  double targetError = 0.5;
  std::vector<double> budgets;  // a budget row per scene for each of these mean FLIPs (--budgets)
};

std::vector<Config> plan(const SweepSelection& selection);

struct SweepTiming {
  int frames = 100;  // measured frames per configuration, over all rounds
  int warmUp = 5;    // frames before measuring, in the first round
  int rounds = 4;    // the sweep is run this many times, each taking a share of every configuration's frames
  bool images = true;  // write each configuration's frame and FLIP map (frameName, errorMapName) beside the results
};

// Runs every configuration, writing the reference images into `dir`, with a progress bar on stderr.
std::vector<Row> runSweep(gpu::Context& ctx, const std::vector<Config>& configs, const SweepTiming& timing,
                          const std::filesystem::path& dir);

// The scene a configuration draws; `choice` receives the adaptive tessellation's N per object.
Scene buildScene(const Config& c, std::string* choice);

// How reports and file names call a scene: its built-in name, or a file's stem ("orrery").
std::string sceneLabel(const std::string& scene);
// Throws std::invalid_argument naming the scene unless it is one the bench can sweep.
void checkBenchScene(const std::string& scene);

// The images a configuration leaves beside the reports: its frame at kErrorTime, the FLIP map
// against the reference (frame_ and error_<scene label>_<shading>_<N or E=target>_<size>_<shadows>_<lamp>.png)
// and the reference itself, shared by the configurations that see the same exact frame.
std::string frameName(const Config& c);
std::string errorMapName(const Config& c);
std::string referenceName(const Config& c);

const char* modeName(ShadingMode m);
const char* shadowName(ShadowTechnique t);
const char* lampName(LampShadow l);
std::string sizeName(Size s);
std::string densityName(double density);  // as the reports write it: 0.5, 2, 1.25
std::string duration(double seconds);  // "42s", "3m07s"

}  // namespace motorka::app
