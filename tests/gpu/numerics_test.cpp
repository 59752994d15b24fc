// Numerical soundness at the extremes: depth order at great distances, near and far planes, a
// scene far from the origin, a view straight along up, mirrored, flattened, huge and tiny objects,
// tessellation at its limits, lights at infinity and on a surface, triangles crossing w = 0.
#include "gpu/scene_builders.hpp"
#include "image/flip.hpp"
#include "reference/reference_renderer.hpp"
#include "render/gpu_mesh.hpp"
#include "scene_file/luxo_scene.hpp"
#include "support/gpu_fixture.hpp"
#include "support/reference_check.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace motorka::test {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

class Numerics : public GpuTest {
 protected:
  static Image8 render(const Scene& scene, uint32_t w, uint32_t h) { return renderer().render(scene, w, h); }
  static void expectSame(const Image8& a, const Image8& b, const std::string& what, Tolerance t = {2, 0.003, 0.3}) {
    Comparison c = compareImages(a, b, t);
    EXPECT_TRUE(c.passes(t)) << what << ": " << c.describe();
  }
};

Material flat(glm::vec3 colour) { return {colour, glm::vec3(0), glm::vec3(0), 1.0f}; }

// Two quads facing the camera at distances z and z(1 + 1e-6): the red one in front must hide the
// green one behind wherever they overlap. Returns the pixels where green shows through, in the
// worse of the two drawing orders (when the depths round to the same value, the order decides).
size_t wronglyOrdered(render::Renderer& r, double zOverNear, DepthMode mode, bool greenFirst) {
  const double near = 0.01, z = zOverNear * near;
  Scene scene;
  scene.clearColor = {0, 0, 0, 1};
  scene.camera.eye = {0, 0, 0};
  scene.camera.lookat = {0, 0, -1};
  scene.camera.nearPlane = float(near);
  scene.camera.farPlane = mode == DepthMode::Reversed ? kInf : float(100 * z);
  scene.camera.depth = mode;
  scene.lights.push_back({glm::vec3(1.0f), glm::vec3(0.0f), glm::vec4(0, 0, 1, 0)});
  auto green = quadAt({0, 0, -z * (1 + 1e-6)}, glm::vec2(float(z)), flat({0, 1, 0}));
  auto red = quadAt({0, 0, -z}, glm::vec2(float(z * 0.3)), flat({1, 0, 0}));
  if (greenFirst) {
    scene.add(std::move(green));
    scene.add(std::move(red));
  } else {
    scene.add(std::move(red));
    scene.add(std::move(green));
  }
  Image8 image = r.render(scene, 128, 128);
  size_t wrong = 0;
  for (uint32_t y = 40; y < 88; ++y)
    for (uint32_t x = 40; x < 88; ++x) wrong += image.at(x, y)[1] > 128;  // inside the red quad's image
  return wrong;
}

size_t wronglyOrdered(render::Renderer& r, double zOverNear, DepthMode mode) {
  return std::max(wronglyOrdered(r, zOverNear, mode, true), wronglyOrdered(r, zOverNear, mode, false));
}

TEST_F(Numerics, ReversedZKeepsSurfacesOrderedOutToAMillionTimesNear) {
  std::printf("z/near   reversed-Z wrong   standard wrong   (of 2304 pixels)\n");
  int standardFailures = 0;
  for (double ratio : {1e1, 1e2, 1e3, 1e4, 1e5, 1e6}) {
    size_t reversed = wronglyOrdered(renderer(), ratio, DepthMode::Reversed);
    size_t standard = wronglyOrdered(renderer(), ratio, DepthMode::Standard);
    std::printf("%-8.0e %-18zu %zu\n", ratio, reversed, standard);
    EXPECT_EQ(reversed, 0u) << "z/near = " << ratio;
    standardFailures += standard > 0;
  }
  // The standard projection does fail out there (its depth rounds the two surfaces to one value
  // and then rounding or drawing order decides): the comparison can see a failure.
  EXPECT_GE(standardFailures, 3);
}

TEST_F(Numerics, NearAndFarPlanesAtTheirExtremes) {
  Scene base = makeLuxoScene({24, 2.0});
  base.camera.aspect = 4.0f / 3.0f;
  Image8 expected = render(base, 160, 120);
  for (float nearPlane : {1e-4f, 1e-2f, 1.0f}) {
    for (float farPlane : {1e2f, 1e4f, kInf}) {
      for (DepthMode mode : {DepthMode::Reversed, DepthMode::Standard}) {
        if (mode == DepthMode::Standard && nearPlane < 1e-3f && farPlane > 1e3f) continue;  // standard's known failure
        Scene scene = makeLuxoScene({24, 2.0});
        scene.camera.aspect = 4.0f / 3.0f;
        scene.camera.nearPlane = nearPlane;
        scene.camera.farPlane = farPlane;
        scene.camera.depth = mode;
        expectSame(render(scene, 160, 120), expected,
                   "near " + std::to_string(nearPlane) + " far " + std::to_string(farPlane) +
                       (mode == DepthMode::Reversed ? " reversed" : " standard"));
      }
    }
  }
}

void translate(Scene& scene, glm::dvec3 offset) {
  for (auto& object : scene.objects) object->transform.translation += offset;
  for (Light& l : scene.lights) l.position += glm::vec4(glm::vec3(offset) * l.position.w, 0.0f);
  scene.camera.eye += offset;
  scene.camera.lookat += offset;
}

TEST_F(Numerics, AScene1e5FromTheOriginLooksLikeTheSameSceneAtTheOrigin) {
  Scene home = makeSliceScene(64);
  home.camera.aspect = 4.0f / 3.0f;
  Image8 expected = render(home, 320, 240);
  for (glm::dvec3 offset : {glm::dvec3(1e5, 0, 0), glm::dvec3(1e5, 1e5, -1e5), glm::dvec3(-3.3e5, 12.5, 7e4)}) {
    Scene away = makeSliceScene(64);
    away.camera.aspect = 4.0f / 3.0f;
    translate(away, offset);
    expectSame(render(away, 320, 240), expected, "offset " + std::to_string(offset.x));
  }
}

// The reference is traced relative to the eye (Embree is single precision): far from the origin it
// draws the same exact frame, so the error map of the same GPU frame is the same.
TEST_F(Numerics, TheErrorMapFarFromTheOriginIsTheErrorMapAtIt) {
  auto errorOf = [&](Scene& scene, Image8* truth) {
    scene.camera.aspect = 4.0f / 3.0f;
    *truth = reference::toImage(reference::render(scene, 320, 240));
    return flip(*truth, render(scene, 320, 240));
  };
  Scene home = makeSliceScene(32);
  Image8 homeTruth;
  const FlipResult atHome = errorOf(home, &homeTruth);
  for (glm::dvec3 offset : {glm::dvec3(1e5, 0, 0), glm::dvec3(1e5, 1e5, -1e5), glm::dvec3(-3.3e5, 12.5, 7e4)}) {
    Scene away = makeSliceScene(32);
    translate(away, offset);
    Image8 awayTruth;
    const FlipResult there = errorOf(away, &awayTruth);
    const size_t moved = test::differingPixels(awayTruth, homeTruth);
    std::printf("offset %g: %zu reference pixels differ, mean FLIP %.6f against %.6f at the origin\n", offset.x, moved, there.mean,
                atHome.mean);
    EXPECT_LE(moved, 2u);
    EXPECT_NEAR(there.mean, atHome.mean, 0.02 * atHome.mean);
  }
}

TEST_F(Numerics, LookingStraightAlongUpIsDefined) {
  for (double y : {8.0, -8.0}) {
    Scene scene = makeSliceScene(32);
    scene.camera.eye = {0, y, 0};
    scene.camera.lookat = {0, 0, 0};
    scene.camera.up = {0, 1, 0};  // parallel to the view direction: the fallback up is used
    Image8 fallback = render(scene, 96, 96);
    scene.camera.up = {1, 0, 0};  // the fallback's choice, given explicitly
    expectSame(fallback, render(scene, 96, 96), "eye y = " + std::to_string(y), {0, 0.0, 0.0});
  }
}

TEST_F(Numerics, ARotationAboutAZeroAxisIsNoRotation) {
  Scene a = makeSliceScene(32), b = makeSliceScene(32);
  b.objects[1]->transform.axis = {0, 0, 0};
  b.objects[1]->transform.angle = 1.3f;
  expectSame(render(a, 96, 96), render(b, 96, 96), "zero axis", {0, 0.0, 0.0});
}

TEST_F(Numerics, MirroredSolidsKeepTheirNormalsAndWindingUnderCulling) {
  Scene plain = makeSliceScene(64);
  Image8 expected = render(plain, 200, 150);
  for (glm::vec3 mirror : {glm::vec3(-1, 1, 1), glm::vec3(1, -1, 1), glm::vec3(-1, -1, -1)}) {
    Scene mirrored = makeSliceScene(64);
    mirrored.objects[1]->transform.scale = mirror;  // a sphere is its own mirror image
    expectSame(render(mirrored, 200, 150), expected, "mirror " + std::to_string(mirror.x) + std::to_string(mirror.y));
  }
}

TEST_F(Numerics, AZeroScaleFlattensASphereIntoADisc) {
  auto sceneWith = [](std::unique_ptr<Object> object) {
    Scene scene;
    scene.clearColor = {0, 0, 0, 1};
    scene.camera.eye = {0.3, 0.2, 4};
    scene.camera.lookat = {0, 0, 0};
    scene.lights.push_back({glm::vec3(0.1f), glm::vec3(0.8f), glm::vec4(0.5f, 1.0f, 3.0f, 1.0f)});
    scene.add(std::move(object));
    return scene;
  };
  const Material m{glm::vec3(0.1f), glm::vec3(0.6f, 0.4f, 0.2f), glm::vec3(0.3f), 20.0f};
  auto flattened = sphereAt({0, 0, 0}, 1.0f, m, 64);
  flattened->transform.scale = {1, 1, 0};
  auto disc = std::make_unique<Object>();
  disc->geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Disc>(), 8, 64, false);
  disc->material = m;
  expectSame(render(sceneWith(std::move(flattened)), 160, 160), render(sceneWith(std::move(disc)), 160, 160),
             "flattened sphere against disc");
}

void scaleAll(Scene& scene, double s) {
  auto root = std::make_unique<Object>();
  root->transform.scale = glm::vec3(float(s));
  for (auto& object : scene.objects) root->add(std::move(object));
  scene.objects.clear();
  scene.add(std::move(root));
  for (Light& l : scene.lights) l.position = glm::vec4(glm::vec3(l.position) * (l.position.w != 0.0f ? float(s) : 1.0f), l.position.w);
  scene.camera.eye *= s;
  scene.camera.lookat *= s;
  scene.camera.nearPlane *= float(s);
  scene.camera.farPlane *= float(s);
}

TEST_F(Numerics, HugeAndTinyScenesLookTheSame) {
  Scene unit = makeSliceScene(64);
  Image8 expected = render(unit, 200, 150);
  for (double s : {1e6, 1e-6}) {
    Scene scaled = makeSliceScene(64);
    scaleAll(scaled, s);
    expectSame(render(scaled, 200, 150), expected, "scale " + std::to_string(s));
  }
}

TEST_F(Numerics, TessellationAtItsSmallestRenders) {
  for (int n : {1, 2, 3}) {
    Scene scene = makeSliceScene(n);
    Image8 image = render(scene, 64, 64);
    EXPECT_EQ(image.width, 64u);
    EXPECT_GT(renderer().lastFrame().triangles, 0u);
  }
}

TEST_F(Numerics, A4096By4096PlaneRendersAndTooMuchIsRefusedBeforeAllocating) {
  Scene scene = makeSliceScene(8);
  scene.objects[0]->geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Plane>(), 4096, 4096, false);
  Image8 fine = render(scene, 64, 48);
  EXPECT_EQ(renderer().lastFrame().triangles, 2u * 4096u * 4096u + 2u * 8u * 8u);
  renderer().releaseUnused();
  scene.objects[0]->geometry.reset();  // let the big mesh go
  renderer().releaseUnused();

  Scene tooBig = makeSliceScene(8);
  tooBig.objects[1]->geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Sphere>(), 20000, 20000, true);
  try {
    render(tooBig, 64, 48);
    FAIL() << "a 20000 x 20000 sphere (12 GiB of vertices) was not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sphere"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tessellation"), std::string::npos) << e.what();
  }
}

TEST(MeshLimits, RefuseWhatDoesNotFit) {
  render::MeshLimits limits{1 << 20, 0xFFFFFFFEu};  // a 1 MiB device
  EXPECT_NO_THROW(render::checkMeshFits(tessellatedSize(100, 100), limits, "small"));
  EXPECT_THROW(render::checkMeshFits(tessellatedSize(400, 400), limits, "big"), std::invalid_argument);
  render::MeshLimits wide{uint64_t(1) << 40, 0xFFFFFFFEu};
  EXPECT_THROW(render::checkMeshFits({uint64_t(1) << 33, 6}, wide, "many"), std::invalid_argument);
  EXPECT_THROW(Plane().tessellate(70000, 70000), std::invalid_argument);  // more than 2^32 vertices
}

TEST_F(Numerics, APointLightFarAwayConvergesToTheDirectionalLight) {
  const glm::vec3 direction = glm::normalize(glm::vec3(4, 6, 5));
  Scene directional = makeSliceScene(64), far = makeSliceScene(64);
  directional.lights[0].position = glm::vec4(direction, 0.0f);
  far.lights[0].position = glm::vec4(direction * 1e6f, 1.0f);
  expectSame(render(far, 200, 150), render(directional, 200, 150), "light at 1e6", {1, 0.0005, 0.05});
}

TEST_F(Numerics, LightsOnASurfaceOrWithZeroLeMatchTheReference) {
  Scene onSurface = makeSliceScene(128);
  onSurface.lights[0].position = {0.7f, 0.0f, 1.3f, 1.0f};  // lying on the ground plane
  ReferenceAgreement a = compareWithReference(render(onSurface, 200, 150), onSurface, 2, "light_on_surface");
  EXPECT_EQ(a.totalWrong(), 0u) << a.describe();
  Scene dark = makeSliceScene(128);
  dark.lights[0].Le = glm::vec3(0.0f);
  ReferenceAgreement b = compareWithReference(render(dark, 200, 150), dark, 2, "zero_le");
  EXPECT_EQ(b.totalWrong(), 0u) << b.describe();
  // The toon rule lights a point only from a light that emits: with Le = 0 every surface is at half
  // strength (its silhouette black), not lit where N.L > 0.5.
  dark.setShading(ShadingMode::Npr);
  ReferenceAgreement c = compareWithReference(render(dark, 200, 150), dark, 2, "zero_le_npr");
  size_t checked = 0;
  for (const auto& [item, count] : c.checked) checked += count;
  EXPECT_LE(c.totalWrong(), checked / 200) << c.describe();  // where |N.V| crosses 0.2 between vertex and exact normals
  Scene lit = makeSliceScene(128);
  lit.setShading(ShadingMode::Npr);
  EXPECT_GT(test::differingPixels(render(lit, 200, 150), render(dark, 200, 150)), 1000u) << "the emitting light lights some";
}

TEST_F(Numerics, TrianglesCrossingTheEyePlaneAreClipped) {
  // The camera just above a huge two-triangle plane that reaches far behind it: its triangles
  // cross w = 0, and every visible pixel must still be the plane's exact shading.
  Scene scene;
  scene.clearColor = {0, 0, 0, 1};
  scene.camera.eye = {0.2, 0.05, 0.1};
  scene.camera.lookat = {0, 0, -3};
  scene.camera.nearPlane = 0.01f;
  scene.camera.farPlane = kInf;
  scene.camera.aspect = 4.0f / 3.0f;
  scene.lights.push_back({glm::vec3(0.2f), glm::vec3(0.7f), glm::vec4(1, 3, -2, 1)});
  scene.add(groundPlane(1000.0f, {glm::vec3(0.2f), glm::vec3(0.6f), glm::vec3(0.3f), 10.0f}));
  scene.add(sphereAt({0, 0.5f, -3}, 0.5f, {glm::vec3(0.1f), glm::vec3(0.6f, 0.2f, 0.1f), glm::vec3(0.3f), 20.0f}, 128));
  ReferenceAgreement a = compareWithReference(render(scene, 200, 150), scene, 2, "crossing_w0");
  EXPECT_GT(a.checked[0], 5000u);
  EXPECT_EQ(a.totalWrong(), 0u) << a.describe();
}

TEST_F(Numerics, NonFiniteSceneValuesAreRefused) {
  auto expectRefused = [&](Scene scene, const char* what) {
    EXPECT_THROW(render(scene, 32, 32), std::invalid_argument) << what;
  };
  Scene a = makeSliceScene(8);
  a.objects[1]->transform.translation.x = std::nan("");
  expectRefused(std::move(a), "NaN translation");
  Scene b = makeSliceScene(8);
  b.lights[0].Le.y = kInf;
  expectRefused(std::move(b), "infinite Le");
  Scene c = makeSliceScene(8);
  c.objects[0]->material.kd.x = std::nanf("");
  expectRefused(std::move(c), "NaN material");
  Scene d = makeSliceScene(8);
  d.camera.fov = std::nanf("");
  expectRefused(std::move(d), "NaN fov");
  Scene e = makeSliceScene(8);
  e.camera.eye.z = -kInf;
  expectRefused(std::move(e), "infinite eye");
}

}  // namespace
}  // namespace motorka::test
