#include "check_report.hpp"

#include "html_text.hpp"
#include "image/output_file.hpp"

#include <algorithm>
#include <cstdio>

namespace motorka::app {
namespace {

using Json = nlohmann::json;

Json optionalNumber(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

size_t count(const CheckReport& r, CaseStatus s) {
  return size_t(std::count_if(r.cases.begin(), r.cases.end(), [&](const CaseResult& c) { return c.status == s; }));
}

}  // namespace

std::string thresholdsText(const FlipThresholds& t) {
  std::string s;
  auto add = [&](const std::string& part) { s += (s.empty() ? "" : ", ") + part; };
  if (t.maxMean) add("mean <= " + number(*t.maxMean, "%g"));
  if (t.maxP99) add("p99 <= " + number(*t.maxP99, "%g"));
  if (t.maxPixels) add(std::to_string(*t.maxPixels) + " pixels over " + number(t.pixelFlip, "%g") + " at most");
  return s;
}

Json caseJson(const CaseResult& c) {
  Json j = {{"name", c.name}, {"status", caseStatusName(c.status)}, {"message", c.message}, {"exceeded", c.exceeded},
            {"compared", c.compared}, {"width", c.width}, {"height", c.height}, {"golden_width", c.goldenWidth},
            {"golden_height", c.goldenHeight}, {"golden", c.golden}, {"command", c.command}, {"drawn_with", c.drawnWith},
            {"seconds", c.seconds}, {"updated", c.updated}, {"new_image", c.newImage}, {"golden_image", c.goldenImage},
            {"flip_image", c.flipImage}};
  j["thresholds"] = {{"max_mean", optionalNumber(c.thresholds.maxMean)}, {"max_p99", optionalNumber(c.thresholds.maxP99)},
                     {"max_pixels", c.thresholds.maxPixels ? Json(*c.thresholds.maxPixels) : Json(nullptr)},
                     {"pixel_flip", c.thresholds.pixelFlip}};
  if (c.compared) {
    j["flip"] = {{"mean", c.stats.mean}, {"p95", c.stats.p95}, {"p99", c.stats.p99}, {"max", c.stats.max},
                 {"pixels", c.stats.pixels}, {"pixels_over", c.stats.pixelsOver}};
  }
  return j;
}

CaseResult caseFromJson(const Json& j) {
  CaseResult c;
  c.name = j.at("name").get<std::string>();
  const std::string status = j.at("status").get<std::string>();
  c.status = CaseStatus::Error;
  for (CaseStatus s : {CaseStatus::Passed, CaseStatus::Failed, CaseStatus::NoGolden, CaseStatus::Error}) {
    if (status == caseStatusName(s)) c.status = s;
  }
  c.message = j.at("message").get<std::string>();
  c.exceeded = j.at("exceeded").get<std::vector<std::string>>();
  c.compared = j.at("compared").get<bool>();
  c.width = j.at("width").get<uint32_t>();
  c.height = j.at("height").get<uint32_t>();
  c.goldenWidth = j.at("golden_width").get<uint32_t>();
  c.goldenHeight = j.at("golden_height").get<uint32_t>();
  for (auto [key, field] : {std::pair{"golden", &c.golden}, {"command", &c.command}, {"drawn_with", &c.drawnWith},
                            {"updated", &c.updated}, {"new_image", &c.newImage}, {"golden_image", &c.goldenImage},
                            {"flip_image", &c.flipImage}}) {
    *field = j.at(key).get<std::string>();
  }
  c.seconds = j.at("seconds").get<double>();
  const Json& t = j.at("thresholds");
  if (!t.at("max_mean").is_null()) c.thresholds.maxMean = t.at("max_mean").get<double>();
  if (!t.at("max_p99").is_null()) c.thresholds.maxP99 = t.at("max_p99").get<double>();
  if (!t.at("max_pixels").is_null()) c.thresholds.maxPixels = t.at("max_pixels").get<size_t>();
  c.thresholds.pixelFlip = t.at("pixel_flip").get<double>();
  c.stats.pixelFlip = c.thresholds.pixelFlip;
  if (c.compared) {
    const Json& f = j.at("flip");
    c.stats.mean = f.at("mean").get<double>();
    c.stats.p95 = f.at("p95").get<double>();
    c.stats.p99 = f.at("p99").get<double>();
    c.stats.max = f.at("max").get<double>();
    c.stats.pixels = f.at("pixels").get<size_t>();
    c.stats.pixelsOver = f.at("pixels_over").get<size_t>();
  }
  return c;
}

Json reportJson(const CheckReport& r) {
  Json cases = Json::array();
  for (const CaseResult& c : r.cases) cases.push_back(caseJson(c));
  return {{"suite", r.suite}, {"suite_file", r.suiteFile}, {"device", r.device}, {"driver", r.driver},
          {"lp_num_threads", r.threads}, {"command_line", r.commandLine}, {"date", r.date}, {"seconds", r.seconds},
          {"cases", cases}};
}

std::string junitXml(const CheckReport& r) {
  const size_t failures = count(r, CaseStatus::Failed) + count(r, CaseStatus::NoGolden), errors = count(r, CaseStatus::Error);
  const std::string head = "tests=\"" + std::to_string(r.cases.size()) + "\" failures=\"" + std::to_string(failures) + "\" errors=\"" +
                           std::to_string(errors) + "\" skipped=\"0\" time=\"" + number(r.seconds, "%.3f") + "\"";
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"motorka check\" " + head + ">\n";
  x += "  <testsuite name=\"" + xmlEscape(r.suite) + "\" " + head + " timestamp=\"" + xmlEscape(r.date) + "\" hostname=\"" + xmlEscape(r.device) + "\">\n";
  x += "    <properties>\n      <property name=\"device\" value=\"" + xmlEscape(r.device) + "\"/>\n      <property name=\"driver\" value=\"" +
       xmlEscape(r.driver) + "\"/>\n      <property name=\"suite_file\" value=\"" + xmlEscape(r.suiteFile) + "\"/>\n    </properties>\n";
  for (const CaseResult& c : r.cases) {
    x += "    <testcase name=\"" + xmlEscape(c.name) + "\" classname=\"" + xmlEscape(r.suite) + "\" file=\"" + xmlEscape(r.suiteFile) +
         "\" time=\"" + number(c.seconds, "%.3f") + "\"";
    std::string body = c.command + "\n";
    if (c.compared) body += "FLIP " + describeFlipStats(c.stats) + "\n";
    if (!thresholdsText(c.thresholds).empty()) body += "thresholds: " + thresholdsText(c.thresholds) + "\n";
    if (!c.updated.empty()) body += "wrote " + c.updated + "\n";
    if (c.status == CaseStatus::Passed) {
      x += ">\n      <system-out>" + xmlEscape(body) + "</system-out>\n    </testcase>\n";
      continue;
    }
    const bool error = c.status == CaseStatus::Error;
    const std::string type = error ? "error" : c.status == CaseStatus::NoGolden ? "no golden" : c.compared ? "over threshold" : "size";
    x += ">\n      <" + std::string(error ? "error" : "failure") + " message=\"" + xmlEscape(c.message) + "\" type=\"" + type + "\">" +
         xmlEscape(body) + "</" + (error ? "error" : "failure") + ">\n    </testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

void writeCheckReports(const std::filesystem::path& dir, const CheckReport& report) {
  writeTextOutput((dir / "results.json").string(), reportJson(report).dump(2) + "\n");
  writeTextOutput((dir / "junit.xml").string(), junitXml(report));
  writeTextOutput((dir / "index.html").string(), checkHtml(report));
}

}  // namespace motorka::app
