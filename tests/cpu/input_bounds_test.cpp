// The bounds on files from strangers, unit by unit: the nesting scan, the folders a named file may
// lie in, the work budget's arithmetic and sizes, a picture's size from its header alone, and a
// scene that claims too much refused at the object that passes the budget.
#include "image/image.hpp"
#include "image/input_paths.hpp"
#include "scene/adaptive_tessellation.hpp"
#include "scene/work_budget.hpp"
#include "scene_file/json_depth.hpp"
#include "scene_file/scene_builder.hpp"
#include "scene_file/scene_file_error.hpp"
#include "scene_file/scene_reader.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

namespace motorka {
namespace {

namespace fs = std::filesystem;
using scenefile::findDepthExcess;

TEST(JsonDepth, CountsOnlyBracketsOutsideStrings) {
  EXPECT_FALSE(findDepthExcess("[[1]]", 2));
  auto deep = findDepthExcess("[[[1]]]", 2);
  ASSERT_TRUE(deep);
  EXPECT_EQ(deep->offset, 2u);
  EXPECT_EQ(deep->column, 3);
  // Brackets in strings, escaped quotes included, are text.
  EXPECT_FALSE(findDepthExcess(R"({"a": "[[[[\"[[[[", "b": [1]})", 2));
  EXPECT_TRUE(findDepthExcess(R"({"a": "\\", "b": [[2]]})", 2));
  // Positions count lines and characters (UTF-8 sequences as one).
  deep = findDepthExcess("{\n  \"\xc3\xa9\": [[[]]]}", 3);
  ASSERT_TRUE(deep);
  EXPECT_EQ(deep->line, 2);
  EXPECT_EQ(deep->column, 10);
  // Closing more than was opened (malformed) is left to the parser, not counted below zero.
  EXPECT_FALSE(findDepthExcess("]]]][[", 2));
  EXPECT_TRUE(findDepthExcess("]]]][[[", 2));
}

TEST(JsonDepth, ScanIsLinearAtAnyDepth) {
  const size_t depth = 2'000'000;
  const std::string text = std::string(depth, '[') + std::string(depth, ']');
  auto deep = findDepthExcess(text);
  ASSERT_TRUE(deep);
  EXPECT_EQ(deep->offset, scenefile::kMaxJsonDepth);
  EXPECT_FALSE(findDepthExcess(text, depth));
}

TEST(JsonDepth, SceneFileRefusalNamesFilePositionAndLimit) {
  const std::string text = "{\"objects\": " + std::string(500, '[') + std::string(500, ']') + "}";
  try {
    scenefile::readSceneText(text, "deep.json", {.checkFiles = false});
    FAIL() << "accepted";
  } catch (const scenefile::SceneFileError& e) {
    EXPECT_EQ(std::string(e.what()), "deep.json:1:140: arrays and objects nested deeper than 128 levels (the most motorka reads)");
  }
}

class InputPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("motorka_paths_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "scene" / "sub");
    fs::create_directories(root_ / "work");
    fs::create_directories(root_ / "elsewhere");
    for (const fs::path& p : {root_ / "scene/in.png", root_ / "scene/sub/deeper.png", root_ / "elsewhere/photo.png", root_ / "work/w.png"}) {
      std::ofstream(p) << "x";
    }
    fs::create_symlink("../elsewhere/photo.png", root_ / "scene/link.png");
    fs::create_symlink("sub/deeper.png", root_ / "scene/inner_link.png");
    ASSERT_EQ(::mkfifo((root_ / "scene/fifo.png").c_str(), 0600), 0);
    cwd_ = fs::current_path();
    fs::current_path(root_ / "work");
    clearAllowedInputFolders();
  }
  void TearDown() override {
    fs::current_path(cwd_);
    clearAllowedInputFolders();
    fs::remove_all(root_);
  }
  std::string refusal(const std::string& name) {
    try {
      resolveNamedInput(name, root_ / "scene");
    } catch (const InputPathError& e) {
      return e.what();
    }
    return "";
  }
  fs::path root_, cwd_;
};

TEST_F(InputPaths, InsideTheFolderOrTheWorkingDirectory) {
  EXPECT_EQ(resolveNamedInput("in.png", root_ / "scene"), root_ / "scene/in.png");
  EXPECT_EQ(refusal("sub/deeper.png"), "");
  EXPECT_EQ(refusal("sub/../in.png"), "");
  EXPECT_EQ(refusal("inner_link.png"), "");  // a link that stays inside
  EXPECT_EQ(refusal((root_ / "scene/in.png").string()), "");  // absolute, but inside
  EXPECT_EQ(refusal("../work/w.png"), "");    // the working directory
}

TEST_F(InputPaths, RefusesWhatLeavesAndWhatIsNoFile) {
  EXPECT_NE(refusal("../elsewhere/photo.png").find("'../elsewhere/photo.png' is outside the folders motorka may read"), std::string::npos);
  EXPECT_NE(refusal((root_ / "elsewhere/photo.png").string()).find("is outside"), std::string::npos);
  const std::string link = refusal("link.png");
  EXPECT_NE(link.find("it leads to " + (root_ / "elsewhere/photo.png").string()), std::string::npos) << link;
  EXPECT_EQ(refusal("fifo.png"), "'fifo.png' is a FIFO, not a file");
  EXPECT_EQ(refusal("sub"), "'sub' is a folder, not a file");
  EXPECT_EQ(refusal("missing.png"), "no such file: " + (root_ / "scene/missing.png").string());
}

TEST_F(InputPaths, AllowedFoldersAddToThem) {
  EXPECT_NE(refusal("link.png"), "");
  EXPECT_THROW(allowInputFolders((root_ / "nowhere").string()), InputPathError);
  allowInputFolders("::" + (root_ / "elsewhere").string() + ":");  // empty entries are skipped
  EXPECT_EQ(refusal("link.png"), "");
  EXPECT_EQ(refusal("../elsewhere/photo.png"), "");
  EXPECT_NE(refusal("/etc/hostname"), "");
}

TEST(WorkBudget, SizesAndClaims) {
  EXPECT_EQ(parseMemorySize("512M"), uint64_t(512) << 20);
  EXPECT_EQ(parseMemorySize("2GiB"), uint64_t(2) << 30);
  EXPECT_EQ(parseMemorySize("1.5 G"), uint64_t(3) << 29);
  EXPECT_EQ(parseMemorySize("4096"), 4096u);
  EXPECT_EQ(parseMemorySize("64kB"), uint64_t(64) << 10);
  for (const char* bad : {"", "M", "-1G", "12X", "nan", "1e30T"}) EXPECT_THROW(parseMemorySize(bad), std::invalid_argument) << bad;
  EXPECT_GT(defaultMaxMemory(), 0u);

  WorkMeter meter({1000, uint64_t(1) << 20});
  meter.claimTriangles(600, "a");
  try {
    meter.claimTriangles(401, "'b'");
    FAIL() << "accepted";
  } catch (const BudgetError& e) {
    EXPECT_EQ(std::string(e.what()), "'b' draws 401 triangles, 1,001 with the scene's others: over --max-triangles 1,000");
  }
  meter.claimTriangles(400, "c");  // a refused claim is not counted
  EXPECT_EQ(meter.triangles(), 1000u);
  EXPECT_THROW(meter.claimBytes((uint64_t(1) << 20) + 1, "x"), BudgetError);
  meter.claimBytes(uint64_t(1) << 20, "y");
  WorkMeter unbounded({0, 1});
  unbounded.claimTriangles(uint64_t(1) << 40, "z");  // 0: no bound on triangles
}

TEST(ImageHeader, SizeWithoutDecoding) {
  // A PNG's IHDR: its size read, whatever follows (here nothing: the file would not decode).
  std::string png = "\x89PNG\r\n\x1a\n";
  png += std::string("\0\0\0\x0dIHDR", 8) + std::string("\0\0\x40\0\0\0\x10\0", 8);
  auto size = imageHeaderSize(png);
  ASSERT_TRUE(size);
  EXPECT_EQ(size->first, 16384u);
  EXPECT_EQ(size->second, 4096u);
  // A JPEG: an APP0 segment, then the start of frame with height 300 and width 500.
  std::string jpeg = "\xFF\xD8\xFF\xE0" + std::string("\0\x04\0\0", 4) + "\xFF\xC0" + std::string("\0\x0b\x08\x01\x2c\x01\xf4", 7);
  size = imageHeaderSize(jpeg);
  ASSERT_TRUE(size);
  EXPECT_EQ(size->first, 500u);
  EXPECT_EQ(size->second, 300u);
  EXPECT_FALSE(imageHeaderSize("GIF89a"));
  EXPECT_FALSE(imageHeaderSize(std::string("\xFF\xD8\xFF\xDA\0\x02", 6)));
  // The admission sees it before the pixels are made, and refuses them.
  bool asked = false;
  EXPECT_THROW(decodeImage(png, "claims.png", [&](uint32_t w, uint32_t h) {
                 asked = w == 16384 && h == 4096;
                 throw BudgetError("no");
               }),
               BudgetError);
  EXPECT_TRUE(asked);
}

TEST(WorkBudget, SceneRefusedAtTheObjectThatPassesIt) {
  const std::string text = R"({"objects": [
    {"name": "a", "geometry": {"surface": "sphere", "n": 100, "m": 100}},
    {"name": "b", "geometry": {"surface": "sphere", "n": 100, "m": 100}}]})";
  const auto d = scenefile::readSceneText(text, "two.json");
  EXPECT_NO_THROW(scenefile::buildScene(d, "", {.budget = WorkBudget{40000, 0}}));
  try {
    scenefile::buildScene(d, "", {.budget = WorkBudget{39999, 0}});
    FAIL() << "accepted";
  } catch (const scenefile::SceneFileError& e) {
    EXPECT_EQ(std::string(e.what()), "two.json:3:5: objects[1]: 'b' draws 20,000 triangles, 40,000 with the scene's others: over --max-triangles 39,999");
  }
  // One mesh shared by both: its memory is claimed once (101 x 101 vertices of 32 bytes; 100 strips
  // of 202 indices and 99 restarts, 4 bytes each).
  const uint64_t mesh = 101 * 101 * 32 + (100 * 202 + 99) * 4;
  EXPECT_NO_THROW(scenefile::buildScene(d, "", {.budget = WorkBudget{0, mesh}}));
  EXPECT_THROW(scenefile::buildScene(d, "", {.budget = WorkBudget{0, mesh - 1}}), scenefile::SceneFileError);
}

TEST(WorkBudget, TargetErrorsAskNoMoreThanTheBudget) {
  // A sphere filling the view at a hundredth of a pixel's chord error asks for the largest N.
  const std::string text = R"({"camera": {"eye": [0, 0, 3], "lookat": [0, 0, 0]},
    "objects": [{"name": "near", "geometry": {"surface": "sphere", "error": 0.01}}]})";
  Scene scene = scenefile::buildScene(scenefile::readSceneText(text, "near.json"), "");
  const WorkBudget before = processWorkBudget();
  setProcessWorkBudget({100000, 0});
  try {
    applyTargetErrors(scene, 480);
    setProcessWorkBudget(before);
    FAIL() << "accepted";
  } catch (const BudgetError& e) {
    setProcessWorkBudget(before);
    EXPECT_NE(std::string(e.what()).find("'near' at the tessellation its target error asks draws"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("over --max-triangles 100,000"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(applyTargetErrors(scene, 480).empty());  // under the default budget it is chosen
  EXPECT_GT(scene.objects[0]->geometry->size().triangles, 100000u);
}

}  // namespace
}  // namespace motorka
