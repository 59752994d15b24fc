// The foundation slice on lavapipe, checked against analytic values rather than a stored image.
#include "reference/ray_caster.hpp"
#include "scene/shading_model.hpp"
#include "support/gpu_fixture.hpp"
#include "support/reference_check.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace motorka::test {
namespace {

int toByte(double c) { return int(std::lround(std::clamp(c, 0.0, 1.0) * 255.0)); }

// The largest per-channel difference (in 1/255 steps) between a pixel and a linear colour.
int channelError(const std::array<uint8_t, 4>& pixel, const glm::dvec3& expected) {
  int worst = 0;
  for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(pixel[size_t(c)]) - toByte(expected[c])));
  return worst;
}

Scene sliceScene(uint32_t width, uint32_t height, int tessellation = 64) {
  Scene scene = makeSliceScene(tessellation);
  scene.camera.aspect = float(width) / float(height);
  return scene;
}

Scene sphereOnly(uint32_t width, uint32_t height) {
  Scene scene = sliceScene(width, height, 128);
  scene.objects.erase(scene.objects.begin());  // drop the ground
  EXPECT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0]->name, "sphere");
  return scene;
}

// The area in pixels of a sphere's perspective silhouette: the ellipse where the rays through the
// image plane meet the cone tangent to the sphere. In view space, with p = (x, y, -1) on the plane
// z = -1, p is inside iff (p.c)^2 >= |p|^2 |c|^2 cos^2(alpha), sin(alpha) = r / |c|.
double silhouetteAreaPixels(const Camera& camera, glm::dvec3 centreWorld, double radius, uint32_t w, uint32_t h) {
  glm::dvec3 c(glm::dmat4(camera.view()) * glm::dvec4(centreWorld, 1.0));
  double d2 = glm::dot(c, c);
  double k = d2 - radius * radius;  // |c|^2 cos^2(alpha)
  // Q(p) = p^T A p >= 0 with A = c c^T - k I and p = (x, y, -1) is x^T A2 x - 2 b.x + a33 >= 0, that is
  // x^T M x + 2 b.x - a33 <= 0 with M = -A2: an ellipse (x + M^-1 b)^T M (x + M^-1 b) <= b.M^-1 b + a33.
  glm::dmat2 A2(c.x * c.x - k, c.x * c.y, c.x * c.y, c.y * c.y - k);
  glm::dvec2 b(c.x * c.z, c.y * c.z);
  double a33 = c.z * c.z - k;
  glm::dmat2 M = -A2;  // positive definite when the sphere is wholly in front of the eye
  double s = glm::dot(b, glm::inverse(M) * b) + a33;
  double area = 3.14159265358979323846 * s / std::sqrt(glm::determinant(M));
  double sy = 1.0 / std::tan(double(camera.fov) / 2.0), sx = sy / double(camera.aspect);
  return area * (sx * w / 2.0) * (sy * h / 2.0);  // image-plane units to pixels
}

class SliceRender : public GpuTest {};

TEST_F(SliceRender, ImageHasTheRequestedSizeOddSizesToo) {
  for (auto [w, h] : {std::pair{333u, 199u}, std::pair{64u, 64u}, std::pair{1u, 1u}, std::pair{601u, 17u}}) {
    Scene scene = sliceScene(w, h, 16);
    Image8 image = renderer().render(scene, w, h);
    EXPECT_EQ(image.width, w);
    EXPECT_EQ(image.height, h);
    ASSERT_EQ(image.rgba.size(), size_t(w) * h * 4);
    // Through the PNG file and back: same size, same bytes (row pitch and channel order).
    std::string path = testOutputPath("size_" + std::to_string(w) + "x" + std::to_string(h) + ".png");
    writePng(path, image);
    Image8 back = readImage(path);
    EXPECT_EQ(back.width, w);
    EXPECT_EQ(back.height, h);
    EXPECT_EQ(back.rgba, image.rgba);
  }
}

TEST_F(SliceRender, CornersAreTheClearColour) {
  const uint32_t w = 333, h = 199;
  Scene scene = sliceScene(w, h);
  Image8 image = renderer().render(scene, w, h);
  std::vector<DrawItem> draws = scene.collectDraws();
  for (auto [x, y] : {std::pair{0u, 0u}, std::pair{w - 1, 0u}, std::pair{0u, h - 1}, std::pair{w - 1, h - 1}}) {
    ASSERT_FALSE(reference::intersect(draws, reference::pixelRay(scene.camera, w, h, x, y)))
        << "the scene should leave corner " << x << "," << y << " empty";
    auto p = image.at(x, y);
    EXPECT_EQ(int(p[0]), toByte(scene.clearColor.r));
    EXPECT_EQ(int(p[1]), toByte(scene.clearColor.g));
    EXPECT_EQ(int(p[2]), toByte(scene.clearColor.b));
    EXPECT_EQ(int(p[3]), 255);
  }
}

TEST_F(SliceRender, SphereCoversItsAnalyticSilhouette) {
  for (auto [w, h] : {std::pair{333u, 199u}, std::pair{640u, 480u}}) {
    Scene scene = sphereOnly(w, h);
    Image8 image = renderer().render(scene, w, h);
    std::array<uint8_t, 4> clear{uint8_t(toByte(scene.clearColor.r)), uint8_t(toByte(scene.clearColor.g)),
                                 uint8_t(toByte(scene.clearColor.b)), 255};
    size_t covered = 0;
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = 0; x < w; ++x) covered += image.at(x, y) != clear;
    double expected = silhouetteAreaPixels(scene.camera, {0, 1, 0}, 1.0, w, h);
    EXPECT_GT(expected, 500.0);
    std::printf("%ux%u: sphere covers %zu pixels, analytic silhouette %.1f (%.2f%%)\n", w, h, covered, expected,
                100.0 * (double(covered) - expected) / expected);
    EXPECT_NEAR(double(covered), expected, 0.02 * expected) << w << "x" << h;
  }
}

TEST_F(SliceRender, PointNearestTheLightMatchesCpuBlinnPhong) {
  const uint32_t w = 333, h = 199;
  Scene scene = sliceScene(w, h, 128);
  Image8 image = renderer().render(scene, w, h);

  const glm::dvec3 centre(0, 1, 0), light(scene.lights[0].position);
  glm::dvec3 nearest = centre + glm::normalize(light - centre);
  glm::dvec4 clip = glm::dmat4(scene.camera.projection()) * glm::dmat4(scene.camera.view()) * glm::dvec4(nearest, 1);
  auto px = uint32_t((clip.x / clip.w + 1) / 2 * w), py = uint32_t((clip.y / clip.w + 1) / 2 * h);
  ASSERT_LT(px, w);
  ASSERT_LT(py, h);

  // The exact surface point that pixel's centre sees, and its shading on the CPU.
  std::vector<DrawItem> draws = scene.collectDraws();
  reference::Ray ray = reference::pixelRay(scene.camera, w, h, px, py);
  auto hit = reference::intersect(draws, ray);
  ASSERT_TRUE(hit);
  ASSERT_EQ(draws[size_t(hit->item)].name, "sphere");
  EXPECT_LT(glm::distance(hit->position, nearest), 0.05);
  glm::dvec3 V = glm::normalize(ray.origin - hit->position);
  glm::dvec3 expected = blinnPhong(hit->normal, V, hit->position, draws[size_t(hit->item)].material, scene.lights);
  ASSERT_LT(std::max({expected.r, expected.g, expected.b}), 0.95) << "the check needs an unclamped value";

  auto pixel = image.at(px, py);
  EXPECT_LE(channelError(pixel, expected), 2) << "pixel " << px << "," << py << " = " << int(pixel[0]) << ","
                                              << int(pixel[1]) << "," << int(pixel[2]);
  // The UNORM target stores radiance unencoded; an sRGB target would be far off here.
  auto srgb = [](double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055; };
  EXPECT_GT(channelError(pixel, {srgb(expected.r), srgb(expected.g), srgb(expected.b)}), 10);
}

TEST_F(SliceRender, EveryPixelAgreesWithTheRayCastReference) {
  // Where the CPU sees the plane the GPU shows the plane's exact Blinn-Phong colour, where it sees
  // nothing the GPU shows the clear colour, and the sphere is shaded like the exact sphere.
  // Pixels on an edge (a 3x3 neighbourhood that is not all one object) are left out.
  const uint32_t w = 333, h = 199;
  Scene scene = sliceScene(w, h, 128);
  Image8 image = renderer().render(scene, w, h);
  ReferenceAgreement agreement = compareWithReference(image, scene, 2, "slice");
  EXPECT_EQ(scene.collectDraws()[0].name, "ground");
  for (int item : {-1, 0, 1}) EXPECT_GT(agreement.checked[item], 1000u) << "item " << item << " should be in view";
  EXPECT_EQ(agreement.totalWrong(), 0u) << agreement.describe();
}

}  // namespace
}  // namespace motorka::test
