#pragma once
// What `motorka check` leaves in its --out folder: results.json (every figure, what --merge reads),
// junit.xml (the JUnit XML that GitLab, Jenkins and GitHub's test reporters read) and index.html
// (golden | new | FLIP map per case, failures first, a toggle between golden and new in place).
#include "check_run.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace motorka::app {

struct CheckReport {
  std::string suite, suiteFile;
  std::string device, driver, threads, commandLine, date;
  double seconds = 0;
  std::vector<CaseResult> cases;  // in the suite's order
};

nlohmann::json caseJson(const CaseResult& c);
CaseResult caseFromJson(const nlohmann::json& j);  // throws nlohmann::json::exception on a bad row

// "mean <= 0.001, p99 <= 0.05, 10 pixels over 0.1 at most"
std::string thresholdsText(const FlipThresholds& t);

std::string junitXml(const CheckReport& report);
std::string checkHtml(const CheckReport& report);

// results.json, junit.xml and index.html in `dir`, each written whole or not at all.
void writeCheckReports(const std::filesystem::path& dir, const CheckReport& report);
nlohmann::json reportJson(const CheckReport& report);

}  // namespace motorka::app
