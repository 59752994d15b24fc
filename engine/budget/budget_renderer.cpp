#include "budget/budget_renderer.hpp"

#include "budget/flip_attribution.hpp"
#include "reference/reference_renderer.hpp"
#include "scene/adaptive_tessellation.hpp"
#include "scene/work_budget.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <stdexcept>

namespace motorka::budget {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::array<int, 2> kCalibrationN{11, 91};  // where the shapes fit the highlight sphere best (docs/budget.md)

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

bool hasSpecular(const Material& m) { return m.ks.r > 0 || m.ks.g > 0 || m.ks.b > 0; }

// One way to draw one object.
struct Way {
  ShadingMode mode;
  int n;  // 0: as it is (a mesh, or the scene's own n)
  bool operator==(const Way&) const = default;
};

}  // namespace

// What the budget knows of one object across frames.
struct Tracked {
  std::shared_ptr<const Geometry> original;  // as the scene built it: retessellated from this
  int referenceN = 0;                        // its tessellation; 0: a mesh
  ShadingMode ownMode = ShadingMode::Phong;
  bool choosesMode = false, choosesN = false;
  bool flat = false;  // a plane or disc: per-pixel shading is exact at any N, so only Gouraud may buy N
  double objectRadius = 1;
  ObjectErrorModel model;
  double lastPixels = 0, lastArea = 1;  // as the last measured frame saw it
};

struct BudgetRenderer::Impl {
  render::Renderer& renderer;
  BudgetSettings settings;
  std::map<const Object*, Tracked> tracked;
  std::map<std::pair<const Geometry*, int>, std::shared_ptr<const Geometry>> geometries;  // kept uploaded
  CostModel cost;
  bool calibrated = false;
  double background = 0;
  double lastBias = 1;  // the last measured frame's measured / predicted: unmeasured frames plan with it
  std::vector<CostSample> costSamples;  // the calibration's frames and every plan's since: the cost fit's

  // The frame being planned.
  struct Frame {
    std::vector<DrawItem> draws;
    std::vector<Tracked*> objects;  // per draw
    std::vector<double> area;       // per draw: projected radius squared, pixels^2
    std::vector<int> owners;        // per pixel (measured frames)
    std::optional<reference::ReferenceImage> exact;
    std::optional<FlipReference> truth;
    Image8 truthImage;
  };

  // The frame's draws as the scene built them (each object back on its own geometry, so that the
  // reference and the bounds see the scene's), tracked, with their areas on screen.
  Frame frameOf(Scene& scene, uint32_t height) {
    for (const DrawItem& d : scene.collectDraws()) {
      auto it = tracked.find(d.object);
      if (it != tracked.end()) const_cast<Object*>(d.object)->geometry = it->second.original;
    }
    Frame f;
    f.draws = scene.collectDraws();
    for (const DrawItem& d : f.draws) f.objects.push_back(&track(d));
    for (size_t i = 0; i < f.draws.size(); ++i) {
      const double r = projectedRadiusPixels(scene, f.draws[i], f.objects[i]->objectRadius, height);
      f.area.push_back(std::max(r * r, 1.0));
    }
    return f;
  }

  Tracked& track(const DrawItem& d) {
    auto [it, added] = tracked.try_emplace(d.object);
    Tracked& t = it->second;
    if (!added) return t;
    const Object& o = *d.object;
    t.original = d.geometry;
    t.referenceN = currentTessellation(*d.geometry);
    t.ownMode = o.shading;
    // NPR and pbr are other looks, not cheaper or dearer ways to the same one: kept, their N chosen.
    t.choosesMode = !o.keepsShading && o.shading != ShadingMode::Npr && o.shading != ShadingMode::Pbr;
    t.choosesN = t.referenceN > 0 && !o.keepsTessellation;
    t.flat = isFlat(*d.geometry);
    t.objectRadius = boundingRadius(*d.geometry);
    t.model = ObjectErrorModel(hasSpecular(d.material) ? double(d.material.shininess) : 1.0);
    return t;
  }

  // The N its error model sees: none for a flat object shaded per pixel (its error is not its N's).
  static int modelN(const Tracked& t, const Way& w) { return t.flat && w.mode != ShadingMode::Gouraud ? 0 : w.n; }

  std::shared_ptr<const Geometry> geometryAt(const Tracked& t, int n) {
    if (n <= 0 || !t.choosesN) return t.original;
    auto key = std::make_pair(t.original.get(), n);
    auto it = geometries.find(key);
    if (it == geometries.end()) it = geometries.emplace(key, retessellate(*t.original, n, t.referenceN)).first;
    return it->second;
  }

  std::vector<Way> waysOf(const Tracked& t, size_t draws) {
    std::vector<ShadingMode> modes = t.choosesMode ? std::vector<ShadingMode>{ShadingMode::Gouraud, ShadingMode::Phong}
                                                   : std::vector<ShadingMode>{t.ownMode};
    std::vector<Way> ways;
    // No option may take the frame past the process's triangle budget on its own share of it.
    const size_t most = processWorkBudget().maxTriangles ? processWorkBudget().maxTriangles / std::max<size_t>(draws, 1) : 0;
    for (ShadingMode m : modes) {
      if (!t.choosesN) {
        ways.push_back({m, 0});
        continue;
      }
      for (int n : kTessellationLadder) {
        if (t.flat && m != ShadingMode::Gouraud && n > kTessellationLadder.front()) break;
        if (most && n > kTessellationLadder.front() &&
            triangles(t, n) > most) break;  // the geometry is kept: the plan asks its size again
        ways.push_back({m, n});
      }
    }
    return ways;
  }

  void apply(Frame& f, const std::vector<Way>& ways) {
    for (size_t i = 0; i < f.draws.size(); ++i) {
      auto* object = const_cast<Object*>(f.draws[i].object);  // the scene is the caller's to change
      object->shading = ways[i].mode;
      object->geometry = geometryAt(*f.objects[i], ways[i].n);
      f.draws[i].geometry = object->geometry;
    }
  }

  size_t triangles(const Tracked& t, int n) { return geometryAt(t, n)->size().triangles; }

  double pixelsNow(const Frame& f, size_t i) const {
    const Tracked& t = *f.objects[i];
    return t.lastPixels * f.area[i] / t.lastArea;
  }

  struct Drawn {
    Image8 image;
    double gpuMs = -1;
    std::optional<FlipResult> flip;
    std::optional<Attribution> attribution;
  };

  // Renders the frame as applied and, with a reference, measures it; `timed`: and times it, the
  // least of two or three frames that are not read back (the third within 0.05 s), the calibration's times.
  Drawn draw(Frame& f, Scene& scene, uint32_t w, uint32_t h, const render::RenderOptions& base, int& renders, bool timed) {
    Drawn out;
    render::RenderOptions options = base;
    options.readBack = true;
    out.image = renderer.render(scene, w, h, options);
    options.readBack = false;
    options.measureGpuTime = true;
    const auto timing = Clock::now();
    for (int k = 0; k < (timed ? 3 : 0) && (k < 2 || seconds(timing) < 0.05); ++k) {
      auto start = Clock::now();
      renderer.render(scene, w, h, options);
      double ms = renderer.lastFrame().gpuMilliseconds;
      if (ms < 0) ms = 1e3 * seconds(start);  // no timestamps on this queue: the wall clock
      out.gpuMs = out.gpuMs < 0 ? ms : std::min(out.gpuMs, ms);
    }
    ++renders;
    if (f.truth) {
      out.flip = f.truth->compare(out.image);
      Attribution a = attributeFlip(out.flip->perPixel, {f.exact->item, f.exact->shadowedBy, w, h}, f.draws.size());
      out.attribution = std::move(a);
    }
    return out;
  }

  // The calibration's uniform frames of the frame being planned, measured and timed: a plan must beat them.
  std::vector<std::pair<std::vector<Way>, Drawn>> uniformFrames;

  CostSample sample(const Frame& f, const std::vector<Way>& ways, double ms) {
    CostSample s;
    s.milliseconds = ms;
    for (size_t i = 0; i < f.draws.size(); ++i) {
      const size_t m = costIndex(ways[i].mode);
      s.triangles[m] += double(triangles(*f.objects[i], ways[i].n));
      s.pixels[m] += pixelsNow(f, i);
    }
    return s;
  }

  void learn(const Frame& f, const std::vector<Way>& ways, const Attribution& a) {
    for (size_t i = 0; i < f.draws.size(); ++i) {
      Tracked& t = *f.objects[i];
      t.model.add({ways[i].mode, modelN(t, ways[i]), a.error[i], f.area[i]});
      t.lastPixels = double(a.pixels[i]);
      t.lastArea = f.area[i];
    }
    background = a.background;
  }

  // Every object drawn in `mode` where it may choose, at n where it may: the calibration's frames.
  std::vector<Way> uniform(const Frame& f, ShadingMode mode, int n) const {
    std::vector<Way> ways;
    for (Tracked* t : f.objects) ways.push_back({t->choosesMode ? mode : t->ownMode, t->choosesN ? n : 0});
    return ways;
  }

  struct Plan {
    std::vector<Way> ways;
    std::vector<double> error, ms;
    double predicted = 0, predictedMs = 0;
  };

  // The cheapest plan the model predicts within `objectBudget` (the objects' errors, background
  // aside); with `from`, only that plan made cheaper (budget/allocation.hpp, cheapen).
  Plan plan(Frame& f, double objectBudget, const std::vector<Way>* from = nullptr) {
    std::vector<std::vector<Way>> ways(f.draws.size());
    std::vector<std::vector<Option>> options(f.draws.size());
    for (size_t i = 0; i < f.draws.size(); ++i) {
      const Tracked& t = *f.objects[i];
      for (const Way& w : waysOf(t, f.draws.size())) {
        if (!t.model.knows(w.mode)) continue;
        Option o;
        o.error = t.model.predict(w.mode, modelN(t, w), f.area[i]);
        o.cost = cost.cost(w.mode, double(triangles(t, w.n)), pixelsNow(f, i));
        ways[i].push_back(w);
        options[i].push_back(o);
      }
      if (options[i].empty()) throw std::logic_error("an object with no measured way to draw it");
    }
    Allocation a;
    if (from) {
      std::vector<size_t> start;
      for (size_t i = 0; i < f.draws.size(); ++i) {
        auto at = std::find(ways[i].begin(), ways[i].end(), (*from)[i]);
        start.push_back(at == ways[i].end() ? 0 : size_t(at - ways[i].begin()));
      }
      a = cheapen(options, std::move(start), std::max(objectBudget, 0.0));
    } else {
      a = allocate(options, std::max(objectBudget, 0.0));
    }
    Plan p;
    for (size_t i = 0; i < f.draws.size(); ++i) {
      p.ways.push_back(ways[i][a.chosen[i]]);
      p.error.push_back(options[i][a.chosen[i]].error);
      p.ms.push_back(options[i][a.chosen[i]].cost);
    }
    p.predicted = a.error + background;
    p.predictedMs = a.cost + cost.fixed;
    return p;
  }

  // The frame drawn `ways`'s way as the models now predict it.
  Plan planOf(const Frame& f, const std::vector<Way>& ways) {
    Plan p;
    p.ways = ways;
    p.predicted = background;
    p.predictedMs = cost.fixed;
    for (size_t i = 0; i < f.draws.size(); ++i) {
      const Tracked& t = *f.objects[i];
      p.error.push_back(t.model.predict(ways[i].mode, modelN(t, ways[i]), f.area[i]));
      p.ms.push_back(cost.cost(ways[i].mode, double(triangles(t, ways[i].n)), pixelsNow(f, i)));
      p.predicted += p.error.back();
      p.predictedMs += p.ms.back();
    }
    return p;
  }

  // Each object's least predicted error: the finest frame the model knows.
  Plan finest(Frame& f) { return plan(f, -1.0); }

  bool allKnown(const Frame& f) const {
    for (const Tracked* t : f.objects) {
      if (!t->model.knows(t->choosesMode ? ShadingMode::Gouraud : t->ownMode)) return false;
      if (t->choosesMode && !t->model.knows(ShadingMode::Phong)) return false;
    }
    return true;
  }

  void calibrate(Frame& f, Scene& scene, uint32_t w, uint32_t h, const render::RenderOptions& base, int& renders,
                 const Progress& progress) {
    bool anyMode = false;
    for (const Tracked* t : f.objects) anyMode |= t->choosesMode;
    std::vector<ShadingMode> modes = anyMode ? std::vector<ShadingMode>{ShadingMode::Gouraud, ShadingMode::Phong}
                                             : std::vector<ShadingMode>{ShadingMode::Phong};
    costSamples.clear();
    uniformFrames.clear();
    int k = 0;
    for (ShadingMode m : modes)
      for (int n : kCalibrationN) {
        if (progress) progress("calibrating " + std::to_string(++k) + " of " + std::to_string(modes.size() * kCalibrationN.size()));
        std::vector<Way> ways = uniform(f, m, n);
        apply(f, ways);
        Drawn d = draw(f, scene, w, h, base, renders, true);
        learn(f, ways, *d.attribution);
        costSamples.push_back(sample(f, ways, d.gpuMs));
        uniformFrames.emplace_back(std::move(ways), std::move(d));
      }
    cost = settings.costs ? *settings.costs : fitCostModel(costSamples);
    calibrated = true;
  }

  // One frame's planning: what its steps share.
  struct Job {
    Scene& scene;
    uint32_t width, height;
    const render::RenderOptions& base;
    const Progress& progress;
    BudgetFrame& out;
    Frame& frame;
    bool measure;
    Clock::time_point start;
  };
  struct Best {
    Plan plan;
    Drawn drawn;
  };

  // The error the model now predicts for drawing the frame `ways`'s way (background included).
  double predictWays(const Frame& f, const std::vector<Way>& ways) const {
    double sum = background;
    for (size_t i = 0; i < f.draws.size(); ++i) sum += f.objects[i]->model.predict(ways[i].mode, modelN(*f.objects[i], ways[i]), f.area[i]);
    return sum;
  }

  // Plan -> draw -> measure -> learn -> plan again, until a measured frame lies within E and close
  // to it. Each plan aims at E less a margin (aim's at first: the model is not the measurement),
  // divided by the model's bias: what the frame just measured came to against what the model, as
  // it learned from that frame, predicts for it (the shares do not add up exactly where objects
  // act on each other's pixels). A frame over E tightens the margin. The fastest plan (as the
  // device timed it) that met E stands; unmeasured, the one plan from the last measured frame's bias.
  std::optional<Best> search(Job& j) {
    const double E = settings.maxFlip;
    double bias = j.measure ? 1.0 : lastBias, margin = settings.aim, step = 0.5;
    std::optional<Best> best;
    std::vector<std::pair<std::vector<Way>, bool>> tried;  // each plan drawn, and whether it met E
    for (int k = 0, replans = 0; k < (j.measure ? settings.maxPlans : 1) && replans < 40;) {
      // An aim below what the model's finest frame predicts would buy every object's finest N for
      // the last of its error; aim just above it instead and let the measurement say how far off it is.
      const double floor = finest(j.frame).predicted;
      // Once a plan has met E, the next ones are that plan made cheaper (its bias the model's on it)
      // for `step` of what is left between its measured error and 0.95 E: a line search from the
      // best frame measured, where the optimum's jumps between plans overshoot by the model's error.
      double goal = margin * E;
      if (best) {
        const double met = best->drawn.flip->mean;
        bias = std::clamp(met / std::max(predictWays(j.frame, best->plan.ways), 1e-12), 0.25, 4.0);
        goal = met + step * (0.95 * E - met);
      }
      const double target = std::max(goal / bias, 1.1 * floor) - background;
      Plan p = best ? plan(j.frame, target, &best->plan.ways) : plan(j.frame, target);
      auto seen = std::find_if(tried.begin(), tried.end(), [&](const auto& t) { return t.first == p.ways; });
      if (seen != tried.end()) {
        if (seen->second && (!best || step < 0.1)) break;  // the model settles on a plan that met E: it stands
        if (seen->second) step *= 1.5;  // no cheaper plan for this step: a longer one
        else if (best) step *= 0.5;     // one that went over: a shorter step, without drawing
        else margin *= 0.97;            // before any plan met E: a little below it
        ++replans;
        if (step > 1.0) break;
        continue;
      }
      ++k;
      ++j.out.plans;
      apply(j.frame, p.ways);
      Drawn d = draw(j.frame, j.scene, j.width, j.height, j.base, j.out.renders, j.measure);
      if (!j.measure) return Best{std::move(p), std::move(d)};
      learn(j.frame, p.ways, *d.attribution);
      // Each plan's time is a sample of a mix the calibration's uniform frames are not: the cost
      // model is fitted again with it, and plans that met E are told apart by their measured times.
      costSamples.push_back(sample(j.frame, p.ways, d.gpuMs));
      if (!settings.costs) cost = fitCostModel(costSamples);
      const double measured = d.flip->mean;
      tried.emplace_back(p.ways, measured <= E);
      bias = std::clamp(measured / std::max(predictWays(j.frame, p.ways), 1e-12), 0.25, 4.0);
      if (j.progress) {
        char line[128];
        std::snprintf(line, sizeof line, "plan %d: predicted %.5f, measured %.5f (E = %g)", k, p.predicted, measured, E);
        j.progress(line);
      }
      if (measured <= E) {
        if (!best || rank(p, d) < rank(best->plan, best->drawn)) best = Best{std::move(p), std::move(d)};
        if (measured >= 0.9 * E) break;  // close enough to E: little left to gain
      } else if (best) {
        step *= 0.5;
        if (step < 0.1) break;
      } else {
        margin = std::min(margin, 0.95) * 0.9;
      }
      if (best && seconds(j.start) > settings.refineSeconds) break;  // a frame within E, and time is up
    }
    lastBias = bias;
    return best;
  }

  // Given costs rank plans by the model (plans that repeat); else by what the device measured.
  double rank(const Plan& p, const Drawn& d) const { return settings.costs || d.gpuMs < 0 ? p.predictedMs : d.gpuMs; }

  // Never worse than the calibration's uniform frames: one that met E and drew faster stands.
  void preferUniform(Job& j, std::optional<Best>& best) {
    for (auto& [ways, drawn] : uniformFrames) {
      if (!(drawn.flip->mean <= settings.maxFlip)) continue;
      Plan p = planOf(j.frame, ways);
      if (best && rank(p, drawn) >= rank(best->plan, best->drawn)) continue;
      best = Best{std::move(p), drawn};
    }
    uniformFrames.clear();
  }

  // No plan met E: the finest frame the model knows, drawn as the best there is, and said so.
  Best finestFrame(Job& j) {
    if (j.progress) j.progress("the finest frame");
    Plan p = finest(j.frame);
    apply(j.frame, p.ways);
    Drawn d = draw(j.frame, j.scene, j.width, j.height, j.base, j.out.renders, false);
    learn(j.frame, p.ways, *d.attribution);
    if (d.flip->mean > settings.maxFlip) j.out.finestFlip = d.flip->mean;
    return Best{std::move(p), std::move(d)};
  }

  // The shadow density, per frame: half the rule's where the frame stays within E (the shadow
  // pass's texels fall to a quarter), twice where even the finest frame did not meet E.
  void tryShadowDensity(Job& j, Best& best) {
    bool maps = false;
    for (const Light& l : j.scene.lights) maps |= l.shadow == ShadowTechnique::Map;
    if (!maps || !settings.chooseShadowDensity || j.base.shadowMapSize != 0) return;
    const double E = settings.maxFlip;
    const bool within = best.drawn.flip->mean <= E;
    render::RenderOptions other = j.base;
    other.shadowDensity = within ? j.base.shadowDensity / 2 : j.base.shadowDensity * 2;
    if (j.progress) j.progress("shadow density " + std::to_string(other.shadowDensity).substr(0, 5));
    apply(j.frame, best.plan.ways);
    Drawn d = draw(j.frame, j.scene, j.width, j.height, other, j.out.renders, false);
    if (d.flip->mean <= E || (!within && d.flip->mean < best.drawn.flip->mean)) {
      best.drawn = std::move(d);
      j.out.shadowDensity = other.shadowDensity;
      if (best.drawn.flip->mean <= E) j.out.finestFlip = -1;
    }
  }

  // The frame's device time as planned: the least of two frames that are not read back.
  double timeFrame(Job& j) {
    render::RenderOptions timing = j.base;
    timing.shadowDensity = j.out.shadowDensity;
    timing.readBack = false;
    timing.measureGpuTime = true;
    double ms = -1;
    for (int k = 0; k < 2; ++k) {
      renderer.render(j.scene, j.width, j.height, timing);
      const double t = renderer.lastFrame().gpuMilliseconds;
      if (t >= 0) ms = ms < 0 ? t : std::min(ms, t);
    }
    return ms;
  }

  void fill(BudgetFrame& out, const Frame& f, const Plan& p, const Drawn& d) {
    out.objects.clear();
    for (size_t i = 0; i < f.draws.size(); ++i) {
      const Tracked& t = *f.objects[i];
      ObjectChoice c;
      c.name = f.draws[i].name;
      c.mode = p.ways[i].mode;
      c.n = currentTessellation(*geometryAt(t, p.ways[i].n));
      c.modeKept = !t.choosesMode;
      c.nKept = !t.choosesN;
      c.triangles = geometryAt(t, p.ways[i].n)->size().triangles;
      c.pixels = d.attribution ? d.attribution->pixels[i] : size_t(pixelsNow(f, i) + 0.5);
      c.predicted = p.error[i];
      c.measured = d.attribution ? d.attribution->error[i] : -1;
      c.predictedMs = p.ms[i];
      out.objects.push_back(c);
    }
    out.predictedFlip = p.predicted;
    out.predictedMs = p.predictedMs;
    out.gpuMs = d.gpuMs;
    out.measuredFlip = d.flip ? d.flip->mean : -1;
    out.background = d.attribution ? d.attribution->background : background;
  }
};

BudgetRenderer::BudgetRenderer(render::Renderer& renderer, BudgetSettings settings)
    : impl_(std::make_unique<Impl>(Impl{renderer, settings, {}, {}, {}, false, 0})) {
  setMaxFlip(settings.maxFlip);
}
BudgetRenderer::~BudgetRenderer() = default;

void BudgetRenderer::setMaxFlip(double maxFlip) {
  if (!(maxFlip > 0 && maxFlip < 1)) throw std::invalid_argument("the error budget (mean FLIP) must be in (0, 1)");
  impl_->settings.maxFlip = maxFlip;
}

BudgetFrame BudgetRenderer::plan(Scene& scene, uint32_t width, uint32_t height, const render::RenderOptions& options) {
  Impl& im = *impl_;
  const auto start = Clock::now();
  Impl::Frame f = im.frameOf(scene, height);
  if (!im.calibrated || !im.allKnown(f)) return render(scene, width, height, options, true);
  const double E = im.settings.maxFlip;
  Impl::Plan p = im.plan(f, im.settings.aim * E / im.lastBias - im.background);
  im.apply(f, p.ways);
  BudgetFrame out;
  out.maxFlip = E;
  out.shadowDensity = options.shadowDensity;
  out.plans = 1;
  im.fill(out, f, p, Impl::Drawn{});
  out.met = out.predictedFlip <= E;
  out.planSeconds = seconds(start);
  return out;
}
double BudgetRenderer::maxFlip() const { return impl_->settings.maxFlip; }
const CostModel& BudgetRenderer::costModel() const { return impl_->cost; }
bool BudgetRenderer::calibrated() const { return impl_->calibrated; }

BudgetFrame BudgetRenderer::render(Scene& scene, uint32_t width, uint32_t height, const render::RenderOptions& options,
                                   bool measure, const Progress& progress) {
  Impl& im = *impl_;
  const auto start = Clock::now();
  Impl::Frame f = im.frameOf(scene, height);
  measure = measure || !im.calibrated || !im.allKnown(f);
  BudgetFrame out;
  out.maxFlip = im.settings.maxFlip;
  out.shadowDensity = options.shadowDensity;
  Impl::Job job{scene, width, height, options, progress, out, f, measure, start};
  if (measure) {
    if (progress) progress("casting the reference");
    const auto cast = Clock::now();
    f.exact = reference::render(scene, width, height);
    f.truthImage = reference::toImage(*f.exact);
    f.truth.emplace(f.truthImage);
    out.referenceSeconds = seconds(cast);
    if (!im.calibrated || !im.allKnown(f)) im.calibrate(f, scene, width, height, options, out.renders, progress);
  }
  std::optional<Impl::Best> best = im.search(job);
  if (measure) im.preferUniform(job, best);
  if (!best) best = im.finestFrame(job);
  if (measure) {
    im.tryShadowDensity(job, *best);
    im.apply(f, best->plan.ways);
    best->drawn.gpuMs = im.timeFrame(job);
  }
  im.apply(f, best->plan.ways);
  im.fill(out, f, best->plan, best->drawn);
  out.met = out.measuredFlip >= 0 ? out.measuredFlip <= out.maxFlip : out.predictedFlip <= out.maxFlip;
  out.image = std::move(best->drawn.image);
  if (best->drawn.flip) out.flip = std::move(*best->drawn.flip);
  if (measure) out.reference = std::move(f.truthImage);
  out.planSeconds = seconds(start);
  return out;
}

std::string describeChoices(const BudgetFrame& frame) {
  std::string text;
  char line[256];
  for (const ObjectChoice& c : frame.objects) {
    const char* mode = shadingModeName(c.mode);
    std::string n = c.n > 0 ? "N = " + std::to_string(c.n) + (c.nKept ? " (its own)" : "") : "its mesh";
    std::snprintf(line, sizeof line, "%s: %s%s, %s, %zu triangles, %zu pixels: FLIP %.5f predicted", c.name.c_str(), mode,
                  c.modeKept ? " (its own)" : "", n.c_str(), c.triangles, c.pixels, c.predicted);
    text += line;
    if (c.measured >= 0) {
      std::snprintf(line, sizeof line, ", %.5f measured", c.measured);
      text += line;
    }
    text += "\n";
  }
  return text;
}

}  // namespace motorka::budget
