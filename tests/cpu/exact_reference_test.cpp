// The reference renderer's exact geometry: Newton refinement onto parametric surfaces against their
// closed forms and the torus's quartic, mesh hits against hand-computed barycentric values, the
// transparency composite against the analytic one, and whole frames against the closed-form caster.
#include "geometry/polygon_mesh.hpp"
#include "geometry/surfaces.hpp"
#include "image/flip.hpp"
#include "reference/ray_caster.hpp"
#include "reference/surface_refinement.hpp"
#include "reference/traced_scene.hpp"
#include "scene_file/luxo_scene.hpp"
#include "scene_file/gltf_loader.hpp"
#include "scene_file/scene_builder.hpp"
#include "scene_file/scene_reader.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

namespace motorka {
namespace {

using Filter = reference::TracedScene::Filter;

std::unique_ptr<Object> objectWith(std::shared_ptr<const Geometry> geometry, glm::vec3 scale, glm::vec3 translation,
                                   float angle = 0.0f, glm::vec3 axis = {0, 0, 1}) {
  auto o = std::make_unique<Object>();
  o->geometry = std::move(geometry);
  o->transform.scale = scale;
  o->transform.translation = translation;
  o->transform.angle = angle;
  o->transform.axis = axis;
  return o;
}

Scene oneObject(std::shared_ptr<const ParamSurface> surface, bool closed) {
  Scene scene;
  scene.camera.eye = {0.3f, 4.0f, 6.0f};
  scene.camera.lookat = {0.0f, 0.0f, 0.0f};
  scene.add(objectWith(std::make_shared<SurfaceGeometry>(surface, 8, 8, closed), {1.3f, 0.8f, 1.1f}, {0.2f, -0.1f, 0.3f}, 0.7f,
                       {1, 2, 3}));
  return scene;
}

TEST(SurfaceDomain, SeamsPolesAndBoundariesAreFoundBySampling) {
  auto sphere = reference::analyzeDomain(Sphere());
  EXPECT_TRUE(sphere.periodicU && !sphere.periodicV && sphere.collapsedV0 && sphere.collapsedV1);
  auto torus = reference::analyzeDomain(Torus());
  EXPECT_TRUE(torus.periodicU && torus.periodicV);
  auto cylinder = reference::analyzeDomain(Cylinder());
  EXPECT_TRUE(cylinder.periodicU && !cylinder.periodicV && !cylinder.collapsedV0 && !cylinder.collapsedV1);
  EXPECT_FALSE(cylinder.contains(0.3, 1.001));
  EXPECT_TRUE(cylinder.contains(1.2, 0.5));  // past the seam: the same surface
  auto plane = reference::analyzeDomain(Plane());
  EXPECT_FALSE(plane.periodicU || plane.periodicV || plane.collapsedU0 || plane.collapsedV0);
  EXPECT_FALSE(plane.contains(-0.01, 0.5));
  auto disc = reference::analyzeDomain(Disc());
  EXPECT_TRUE(disc.periodicU && disc.collapsedV0 && !disc.collapsedV1);
}

// From a start as far off as a hit on a coarse tessellation (half a cell of N = 32 in u and v, 0.1%
// in t), Newton lands on the closed-form hit.
TEST(Refinement, LandsOnTheClosedFormHitOfSphereCylinderAndParaboloid) {
  const std::vector<std::pair<std::string, std::shared_ptr<const ParamSurface>>> surfaces{
      {"sphere", std::make_shared<Sphere>()}, {"cylinder", std::make_shared<Cylinder>()},
      {"paraboloid", std::make_shared<Paraboloid>()}, {"disc", std::make_shared<Disc>()}};
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const auto& [name, surface] : surfaces) {
    Scene scene = oneObject(surface, false);
    const std::vector<DrawItem> draws = scene.collectDraws();
    const reference::SurfaceDomain domain = reference::analyzeDomain(*surface);
    int checked = 0, otherRoot = 0;
    double worstPosition = 0, worstNormal = 0;
    for (int k = 0; k < 2000; ++k) {
      const reference::Ray ray{{unit(random) * 3, 4 + unit(random), 5 + unit(random)},
                               glm::dvec3(unit(random) * 0.3, -0.6 + unit(random) * 0.2, -0.8 + unit(random) * 0.2)};
      auto exact = reference::intersect(draws, ray);
      if (!exact) continue;
      const double u0 = exact->uv.x + unit(random) / 64, v0 = std::clamp(exact->uv.y + unit(random) / 64, 0.0, 1.0);
      auto refined = reference::refineHit(*surface, domain, draws[0].M, ray.origin, ray.direction, u0, v0,
                                          exact->t * (1 + 1e-3 * unit(random)), 1.5 / 32);
      // Near a rim the start can lie past the boundary, and Newton may end there: a miss, and the
      // tracer looks further along the ray. Nowhere may it end on another point.
      if (!refined) continue;
      // Near a silhouette the ray's other root is as close; it crosses the surface the other way,
      // which `crossing` tells the tracer (it then starts again on the near side).
      if ((glm::dot(refined->normal, ray.direction) < 0) != (glm::dot(exact->normal, ray.direction) < 0)) {
        ++otherRoot;
        continue;
      }
      ++checked;
      worstPosition = std::max(worstPosition, glm::length(refined->position - exact->position));
      worstNormal = std::max(worstNormal, glm::length(refined->normal - exact->normal));
    }
    std::printf("%s: %d refined hits (%d on the other root), largest distance from the closed-form hit %.2e, normal %.2e\n",
                name.c_str(), checked, otherRoot, worstPosition, worstNormal);
    EXPECT_GT(checked, 100) << name;
    EXPECT_LT(otherRoot * 20, checked) << name;
    EXPECT_LT(worstPosition, 1e-8) << name;  // kRefineTolerance of the surface's size, with the ray's slant
    EXPECT_LT(worstNormal, 1e-6) << name;    // the closed form's Minv is float; the limit normal at a pole 1e-7 off
  }
}

// The tracer (tessellate, Embree, refine) against the closed-form caster, ray for ray.
TEST(TracedScene, AgreesWithTheClosedFormCasterOnEveryRay) {
  for (auto surface : std::vector<std::shared_ptr<const ParamSurface>>{std::make_shared<Sphere>(), std::make_shared<Cylinder>(),
                                                                      std::make_shared<Paraboloid>(), std::make_shared<Plane>()}) {
    Scene scene = oneObject(surface, false);
    scene.camera.aspect = 4.0f / 3.0f;
    const std::vector<DrawItem> draws = scene.collectDraws();
    const reference::TracedScene traced(draws, scene.camera, 120);
    int both = 0, onlyOne = 0;
    double worst = 0;
    for (uint32_t y = 0; y < 120; ++y)
      for (uint32_t x = 0; x < 160; ++x) {
        const reference::Ray ray = reference::pixelRay(scene.camera, 160, 120, x, y);
        auto exact = reference::intersect(draws, ray);
        auto traced1 = traced.nearest(ray, INFINITY, Filter::Opaque);
        if (bool(exact) != bool(traced1)) {
          ++onlyOne;
          continue;
        }
        if (!exact) continue;
        ++both;
        worst = std::max(worst, glm::length(exact->position - traced1->position));
      }
    std::printf("%d rays hit both, %d only one (silhouette), largest distance %.2e\n", both, onlyOne, worst);
    EXPECT_GT(both, 1000);
    EXPECT_LE(onlyOne, 6);  // within kChordPixels of the silhouette
    EXPECT_LT(worst, 1e-6);
  }
}

// The real roots of a polynomial (coefficients c[0] + c[1] t + ...) in [a, b], ascending: its
// derivative's roots split [a, b] into monotone pieces, each bisected where it changes sign.
std::vector<double> realRoots(const std::vector<double>& c, double a, double b) {
  auto at = [&](double t) {
    double v = 0;
    for (size_t k = c.size(); k-- > 0;) v = v * t + c[k];
    return v;
  };
  std::vector<double> cuts{a};
  if (c.size() > 2) {
    std::vector<double> derivative;
    for (size_t k = 1; k < c.size(); ++k) derivative.push_back(double(k) * c[k]);
    for (double t : realRoots(derivative, a, b)) cuts.push_back(t);
  }
  cuts.push_back(b);
  std::vector<double> roots;
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    double lo = cuts[k], hi = cuts[k + 1];
    if ((at(lo) > 0) == (at(hi) > 0)) continue;
    for (int i = 0; i < 200; ++i) {
      double m = 0.5 * (lo + hi);
      ((at(lo) > 0) == (at(m) > 0) ? lo : hi) = m;
    }
    roots.push_back(0.5 * (lo + hi));
  }
  return roots;
}

// A ray-torus hit solves (|p|^2 + R^2 - r^2)^2 = 4 R^2 (p.x^2 + p.y^2) with p = o + t d, |d| = 1:
// the quartic t^4 + 4 (o.d) t^3 + (2 s + 4 (o.d)^2 - 4 R^2 (d.x^2 + d.y^2)) t^2 + ... (s = |o|^2 + R^2 - r^2).
std::optional<double> torusRoot(glm::dvec3 o, glm::dvec3 d, double R, double r) {
  const double od = glm::dot(o, d), s = glm::dot(o, o) + R * R - r * r, k = 4 * R * R;
  const double dxy = d.x * d.x + d.y * d.y, oxy = o.x * d.x + o.y * d.y, oo = o.x * o.x + o.y * o.y;
  const std::vector<double> quartic{s * s - k * oo, 4 * od * s - 2 * k * oxy, 2 * s + 4 * od * od - k * dxy, 4 * od, 1.0};
  std::vector<double> roots = realRoots(quartic, 1e-9, 100.0);
  if (roots.empty()) return std::nullopt;
  return roots.front();
}

TEST(TracedScene, TorusHitsAreTheQuarticsRoots) {
  Scene scene;
  scene.camera.eye = {0.5f, -3.0f, 2.5f};
  scene.camera.aspect = 1.0f;
  scene.add(objectWith(std::make_shared<SurfaceGeometry>(std::make_shared<Torus>(1.0, 0.5), 8, 8, true), glm::vec3(1.0f),
                       glm::vec3(0.0f)));
  const std::vector<DrawItem> draws = scene.collectDraws();
  const reference::TracedScene traced(draws, scene.camera, 100);
  int checked = 0, missed = 0;
  double worst = 0;
  for (uint32_t y = 0; y < 100; ++y)
    for (uint32_t x = 0; x < 100; ++x) {
      const reference::Ray ray = reference::pixelRay(scene.camera, 100, 100, x, y);
      const glm::dvec3 d = glm::normalize(ray.direction);
      auto root = torusRoot(ray.origin, d, 1.0, 0.5);
      auto hit = traced.nearest({ray.origin, d}, INFINITY, Filter::Opaque);
      if (bool(root) != bool(hit)) {
        ++missed;
        continue;
      }
      if (!root) continue;
      ++checked;
      worst = std::max(worst, std::abs(hit->t - *root));
      // The analytic normal: the gradient of the implicit torus.
      glm::dvec3 p = hit->position, c = glm::normalize(glm::dvec3(p.x, p.y, 0));
      EXPECT_NEAR(glm::dot(hit->normal, glm::normalize(p - c)), 1.0, 1e-9);
    }
  std::printf("torus: %d hits, %d silhouette rays one side only, largest |t - root| %.2e\n", checked, missed, worst);
  EXPECT_GT(checked, 2000);
  EXPECT_LE(missed, 4);
  EXPECT_LT(worst, 1e-8);  // kRefineTolerance of the torus's size, over the cosine of a grazing ray
}

TEST(TracedScene, MeshHitsInterpolateTheFilesNormalsAndTextureCoordinates) {
  MeshData mesh;
  mesh.topology = Topology::Triangles;
  mesh.vertices = {{{0, 0, 0}, glm::normalize(glm::vec3(0, 0.3f, 1)), {0.0f, 0.0f}},
                   {{2, 0, 0}, glm::normalize(glm::vec3(0.4f, 0, 1)), {1.0f, 0.0f}},
                   {{0, 2, 0}, glm::normalize(glm::vec3(-0.2f, -0.1f, 1)), {0.0f, 0.5f}}};
  mesh.indices = {0, 1, 2};
  Scene scene;
  scene.camera.eye = {0, 0, 5};
  scene.add(objectWith(PolygonMesh::fromTriangles(mesh, false, "triangle"), glm::vec3(1.0f), glm::vec3(1, 1, -1)));
  const std::vector<DrawItem> draws = scene.collectDraws();
  const reference::TracedScene traced(draws, scene.camera, 100);
  const double b1 = 0.2, b2 = 0.3, b0 = 1 - b1 - b2;  // the barycentric weights of vertices 1 and 2
  const glm::dvec3 target = glm::dvec3(1, 1, -1) + b1 * glm::dvec3(2, 0, 0) + b2 * glm::dvec3(0, 2, 0);
  auto hit = traced.nearest({{0.1, -0.2, 5}, target - glm::dvec3(0.1, -0.2, 5)}, INFINITY, Filter::Opaque);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 1.0, 1e-12);
  EXPECT_NEAR(glm::length(hit->position - target), 0.0, 1e-12);
  glm::dvec3 n = glm::normalize(b0 * glm::dvec3(mesh.vertices[0].normal) + b1 * glm::dvec3(mesh.vertices[1].normal) +
                                b2 * glm::dvec3(mesh.vertices[2].normal));
  EXPECT_NEAR(glm::length(hit->normal - n), 0.0, 1e-12);
  EXPECT_NEAR(hit->uv.x, 0.2, 1e-12);   // b1 * 1
  EXPECT_NEAR(hit->uv.y, 0.15, 1e-12);  // b2 * 0.5
  EXPECT_FALSE(traced.nearest({{0.1, -0.2, 5}, {0, 0, -1}}, INFINITY, Filter::Opaque));  // beside the triangle
}

// Three panes of colour c_i and opacity a_i, in no particular tree order: seen from either side
// the pixel is their composite back to front, C = a c + (1 - a) C over the clear colour.
TEST(ReferenceRenderer, TransparentPanesCompositeInDepthOrderFromBothSides) {
  struct Pane {
    float z;
    glm::vec3 colour;
    float alpha;
  };
  const std::vector<Pane> panes{{-1.0f, {0.9f, 0.1f, 0.1f}, 0.5f}, {0.5f, {0.1f, 0.8f, 0.2f}, 0.3f}, {-2.5f, {0.2f, 0.3f, 0.9f}, 0.7f}};
  for (float side : {1.0f, -1.0f}) {
    Scene scene;
    scene.clearColor = {0.05f, 0.1f, 0.15f, 1.0f};
    scene.camera.eye = {0, 0, 6 * side - 1};
    scene.camera.lookat = {0, 0, -1};
    scene.lights.push_back({glm::vec3(1.0f), glm::vec3(0.0f), glm::vec4(0, 0, 1, 0)});  // ambient only
    for (const Pane& p : panes) {
      auto o = objectWith(std::make_shared<SurfaceGeometry>(std::make_shared<Plane>(), 1, 1, false), glm::vec3(2.0f), {0, 0, p.z});
      o->material.ka = p.colour;
      o->material.kd = glm::vec3(0.0f);
      o->material.alpha = p.alpha;
      scene.add(std::move(o));
    }
    std::vector<Pane> order = panes;
    std::sort(order.begin(), order.end(), [&](const Pane& a, const Pane& b) { return a.z * side < b.z * side; });  // far first
    glm::dvec3 expected(scene.clearColor);
    for (const Pane& p : order) expected = double(p.alpha) * glm::dvec3(p.colour) + (1 - double(p.alpha)) * expected;
    const reference::ReferenceImage image = reference::render(scene, 9, 9);
    const glm::dvec3 centre = image.radiance[4 * 9 + 4];
    EXPECT_NEAR(glm::length(centre - expected), 0.0, 1e-6) << "side " << side;
    EXPECT_EQ(image.item[4 * 9 + 4], side > 0 ? 1 : 2);  // the nearest pane
  }
}

// Pixels where the two casters disagree by more than rounding (one level), and how many of them
// are not on an edge of the closed-form image (a change of item or a colour step of more than 24
// levels within two pixels: a silhouette or a shadow edge). One level is the tracer's grazing
// self-shadow: a shadow ray leaving a convex surface at N.L < 0.01 can dip under it and out
// again between two chords, which lie inside it, so such a light's last percent may reach.
struct Disagreement {
  double meanFlip;
  size_t differing, offEdges;
};

Disagreement compareCasters(const Scene& scene, uint32_t w, uint32_t h) {
  const reference::ReferenceImage closed = reference::renderClosedForm(scene, w, h), traced = reference::render(scene, w, h);
  const Image8 a = reference::toImage(closed), b = reference::toImage(traced);
  Disagreement d{flip(a, b).mean, 0, 0};
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      int step = 0;
      for (int k = 0; k < 3; ++k) step = std::max(step, std::abs(int(a.at(x, y)[size_t(k)]) - int(b.at(x, y)[size_t(k)])));
      if (step <= 1) continue;
      ++d.differing;
      bool edge = false;
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
          const int xx = std::clamp(int(x) + dx, 0, int(w) - 1), yy = std::clamp(int(y) + dy, 0, int(h) - 1);
          edge |= closed.item[size_t(yy) * w + size_t(xx)] != closed.item[size_t(y) * w + x];
          for (int k = 0; k < 3; ++k) edge |= std::abs(int(a.at(uint32_t(xx), uint32_t(yy))[size_t(k)]) - int(a.at(x, y)[size_t(k)])) > 24;
        }
      d.offEdges += !edge;
    }
  return d;
}

TEST(ReferenceRenderer, AgreesWithTheClosedFormCasterOnSphereAndLuxoGrandpa) {
  Scene sphere = makeHighlightSphereScene(64);
  LuxoOptions options;
  options.time = 2.5;
  Scene luxo = makeLuxoScene(options);
  for (Scene* scene : {&sphere, &luxo}) {
    scene->camera.aspect = 640.0f / 480.0f;
    const Disagreement d = compareCasters(*scene, 640, 480);
    std::printf("mean FLIP %.2e between the casters, %zu pixels differ, %zu of them off an edge\n", d.meanFlip, d.differing,
                d.offEdges);
    EXPECT_LE(d.meanFlip, 1e-4);
    EXPECT_EQ(d.offEdges, 0u);
  }
}

// A closed solid shows only its outside, as the GPU culls its back faces: from inside a closed
// dome the eye sees past it, and a light inside a closed caster is not blocked by it (its shadow
// map culls the faces that turn away from the light), while from outside the same solid blocks.
TEST(TracedScene, ClosedSolidsAreCulledAsTheGpuCullsThem) {
  Scene scene;
  scene.camera.eye = {0, 0, 0};
  scene.camera.lookat = {0, 0, -1};
  scene.add(objectWith(std::make_shared<SurfaceGeometry>(std::make_shared<Sphere>(), 16, 16, true), glm::vec3(30.0f), glm::vec3(0.0f)));
  scene.add(objectWith(std::make_shared<SurfaceGeometry>(std::make_shared<Plane>(), 1, 1, false), glm::vec3(2.0f), {0, 0, -10}));
  const std::vector<DrawItem> draws = scene.collectDraws();
  const reference::TracedScene traced(draws, scene.camera, 100);
  auto seen = traced.nearest({{0, 0, 0}, {0, 0, -1}}, INFINITY, Filter::Opaque);
  ASSERT_TRUE(seen);
  EXPECT_EQ(seen->item, 1);  // the plane inside the dome, not the dome's inside
  EXPECT_FALSE(traced.nearest({{0, 0, 0}, {0, 1, 0}}, INFINITY, Filter::Opaque));  // the dome from inside: culled
  // Shadow rays toward a light at the dome's centre, from a point outside: its faces toward the
  // point turn away from the light, so it does not block; toward a light beyond it, it does.
  EXPECT_FALSE(traced.nearest({{0, 40, 0}, {0, -40, 0}}, 1.0, Filter::Casters));
  auto beyond = traced.nearest({{0, 40, 0}, {0, -80, 0}}, 1.0, Filter::Casters);  // leaves the dome at y = -30
  ASSERT_TRUE(beyond);
  EXPECT_EQ(beyond->item, 0);
  EXPECT_NEAR(beyond->position.y, -30.0, 1e-6);
}

// No scene the renderer accepts is refused by the reference: every bundled scene file, the glTF
// and every example in docs/scenes.md whose files exist gets a reference frame that sees it.
TEST(ReferenceRenderer, DrawsEveryBundledSceneAndEveryDocumentedExample) {
  const std::string source = MOTORKA_SOURCE_DIR;
  std::vector<std::pair<std::string, Scene>> scenes;
  for (const char* file : {"/scenes/luxo.json", "/scenes/gallery.json", "/scenes/orrery.json"}) {
    scenes.emplace_back(file, scenefile::loadSceneFile(source + file));
  }
  scenes.emplace_back("table.gltf", scenefile::gltfScene(scenefile::loadGltf(source + "/scenes/table.gltf")));
  std::ifstream in(source + "/docs/scenes.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::regex block("```json\n([\\s\\S]*?)```");
  int example = 0, drawable = 0;
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), block); it != std::sregex_iterator(); ++it) {
    ++example;
    scenefile::SceneDescription d;
    try {
      d = scenefile::readSceneText((*it)[1].str(), source + "/docs/scenes.md");
    } catch (const std::exception&) {
      continue;  // names a mesh, texture or glTF that is not in the repository (models/chair.glb)
    }
    ++drawable;
    scenes.emplace_back("docs/scenes.md example " + std::to_string(example), scenefile::buildScene(d, source + "/docs"));
  }
  EXPECT_GE(drawable, 4);
  for (auto& [name, scene] : scenes) {
    scene.camera.aspect = 4.0f / 3.0f;
    const reference::ReferenceImage image = reference::render(scene, 64, 48);
    const size_t seen = size_t(std::count_if(image.item.begin(), image.item.end(), [](int i) { return i >= 0; }));
    EXPECT_GT(seen, 16u) << name;  // of 3,072 pixels: some examples show one small object
  }
}

}  // namespace
}  // namespace motorka
