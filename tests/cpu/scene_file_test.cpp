// Scene files: every error case's one line, load -> save -> load, the examples in docs/scenes.md,
// the scenes in scenes/, and what the built scene holds (tracks, mounts, shared meshes).
#include "geometry/polygon_mesh.hpp"
#include "scene/animated_object.hpp"
#include "scene_file/gallery_scene.hpp"
#include "scene_file/luxo_scene.hpp"
#include "scene_file/builtin_scenes.hpp"
#include "scene_file/scene_builder.hpp"
#include "scene_file/located_json.hpp"
#include "scene_file/scene_reader.hpp"
#include "scene_file/scene_writer.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <regex>
#include <sstream>

namespace motorka::scenefile {
namespace {

const std::string kSource = MOTORKA_SOURCE_DIR;

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The one line a bad scene text gives (named "scene.json" in an empty folder).
std::string errorOf(const std::string& text, const ReadOptions& options = {}) {
  try {
    readSceneText(text, "dir/scene.json", options);
  } catch (const SceneFileError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
    return e.what();
  }
  return "(no error)";
}

struct BadCase {
  const char* name;
  const char* text;
  const char* error;
};

// Each error kind of the issue, with its exact line.
const BadCase kBadCases[] = {
    {"Malformed", "{\"objects\": [\n  {\"name\": \"a\",}\n]}",
     "dir/scene.json:2:16: objects[0]: syntax error while parsing object key - unexpected '}'; expected string literal"},
    {"UnknownKeyWithSuggestion", "{\"objects\": [{\"name\": \"a\", \"materal\": {}}]}",
     "dir/scene.json:1:28: objects[0].materal: unknown key 'materal' (did you mean 'material'?)"},
    {"UnknownKeyWithoutSuggestion", "{\"objects\": [], \"zebra\": 1}",
     "dir/scene.json:1:17: zebra: unknown key 'zebra' (expected one of: $schema, tessellation, budget, shading, clearColor, "
     "camera, planarShadows, materials, lights, objects)"},
    {"BudgetOfOne", "{\"budget\": {\"maxFlip\": 1}, \"objects\": []}",
     "dir/scene.json:1:24: budget.maxFlip: expected a number in (0, 1), got 1"},
    {"BudgetWithoutMaxFlip", "{\"budget\": {\"maxflip\": 0.1}, \"objects\": []}",
     "dir/scene.json:1:13: budget.maxflip: unknown key 'maxflip' (did you mean 'maxFlip'?)"},
    {"WrongType", "{\"objects\": [{\"name\": 7}]}", "dir/scene.json:1:23: objects[0].name: expected a string, got a number"},
    {"AxisNotThreeNumbers", "{\"objects\": [{\"transform\": {\"axis\": [1, 0]}}]}",
     "dir/scene.json:1:37: objects[0].transform.axis: expected 3 numbers"},
    {"NegativeTessellation", "{\"objects\": [{\"geometry\": {\"surface\": \"sphere\", \"n\": -4}}]}",
     "dir/scene.json:1:54: objects[0].geometry.n: expected an integer in [1, 4096], got -4"},
    {"ZeroLengthAxis", "{\"objects\": [{\"transform\": {\"axis\": [0, 0, 0]}}]}",
     "dir/scene.json:1:37: objects[0].transform.axis: a zero-length direction (an axis needs a length)"},
    {"NegativeShininess", "{\"materials\": {\"m\": {\"shininess\": -1}}, \"objects\": []}",
     "dir/scene.json:1:35: materials.m.shininess: expected a number in [0, 10000], got -1"},
    {"AlphaOutOfRange", "{\"objects\": [{\"material\": {\"alpha\": 1.5}}]}",
     "dir/scene.json:1:37: objects[0].material.alpha: expected a number in [0, 1], got 1.5"},
    {"NotFiniteLiteral", "{\"camera\": {\"far\": Infinity}, \"objects\": []}",
     "dir/scene.json:1:20: camera.far: not a finite number: JSON has no NaN or Infinity (an infinite far plane is written \"infinite\")"},
    {"NotFiniteOverflow", "{\"camera\": {\"fov\": 1e999}, \"objects\": []}",
     "dir/scene.json:1:20: camera.fov: not a finite number (1e999 does not fit a double)"},
    {"UnknownSurface", "{\"objects\": [{\"geometry\": {\"surface\": \"spere\"}}]}",
     "dir/scene.json:1:39: objects[0].geometry.surface: unknown value 'spere' (did you mean 'sphere'?)"},
    {"MissingMesh", "{\"objects\": [{\"geometry\": {\"surface\": \"mesh\", \"path\": \"cat.obj\"}}]}",
     "dir/scene.json:1:55: objects[0].geometry.path: no such file: dir/cat.obj"},
    {"MissingTexture", "{\"objects\": [{\"texture\": {\"image\": \"wood.png\"}}]}",
     "dir/scene.json:1:36: objects[0].texture.image: no such file: dir/wood.png"},
    {"DuplicateName", "{\"objects\": [{\"name\": \"a\"},\n {\"name\": \"b\", \"children\": [{\"name\": \"a\"}]}]}",
     "dir/scene.json:2:38: objects[1].children[0].name: duplicate object name 'a' (first at objects[0])"},
    {"NineLights",
     "{\"lights\": [{\"position\": [0,1,0,1]}, {\"position\": [0,1,0,1]}, {\"position\": [0,1,0,1]}, {\"position\": [0,1,0,1]},"
     " {\"position\": [0,1,0,1]}, {\"position\": [0,1,0,1]}, {\"position\": [0,1,0,1]}, {\"position\": [0,1,0,1]},"
     " {\"position\": [0,1,0,1]}], \"objects\": []}",
     "dir/scene.json:1:213: lights[8]: more than 8 lights (the shaders take at most 8)"},
    {"KeyframesOutOfOrder", "{\"objects\": [{\"transform\": {\"angle\": {\"keys\": [[0, 0], [2, 90], [1, 45]]}}}]}",
     "dir/scene.json:1:66: objects[0].transform.angle.keys[2][0]: keyframes out of time order: 1 s after 2 s"},
    {"DuplicateKey", "{\"objects\": [],\n \"objects\": []}", "dir/scene.json:2:2: objects: duplicate key 'objects'"},
    {"UnknownMount", "{\"lights\": [{\"position\": [0,1,0,1], \"mount\": \"shad\"}], \"objects\": [{\"name\": \"shade\"}]}",
     "dir/scene.json:1:46: lights[0].mount: no object named 'shad' (did you mean 'shade'?)"},
    {"UnknownMaterial", "{\"materials\": {\"metal\": {}}, \"objects\": [{\"material\": \"metl\"}]}",
     "dir/scene.json:1:55: objects[0].material: no material named 'metl' in 'materials' (did you mean 'metal'?)"},
    {"MissingObjects", "{}", "dir/scene.json:1:1: missing key 'objects'"},
    {"NotAnObject", "[1, 2]", "dir/scene.json:1:1: expected an object, got an array"},
    {"LightW", "{\"lights\": [{\"position\": [0, 1, 0, 2]}], \"objects\": []}",
     "dir/scene.json:1:26: lights[0].position: w must be 1 (a point light) or 0 (a directional light), got 2"},
    // Text quoted from the file stays on the line: control characters are written as escapes.
    {"NewlineInAKey", "{\"objects\": [{\"a\\nb\": 1}]}",
     "dir/scene.json:1:15: objects[0][\"a\\nb\"]: unknown key 'a\\nb' (expected one of: name, geometry, material, texture, "
     "shading, visible, castsShadow, receivesPlanarShadow, transform, children, gltf)"},
    {"ControlCharactersInAValue", "{\"objects\": [{\"gltf\": \"x\\n\\t\\u0001.obj\"}]}",
     "dir/scene.json:1:23: objects[0].gltf: no such file: dir/x\\n\\t\\x01.obj"},
    // fuzz_scene: a coefficient beyond a float's range was accepted and saved as infinity.
    {"HugeCoefficient", "{\"materials\": {\"m\": {\"kd\": 5e50}}, \"objects\": []}",
     "dir/scene.json:1:28: materials.m.kd: expected a number in [0, 1e+06], got 5e+50"},
    {"SwingWithoutPeriod", "{\"objects\": [{\"transform\": {\"angle\": {\"amplitude\": 10}}}]}",
     "dir/scene.json:1:52: objects[0].transform.angle.amplitude: a swing needs a period (seconds)"},
};

class BadSceneFile : public testing::TestWithParam<BadCase> {};

TEST_P(BadSceneFile, GivesItsOneLine) { EXPECT_EQ(errorOf(GetParam().text), GetParam().error); }

INSTANTIATE_TEST_SUITE_P(Errors, BadSceneFile, testing::ValuesIn(kBadCases),
                         [](const testing::TestParamInfo<BadCase>& p) { return std::string(p.param.name); });

// Positions are counted once, as the parser reads: an error far into a long file, on many lines
// or on one, still names its exact line and column, and names found far apart still clash.
TEST(SceneFileErrors, PlacesErrorsFarIntoLongFiles) {
  constexpr int kObjects = 20000;
  std::string lines = "{\"objects\": [\n", oneLine = "{\"objects\": [";
  for (int i = 0; i < kObjects; ++i) {
    const std::string o = "{\"name\": \"o" + std::to_string(i) + "\", \"geometry\": {\"surface\": \"sphere\", \"n\": 3}}";
    lines += o + ",\n";
    oneLine += o + ", ";
  }
  const std::string bad = "{\"geometry\": {\"surface\": \"sphere\", \"n\": 0}}]}";
  const std::string path = "objects[" + std::to_string(kObjects) + "].geometry.n";
  EXPECT_EQ(errorOf(lines + bad), "dir/scene.json:" + std::to_string(kObjects + 2) + ":41: " + path + ": expected an integer in [1, 4096], got 0");
  EXPECT_EQ(errorOf(oneLine + bad), "dir/scene.json:1:" + std::to_string(oneLine.size() + 41) + ": " + path +
                                        ": expected an integer in [1, 4096], got 0");
  EXPECT_EQ(errorOf(lines + "{\"name\": \"o7\"}]}"),
            "dir/scene.json:" + std::to_string(kObjects + 2) + ":10: objects[" + std::to_string(kObjects) +
                "].name: duplicate object name 'o7' (first at objects[7])");
}

TEST(LocatedJsonPaths, HashOnFromAPrefix) {
  EXPECT_EQ(extendPathHash(pathHash("objects"), "[2].axis"), pathHash("objects[2].axis"));
  EXPECT_NE(pathHash("objects[12]"), pathHash("objects[21]"));
}

TEST(SceneFileErrors, AnUnreadableFileIsNamed) {
  try {
    readSceneFile("/nonexistent/scene.json");
    FAIL();
  } catch (const SceneFileError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/scene.json: cannot read the scene file (No such file or directory)");
  }
}

TEST(SceneFileErrors, AMeshThatDoesNotLoadIsPlacedAtItsPath) {
  auto dir = std::filesystem::temp_directory_path() / "motorka_scene_file_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "broken.obj") << "v 0 0 0\nf 1 2 3\n";
  std::ofstream(dir / "scene.json") << "{\"objects\": [\n  {\"geometry\": {\"surface\": \"mesh\", \"path\": \"broken.obj\"}}]}";
  try {
    loadSceneFile((dir / "scene.json").string());
    FAIL();
  } catch (const SceneFileError& e) {
    EXPECT_EQ(e.line, 2);
    EXPECT_EQ(e.column, 44);
    EXPECT_EQ(e.path, "objects[0].geometry.path");
    EXPECT_NE(e.message.find("cannot load the mesh"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// A mesh object that gives no material takes its OBJ's MTL materials, a child per material; one
// that gives a material (or a texture) is one geometry in it, as before.
TEST(SceneFiles, AMeshObjectTakesItsObjsMtlMaterialsUnlessItGivesOne) {
  auto dir = std::filesystem::temp_directory_path() / ("motorka_mesh_mtl_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "two.obj") << "mtllib two.mtl\nv -1 -1 0\nv 0 -1 0\nv 0 1 0\nv -1 1 0\nv 1 -1 0\nv 1 1 0\n"
                                    "usemtl red\nf 1 2 3 4\nusemtl blue\nf 2 5 6 3\n";
  std::ofstream(dir / "two.mtl") << "newmtl red\nKd 0.9 0.1 0.1\nNs 20\nnewmtl blue\nKd 0.1 0.2 0.9\nd 0.5\n";
  std::ofstream(dir / "scene.json") << R"({"objects": [
    {"name": "plain", "geometry": {"surface": "mesh", "path": "two.obj"}, "castsShadow": false},
    {"name": "given", "geometry": {"surface": "mesh", "path": "two.obj"}, "material": {"kd": 0.3}}]})";
  Scene scene = loadSceneFile((dir / "scene.json").string());
  const Object& plain = *scene.objects.at(0);
  EXPECT_EQ(plain.geometry, nullptr);
  ASSERT_EQ(plain.children.size(), 2u);
  EXPECT_EQ(plain.children[0]->name, "plain/red");
  EXPECT_EQ(plain.children[0]->material.kd, glm::vec3(0.9f, 0.1f, 0.1f));
  EXPECT_FLOAT_EQ(plain.children[0]->material.shininess, 20.0f);
  EXPECT_FLOAT_EQ(plain.children[1]->material.alpha, 0.5f);
  EXPECT_FALSE(plain.children[1]->castsShadow);  // the object's own settings carry to its parts
  const Object& given = *scene.objects.at(1);
  ASSERT_NE(given.geometry, nullptr);
  EXPECT_TRUE(given.children.empty());
  EXPECT_EQ(given.material.kd, glm::vec3(0.3f));
  EXPECT_EQ(given.geometry->mesh().indices.size(), 12u);
  std::filesystem::remove_all(dir);
}

TEST(ClosestMatch, SuggestsOnlyTypos) {
  EXPECT_EQ(closestMatch("shinyness", {"ka", "shininess", "alpha"}), "shininess");
  EXPECT_EQ(closestMatch("CastShadow", {"castsShadow", "visible"}), "castsShadow");
  EXPECT_EQ(closestMatch("zebra", {"ka", "shininess", "alpha"}), "");
}

// Every ```json block in docs/scenes.md is a whole scene that loads.
std::vector<std::string> docExamples() {
  std::string doc = readText(kSource + "/docs/scenes.md");
  std::vector<std::string> blocks;
  std::regex block("```json\n([\\s\\S]*?)```");
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), block); it != std::sregex_iterator(); ++it) {
    blocks.push_back((*it)[1].str());
  }
  return blocks;
}

std::vector<std::string> sceneFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(kSource + "/scenes")) {
    if (entry.path().extension() == ".json") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(SceneFileDocs, EveryExampleLoadsAndRoundTrips) {
  auto examples = docExamples();
  ASSERT_GE(examples.size(), 5u) << "docs/scenes.md shows its format by examples";
  for (size_t i = 0; i < examples.size(); ++i) {
    SCOPED_TRACE("example " + std::to_string(i + 1));
    SceneDescription d = readSceneText(examples[i], kSource + "/docs/scenes.md", {.checkFiles = false});
    EXPECT_FALSE(d.objects.empty());
    EXPECT_EQ(readSceneText(writeSceneText(d), "saved.json", {.checkFiles = false}), d);
  }
}

TEST(SceneFiles, LoadSaveLoadGivesTheSameScene) {
  for (const std::string& file : sceneFiles()) {
    SCOPED_TRACE(file);
    SceneDescription d = readSceneFile(file);
    std::string saved = writeSceneText(d);
    SceneDescription again = readSceneText(saved, file);
    EXPECT_EQ(again, d);
    EXPECT_EQ(writeSceneText(again), saved);  // and saving is stable
    Scene scene = buildScene(again, std::filesystem::path(file).parent_path().string());
    EXPECT_FALSE(scene.collectDraws().empty());
  }
}

TEST(SceneFiles, TheBuiltInLuxoIsScenesLuxoJson) {
  EXPECT_EQ(std::string(kLuxoSceneJson), readText(kSource + "/scenes/luxo.json"));
  Scene fromFile = loadSceneFile(kSource + "/scenes/luxo.json");
  Scene builtIn = makeLuxoScene({});
  for (double t : {0.0, 1.7, 9.25}) {
    fromFile.animate(0.0, t);
    builtIn.animate(0.0, t);
    auto a = fromFile.collectDraws();
    auto b = builtIn.collectDraws();
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].name, b[i].name);
      EXPECT_EQ(a[i].M, b[i].M) << a[i].name << " at t = " << t;
    }
  }
}

TEST(SceneFiles, TheBuiltInGalleryIsScenesGalleryJson) {
  EXPECT_EQ(std::string(kGallerySceneJson), readText(kSource + "/scenes/gallery.json"));
  Scene fromFile = loadSceneFile(kSource + "/scenes/gallery.json");
  Scene builtIn = makeGalleryScene({});
  for (double t : {0.0, 2.2}) {
    fromFile.animate(0.0, t);
    builtIn.animate(0.0, t);
    auto a = fromFile.collectDraws();
    auto b = builtIn.collectDraws();
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].M, b[i].M) << a[i].name;
      EXPECT_EQ(a[i].wave.has_value(), b[i].wave.has_value());
      if (a[i].wave) {
        EXPECT_EQ(a[i].wave->phase, b[i].wave->phase);
      }
    }
  }
  EXPECT_EQ(fromFile.camera.eye, builtIn.camera.eye);
}

TEST(SceneFiles, TracksAnimateInDegreesAndKeysInterpolate) {
  SceneDescription d = readSceneText(R"({
    "objects": [{"name": "arm", "transform": {"axis": [0, 1, 0], "angle": {"rate": 90}},
                 "children": [{"name": "tip", "transform": {"translation": {"keys": [[0, [1, 0, 0]], [2, [3, 0, 0]]]}},
                               "geometry": {"surface": "sphere", "n": 4}}]}]})",
                                     "t.json");
  Scene scene = buildScene(d, "");
  scene.animate(0.0, 1.0);  // a quarter turn about y; the tip halfway between its keys, at x = 2
  auto draws = scene.collectDraws();
  ASSERT_EQ(draws.size(), 1u);
  glm::dvec3 tip(draws[0].M[3]);
  // The angle is a float (as the GPU takes it): 1e-6 is its rounding at these sizes.
  EXPECT_NEAR(tip.x, 0.0, 1e-6);
  EXPECT_NEAR(tip.z, -2.0, 1e-6);
  scene.animate(0.0, 5.0);  // past the last key: it stays; the arm has turned 450 degrees
  tip = glm::dvec3(scene.collectDraws()[0].M[3]);
  EXPECT_NEAR(tip.x, 0.0, 1e-6);
  EXPECT_NEAR(tip.z, -3.0, 1e-6);
}

TEST(SceneFiles, ASwingFollowsItsSine) {
  Track<double> t;
  t.value = 10;
  t.amplitude = 5;
  t.period = 4;
  t.phase = 0;
  EXPECT_DOUBLE_EQ(t.at(0.0), 10.0);
  EXPECT_DOUBLE_EQ(t.at(1.0), 15.0);
  EXPECT_NEAR(t.at(3.0), 5.0, 1e-12);
  Track<double> looped;
  looped.keys = {{1.0, 0.0}, {3.0, 4.0}};
  looped.loop = true;
  EXPECT_DOUBLE_EQ(looped.at(2.0), 2.0);
  EXPECT_DOUBLE_EQ(looped.at(4.0), 2.0);  // one span later
  EXPECT_DOUBLE_EQ(looped.at(-1.0), 0.0);
}

TEST(SceneFiles, APivotIsTheCentreOfRotation) {
  SceneDescription d = readSceneText(R"({"objects": [{"geometry": {"surface": "sphere", "n": 4},
    "transform": {"pivot": [1, 0, 0], "axis": [0, 0, 1], "angle": 180}}]})",
                                     "p.json");
  Scene scene = buildScene(d, "");
  glm::dvec4 origin = scene.collectDraws()[0].M * glm::dvec4(0, 0, 0, 1);  // turned half round (1, 0, 0)
  EXPECT_NEAR(origin.x, 2.0, 1e-6);
  EXPECT_NEAR(origin.y, 0.0, 1e-6);
  glm::dmat4 product = scene.collectDraws()[0].M * scene.collectDraws()[0].Minv;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(product[c][r], c == r ? 1.0 : 0.0, 1e-12);
}

TEST(SceneFiles, SameSurfacesShareOneMeshAndLightsMount) {
  Scene scene = loadSceneFile(kSource + "/scenes/luxo.json");
  auto draws = scene.collectDraws();
  auto find = [&](const std::string& name) {
    return *std::find_if(draws.begin(), draws.end(), [&](const DrawItem& d) { return d.name == name; });
  };
  EXPECT_EQ(find("joint1.sphere").geometry, find("joint3.sphere").geometry);
  EXPECT_EQ(find("rod1").geometry, find("base").geometry);
  EXPECT_NE(find("rod1").geometry, find("shade").geometry);
  EXPECT_EQ(scene.lights[0].mount.object, scene.find("shade"));
  EXPECT_EQ(scene.lights[0].mount.housing, scene.find("shade"));
  EXPECT_EQ(scene.lights[1].shadow, ShadowTechnique::Map);
}

TEST(SceneFiles, TheCommandLineTessellationReplacesTheFilesOnly) {
  SceneDescription d = readSceneText(R"({"tessellation": 12, "objects": [
    {"name": "a", "geometry": {"surface": "sphere"}}, {"name": "b", "geometry": {"surface": "sphere", "n": 5}},
    {"name": "c", "geometry": {"surface": "torus"}}]})",
                                     "t.json");
  for (std::optional<int> n : {std::optional<int>(), std::optional<int>(20)}) {
    Scene scene = buildScene(d, "", {n});
    auto draws = scene.collectDraws();
    auto* a = dynamic_cast<const SurfaceGeometry*>(draws[0].geometry.get());
    auto* b = dynamic_cast<const SurfaceGeometry*>(draws[1].geometry.get());
    auto* c = dynamic_cast<const SurfaceGeometry*>(draws[2].geometry.get());
    EXPECT_EQ(a->n(), n.value_or(12));
    EXPECT_EQ(b->n(), 5);
    EXPECT_EQ(c->m(), 2 * n.value_or(12));
  }
}

}  // namespace
}  // namespace motorka::scenefile
