// A model without a camera framed whole (scene_file/default_view.hpp, Camera::frame): long thin
// boxes along each axis at 4:3, 16:9 and 1:2 keep every corner inside the view with the margin the
// rule leaves, and no closer than needed (some corner near an edge); a changed aspect frames again;
// an animated model is framed over its whole animation.
#include "geometry/polygon_mesh.hpp"
#include "scene/animated_object.hpp"
#include "scene_file/default_view.hpp"

#include <gtest/gtest.h>

namespace motorka {
namespace {

// The largest |x| and |y| of the box's corners in normalized device coordinates, and whether all
// lie between the near and far planes.
struct Fit {
  double x = 0, y = 0;
  bool depthInside = true;
};
Fit fitOf(const Camera& camera, const glm::dvec3& low, const glm::dvec3& high) {
  Fit f;
  const glm::dmat4 VP = glm::dmat4(camera.projection()) * camera.viewDouble();
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 p((k & 1) ? high.x : low.x, (k & 2) ? high.y : low.y, (k & 4) ? high.z : low.z);
    const glm::dvec4 c = VP * glm::dvec4(p, 1.0);
    f.x = std::max(f.x, std::abs(c.x / c.w));
    f.y = std::max(f.y, std::abs(c.y / c.w));
    f.depthInside &= c.w > 0 && c.z / c.w > 0.0 && c.z / c.w < 1.0;
  }
  return f;
}

Scene boxScene(const glm::dvec3& low, const glm::dvec3& high) {
  MeshData mesh;
  mesh.topology = Topology::Triangles;
  for (int k = 0; k < 8; ++k) {
    Vertex v{};
    v.position = glm::vec3((k & 1) ? high.x : low.x, (k & 2) ? high.y : low.y, (k & 4) ? high.z : low.z);
    v.normal = {0, 0, 1};
    mesh.vertices.push_back(v);
  }
  mesh.indices = {0, 1, 3, 0, 3, 2, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4};
  Scene scene;
  auto object = std::make_unique<Object>();
  object->geometry = PolygonMesh::fromTriangles(mesh, false, "box");
  scene.add(std::move(object));
  return scene;
}

TEST(Framing, LongThinModelsFitWholeAtEveryAspect) {
  const std::vector<std::pair<glm::dvec3, glm::dvec3>> boxes{
      {{-20, -0.5, -0.5}, {20, 0.5, 0.5}},    // an engine's length along x
      {{-0.3, 0, -0.3}, {0.3, 15, 0.3}},      // a mast
      {{-1, -1, -40}, {1, 1, 40}},            // a rail along z
      {{100, 200, 300}, {101, 201, 301}}};    // small, far from the origin
  for (const auto& [low, high] : boxes) {
    Scene scene = boxScene(low, high);
    scenefile::frameScene(scene);
    for (float aspect : {4.0f / 3.0f, 16.0f / 9.0f, 0.5f, 1.0f}) {
      scene.camera.setAspect(aspect);
      const Fit f = fitOf(scene.camera, low, high);
      EXPECT_LE(f.x, 1.0 / 1.05 + 1e-6) << "aspect " << aspect << " box " << high.x;
      EXPECT_LE(f.y, 1.0 / 1.05 + 1e-6) << "aspect " << aspect << " box " << high.x;
      EXPECT_GT(std::max(f.x, f.y), 0.9 / 1.05) << "framed tight, aspect " << aspect;
      EXPECT_TRUE(f.depthInside) << "aspect " << aspect;
    }
  }
}

TEST(Framing, AModelFarOutOrAPointIsFramedWithAnEyeOfItsOwn) {
  // fuzz_gltf: a box 1e18 from the origin has no point one unit from its centre in double.
  for (const auto& [low, high] : std::vector<std::pair<glm::dvec3, glm::dvec3>>{{glm::dvec3(1e18), glm::dvec3(1e18 + 4e3)},
                                                                               {glm::dvec3(1e18), glm::dvec3(1e18)},
                                                                               {glm::dvec3(0.0), glm::dvec3(0.0)}}) {
    Camera camera;
    ASSERT_NO_THROW(camera.frame({low, high, glm::normalize(glm::dvec3(0.6, 0.5, 0.8))}));
    EXPECT_NE(camera.eye, camera.lookat);
    EXPECT_NO_THROW(camera.viewDouble());
    EXPECT_LT(camera.nearPlane, camera.farPlane);
  }
}

TEST(Framing, AnAnimatedModelIsFramedOverItsAnimation) {
  Scene scene = boxScene({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5});
  // The box travels from x = 0 to x = 10 over two seconds.
  auto mover = std::make_unique<AnimatedObject>();
  Track<glm::dvec3> path;
  path.keys = {{0.0, glm::dvec3(0.0)}, {2.0, glm::dvec3(10, 0, 0)}};
  mover->tracks.translation = path;
  mover->add(std::move(scene.objects.front()));
  scene.objects.clear();
  scene.add(std::move(mover));
  scenefile::frameScene(scene);
  scene.camera.setAspect(16.0f / 9.0f);
  for (double t : {0.0, 1.0, 2.0}) {
    scene.animate(0.0, t);
    const glm::dvec3 at(10.0 * t / 2.0, 0, 0);
    const Fit f = fitOf(scene.camera, at - 0.5, at + 0.5);
    EXPECT_LE(f.x, 1.0) << "t = " << t;
    EXPECT_LE(f.y, 1.0) << "t = " << t;
  }
}

}  // namespace
}  // namespace motorka
