#include "check_suite.hpp"

#include "image/input_file.hpp"
#include "image/input_paths.hpp"
#include "scene/work_budget.hpp"
#include "scene_file/located_json.hpp"
#include "scene_file/one_line.hpp"
#include "scene_source.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

namespace motorka::app {
namespace {

using scenefile::LocatedJson;
using scenefile::SceneFileError;
using Json = nlohmann::json;

constexpr size_t kMaxSuiteBytes = size_t(16) << 20;
constexpr size_t kMaxCases = 10000;
// render's options that make no sense for one compared frame.
const std::set<std::string> kNotForACase = {"out", "frames", "fps", "shard", "error-map", "measure-every", "help"};
const std::set<std::string> kThresholdKeys = {"max-mean", "max-p99", "max-pixels", "pixel-flip"};
const std::set<std::string> kPathOptions = {"scene", "mesh", "texture"};

// "maxFlip" and "max-flip" both name --max-flip.
std::string dashed(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c >= 'A' && c <= 'Z') {
      out += '-';
      out += char(c - 'A' + 'a');
    } else {
      out += c;
    }
  }
  return out;
}

// A scratch copy of render's command line, to ask which options exist and to parse a case.
struct RenderLine {
  CLI::App app{"check"};
  RenderCommandOptions options;
  CLI::App* render = nullptr;
  RenderLine() {
    addRenderCommand(app, options);
    render = app.get_subcommand("render");
  }
  const CLI::Option* option(const std::string& name) const { return render->get_option_no_throw("--" + name); }
  // In the order render's --help lists them (--scene first), so that a case's command reads as usual.
  void sortLikeRender(std::vector<std::pair<std::string, std::string>>& args) const {
    const auto listed = render->get_options();
    auto rank = [&](const std::string& o) {
      return size_t(std::find_if(listed.begin(), listed.end(), [&](const CLI::Option* x) { return x->check_lname(o.substr(2)); }) - listed.begin());
    };
    std::stable_sort(args.begin(), args.end(), [&](const auto& a, const auto& b) { return rank(a.first) < rank(b.first); });
  }
};

std::string renderOptionNames(const RenderLine& line) {
  std::string names;
  for (const CLI::Option* o : line.render->get_options()) {
    const std::string n = o->get_lnames().empty() ? "" : o->get_lnames().front();
    if (n.empty() || kNotForACase.count(n)) continue;
    names += (names.empty() ? "" : ", ") + n;
  }
  return names;
}

class SuiteReader {
 public:
  SuiteReader(const LocatedJson& doc, std::filesystem::path dir) : doc_(doc), dir_(std::move(dir)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what, bool atKey = false) const {
    const scenefile::TextPosition at = atKey ? doc_.keyAt(path) : doc_.valueAt(path);
    throw SceneFileError(doc_.file(), at.line, at.column, path, what);
  }

  // The render options and thresholds of one object ("defaults" or a case) into `c`.
  void readSettings(const Json& object, const std::string& path, CheckCase& c, bool isCase) {
    for (const auto& [key, value] : object.items()) {
      const std::string at = scenefile::childPath(path, key);
      if ((isCase && (key == "name" || key == "golden")) || key == "$comment") continue;
      const std::string name = dashed(key);
      if (kThresholdKeys.count(name)) {
        readThreshold(name, value, at, c.thresholds);
        continue;
      }
      const CLI::Option* option = line_.option(name);
      if (!option || kNotForACase.count(name)) {
        fail(at, "'" + key + "' is not a case's key: name, golden, maxMean, maxP99, maxPixels, pixelFlip or one of render's options (" +
                     renderOptionNames(line_) + ")", true);
      }
      setArg(c, "--" + name, argValue(name, option, value, at));
    }
  }

  CheckCase readCase(const Json& value, const std::string& path, const CheckCase& defaults, std::set<std::string>& names) {
    if (!value.is_object()) fail(path, "a case is an object");
    CheckCase c = defaults;
    if (!value.contains("name") || !value.at("name").is_string()) fail(path, "a case needs a \"name\" (a string)");
    c.name = value.at("name").get<std::string>();
    const std::string namePath = scenefile::childPath(path, "name");
    const bool plain = !c.name.empty() && c.name.size() <= 100 && c.name[0] != '.' &&
                       c.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._-") == std::string::npos;
    if (!plain) fail(namePath, "a case's name is 1 to 100 letters, digits, '.', '_' or '-', not starting with '.' (it names files)");
    if (!names.insert(c.name).second) fail(namePath, "a second case named '" + c.name + "'");
    readSettings(value, path, c, true);
    line_.sortLikeRender(c.renderArgs);
    if (value.contains("golden")) {
      const Json& g = value.at("golden");
      if (!g.is_string() || g.get<std::string>().empty()) fail(scenefile::childPath(path, "golden"), "the golden image is a path (a string)");
    }
    // check writes goldens (--update, and the new frame beside a missing one): only where it may read.
    const std::string golden = value.contains("golden") ? value.at("golden").get<std::string>() : "goldens/" + c.name + ".png";
    try {
      c.golden = resolveNamedOutput(golden, dir_).lexically_normal();
    } catch (const InputPathError& e) {
      fail(value.contains("golden") ? scenefile::childPath(path, "golden") : path, e.what());
    }
    if (!c.thresholds.any()) c.thresholds.maxMean = 0.0;
    // Parse the options now, so that a bad value fails the suite before anything is drawn.
    try {
      c.options = parseRenderArgs(c.renderArgs);
      claimCaseMemory(c.options, value, path);
    } catch (const CLI::ParseError& e) {
      // "--tess: Value 0 not in range 1 to 4096": at the case's key for that option, where it has one.
      const std::string what = e.what();
      std::string at = path;
      for (const auto& item : value.items()) {
        if (what.rfind("--" + dashed(item.key()) + ":", 0) == 0) at = scenefile::childPath(path, item.key());
      }
      fail(at, "case '" + c.name + "': " + what);
    }
    return c;
  }

 private:
  // A case's frame, its golden and their FLIP take about 200 bytes a pixel (300 with a budget: the
  // reference and its ids), measured at 2048x2048; a suite's sizes are a file's claim like any other.
  void claimCaseMemory(const RenderCommandOptions& options, const Json& value, const std::string& path) const {
    Size size;
    try {
      size = parseSize(options.size);
    } catch (const std::invalid_argument& e) {
      fail(value.contains("size") ? scenefile::childPath(path, "size") : path, e.what());
    }
    const uint64_t bytes = uint64_t(size.width) * size.height * (options.maxFlip > 0 ? 300 : 200);
    try {
      WorkMeter(processWorkBudget()).claimBytes(bytes, "a case at " + options.size + " (its frame, golden and FLIP)");
    } catch (const BudgetError& e) {
      fail(value.contains("size") ? scenefile::childPath(path, "size") : path, e.what());
    }
  }

  void readThreshold(const std::string& name, const Json& value, const std::string& at, FlipThresholds& t) const {
    if (name == "max-pixels") {
      if (!value.is_number_unsigned()) fail(at, "maxPixels is a whole number of pixels, 0 or more");
      t.maxPixels = value.get<size_t>();
      return;
    }
    if (!value.is_number()) fail(at, "a FLIP threshold is a number from 0 to 1");
    const double v = value.get<double>();
    if (!std::isfinite(v) || v < 0 || v > 1) fail(at, "a FLIP threshold is a number from 0 to 1");
    if (name == "max-mean") t.maxMean = v;
    if (name == "max-p99") t.maxP99 = v;
    if (name == "pixel-flip") t.pixelFlip = v;
  }

  // The option's value as render's command line takes it; nothing for a flag that is false.
  std::optional<std::string> argValue(const std::string& name, const CLI::Option* option, const Json& value, const std::string& at) const {
    const bool flag = option->get_expected_max() == 0;  // CLI11 makes a flag an option expecting no value
    if (flag) {
      if (!value.is_boolean()) fail(at, name + " is true or false");
      if (!value.get<bool>()) return std::nullopt;  // false: the flag left out
      return std::string();
    }
    if (value.is_string()) {
      const std::string text = value.get<std::string>();
      if (text.empty()) fail(at, name + " is empty");
      if (!kPathOptions.count(name) || (name == "scene" && isBuiltinScene(text))) return text;
      // A suite names files as a scene file does: in its folder, the working directory or --allow-path.
      std::string path;
      try {
        path = resolveNamedInput(text, dir_).lexically_normal().string();
        if (name == "scene") checkSceneName(path);
      } catch (const std::exception& e) {  // InputPathError, or not a scene checkSceneName knows
        fail(at, e.what());
      }
      return path;
    }
    if (value.is_number()) return value.dump();  // the shortest text that reads back the same
    fail(at, name + " is a string or a number, as on render's command line");
  }

  static void setArg(CheckCase& c, const std::string& option, const std::optional<std::string>& value) {
    auto same = [&](const auto& a) { return a.first == option; };
    c.renderArgs.erase(std::remove_if(c.renderArgs.begin(), c.renderArgs.end(), same), c.renderArgs.end());
    if (value) c.renderArgs.emplace_back(option, *value);
  }

  const LocatedJson& doc_;
  std::filesystem::path dir_;
  RenderLine line_;
};

}  // namespace

CheckSuite readSuite(const std::string& file) {
  std::string text;
  try {
    text = readInput(file, kMaxSuiteBytes, "the suite");
  } catch (const std::runtime_error& e) {
    throw SceneFileError(file, 0, 0, "", e.what());
  }
  const LocatedJson doc = LocatedJson::parse(text, file);
  SuiteReader reader(doc, std::filesystem::path(file).parent_path());
  const Json& root = doc.root();
  if (!root.is_object()) reader.fail("", "a suite is an object with \"cases\" (and \"name\", \"defaults\")");
  for (const auto& [key, value] : root.items()) {
    if (key != "name" && key != "defaults" && key != "cases" && key != "$schema" && key != "$comment") {
      reader.fail(key, "'" + key + "' is not a suite's key: name, defaults, cases, $schema or $comment", true);
    }
  }
  CheckSuite suite;
  suite.file = file;
  suite.name = std::filesystem::path(file).stem().string();
  if (root.contains("name")) {
    if (!root.at("name").is_string() || root.at("name").get<std::string>().empty()) reader.fail("name", "the suite's name is a string");
    suite.name = root.at("name").get<std::string>();
  }
  CheckCase defaults;
  if (root.contains("defaults")) {
    if (!root.at("defaults").is_object()) reader.fail("defaults", "defaults is an object of render options and thresholds");
    for (const char* caseOnly : {"name", "golden"}) {
      if (root.at("defaults").contains(caseOnly)) reader.fail(scenefile::childPath("defaults", caseOnly), std::string("each case has its own ") + caseOnly, true);
    }
    reader.readSettings(root.at("defaults"), "defaults", defaults, false);
  }
  if (!root.contains("cases") || !root.at("cases").is_array() || root.at("cases").empty()) {
    reader.fail(root.contains("cases") ? "cases" : "", "a suite needs \"cases\": an array of one case or more");
  }
  const Json& cases = root.at("cases");
  if (cases.size() > kMaxCases) reader.fail("cases", std::to_string(cases.size()) + " cases: a suite has at most " + std::to_string(kMaxCases));
  std::set<std::string> names;
  for (size_t i = 0; i < cases.size(); ++i) suite.cases.push_back(reader.readCase(cases[i], scenefile::childPath("cases", i), defaults, names));
  return suite;
}

RenderCommandOptions parseRenderArgs(const std::vector<std::pair<std::string, std::string>>& options) {
  RenderLine line;
  std::vector<std::string> args = {"render"};
  for (const auto& [option, value] : options) {
    if (option.rfind("--", 0) == 0 && kNotForACase.count(option.substr(2))) {
      throw std::invalid_argument(option + " is not an option of one frame drawn in memory");
    }
    args.push_back(option);
    if (!value.empty()) args.push_back(value);
  }
  std::reverse(args.begin(), args.end());  // CLI11 takes a vector of arguments last first
  line.app.parse(args);
  return line.options;
}

std::string caseRenderCommand(const CheckCase& c, const std::string& out) {
  auto quoted = [](const std::string& word) {
    const bool plain = !word.empty() && word.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_./:,=+-") ==
                                            std::string::npos;
    if (plain) return word;
    std::string q = "'";
    for (char ch : word) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return q + "'";
  };
  std::string line = "motorka render";
  for (const auto& [option, value] : c.renderArgs) line += " " + option + (value.empty() ? "" : " " + quoted(value));
  return line + " --out " + quoted(out);
}

}  // namespace motorka::app
