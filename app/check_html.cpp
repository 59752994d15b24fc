// index.html of `motorka check`: one page, its images beside it in images/, no network. Each case
// shows golden | new | FLIP map; the first picture flips between golden and new in place (a click
// or its button), which is how a reviewer sees a one-pixel shift that side by side hides.
#include "check_report.hpp"
#include "html_text.hpp"

#include <cstdio>
#include <sstream>

namespace motorka::app {
namespace {

// The failing cases first (errors, then failures, then missing goldens), each group in suite order.
std::vector<const CaseResult*> failuresFirst(const CheckReport& r) {
  std::vector<const CaseResult*> order;
  for (CaseStatus s : {CaseStatus::Error, CaseStatus::Failed, CaseStatus::NoGolden, CaseStatus::Passed}) {
    for (const CaseResult& c : r.cases) {
      if (c.status == s) order.push_back(&c);
    }
  }
  return order;
}

const char* kStyle = R"(body{font-family:system-ui,sans-serif;margin:1.5em;color:#222;background:#fafafa}
h1{font-size:1.4em;margin:0 0 .3em} .meta{color:#555;font-size:.9em;margin:.2em 0}
.summary{font-size:1.1em;margin:.6em 0} .summary b.bad{color:#b00} .summary b.good{color:#070}
section.case{background:#fff;border:1px solid #ddd;border-left:6px solid #7a7;border-radius:4px;padding:.6em 1em;margin:1em 0}
section.case.failed,section.case.nogolden{border-left-color:#c33} section.case.error{border-left-color:#a0a}
h2{font-size:1.1em;margin:.2em 0} .badge{font-size:.75em;padding:.1em .5em;border-radius:3px;color:#fff;background:#7a7;vertical-align:middle}
.failed .badge,.nogolden .badge{background:#c33} .error .badge{background:#a0a}
.why{color:#b00;margin:.3em 0} table.figures{border-collapse:collapse;font-size:.9em;margin:.4em 0}
table.figures td,table.figures th{border:1px solid #ddd;padding:.15em .6em;text-align:right} td.over{background:#fdd;font-weight:bold}
.images{display:flex;flex-wrap:wrap;gap:1em} figure{margin:0;width:min-content} figure img{display:block;image-rendering:pixelated;border:1px solid #ccc;cursor:default}
figure.toggle img{cursor:pointer} figcaption{font-size:.85em;color:#444;margin-top:.2em}
pre.command{background:#f0f0f0;padding:.4em .6em;overflow-x:auto;font-size:.85em} .none{color:#888;font-style:italic;padding:2em 1em;border:1px dashed #ccc}
)";

const char* kScript = R"(function flip(figure){
  const img=figure.querySelector('img'), cap=figure.querySelector('.shown'), button=figure.querySelector('button');
  const showNew=img.dataset.showing==='golden';
  img.src=showNew?img.dataset.new:img.dataset.golden; img.dataset.showing=showNew?'new':'golden';
  cap.textContent=showNew?'new':'golden'; button.textContent=showNew?'show golden':'show new';
}
document.querySelectorAll('figure.toggle').forEach(f=>{
  f.querySelector('button').addEventListener('click',()=>flip(f));
  f.querySelector('img').addEventListener('click',()=>flip(f));
});
document.getElementById('failures-only').addEventListener('change',e=>{
  document.querySelectorAll('section.case.passed').forEach(s=>{s.hidden=e.target.checked;});
});
)";

void figures(std::ostringstream& h, const CaseResult& c) {
  if (!c.compared) return;
  const FlipStats& s = c.stats;
  const FlipThresholds& t = c.thresholds;
  auto cell = [&](double v, const char* fmt, bool over) { h << "<td" << (over ? " class=\"over\"" : "") << ">" << number(v, fmt) << "</td>"; };
  h << "<table class=\"figures\"><tr><th></th><th>mean</th><th>p95</th><th>p99</th><th>max</th><th>pixels over " << number(t.pixelFlip, "%g")
    << "</th></tr><tr><th>FLIP</th>";
  cell(s.mean, "%.6f", t.maxMean && s.mean > *t.maxMean);
  cell(s.p95, "%.4f", false);
  cell(s.p99, "%.4f", t.maxP99 && s.p99 > *t.maxP99);
  cell(s.max, "%.4f", false);
  h << "<td" << (t.maxPixels && s.pixelsOver > *t.maxPixels ? " class=\"over\"" : "") << ">" << s.pixelsOver << " ("
    << number(s.pixels ? 100.0 * double(s.pixelsOver) / double(s.pixels) : 0.0, "%.2f") << "%)</td></tr>";
  h << "<tr><th>at most</th><td>" << (t.maxMean ? number(*t.maxMean, "%g") : "") << "</td><td></td><td>"
    << (t.maxP99 ? number(*t.maxP99, "%g") : "") << "</td><td></td><td>" << (t.maxPixels ? std::to_string(*t.maxPixels) : "")
    << "</td></tr></table>\n";
}

void images(std::ostringstream& h, const CaseResult& c) {
  // The toggled picture takes each image's own size (a golden of another size shows as it is).
  auto img = [&](const std::string& src, const std::string& alt, const std::string& extra) {
    h << "<img src=\"" << xmlEscape(src) << "\" alt=\"" << alt << "\" loading=\"lazy\"" << extra << ">";
  };
  const std::string size = " width=\"" + std::to_string(c.width) + "\" height=\"" + std::to_string(c.height) + "\"";
  h << "<div class=\"images\">";
  if (!c.goldenImage.empty() && !c.newImage.empty()) {
    h << "<figure class=\"toggle\">";
    img(c.goldenImage, "golden or new", " data-golden=\"" + xmlEscape(c.goldenImage) + "\" data-new=\"" + xmlEscape(c.newImage) + "\" data-showing=\"golden\"");
    h << "<figcaption><span class=\"shown\">golden</span> <button type=\"button\">show new</button></figcaption></figure>";
  } else {
    h << "<figure><div class=\"none\">no golden image</div><figcaption>golden</figcaption></figure>";
  }
  if (!c.newImage.empty()) {
    h << "<figure class=\"new\">";
    img(c.newImage, "new", size);
    h << "<figcaption>new (" << c.width << "x" << c.height << ")</figcaption></figure>";
  }
  if (!c.flipImage.empty()) {
    h << "<figure class=\"map\">";
    img(c.flipImage, "FLIP map", size);
    h << "<figcaption>FLIP of new against golden (magma: black none, pale yellow the largest)</figcaption></figure>";
  }
  h << "</div>\n";
}

}  // namespace

std::string checkHtml(const CheckReport& r) {
  size_t passed = 0;
  for (const CaseResult& c : r.cases) passed += c.status == CaseStatus::Passed;
  const size_t failing = r.cases.size() - passed;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>motorka check: " << xmlEscape(r.suite)
    << (failing ? " (" + std::to_string(failing) + " failing)" : std::string(" (passed)")) << "</title><style>" << kStyle << "</style></head><body>\n";
  h << "<h1>motorka check: " << xmlEscape(r.suite) << "</h1>\n";
  h << "<p class=\"summary\" id=\"summary\"><b class=\"" << (failing ? "bad" : "good") << "\">" << passed << " of " << r.cases.size()
    << " cases passed</b>" << (failing ? ", " + std::to_string(failing) + " failing (shown first)" : std::string()) << " in "
    << number(r.seconds, "%.1f") << " s</p>\n";
  h << "<p class=\"meta\">" << xmlEscape(r.device) << " &middot; " << xmlEscape(r.driver) << " &middot; LP_NUM_THREADS " << xmlEscape(r.threads)
    << " &middot; " << xmlEscape(r.date) << "</p>\n<p class=\"meta\">suite " << xmlEscape(r.suiteFile) << " &middot; <code>" << xmlEscape(r.commandLine)
    << "</code></p>\n";
  h << "<p><label><input type=\"checkbox\" id=\"failures-only\"> failures only</label></p>\n";
  for (const CaseResult* c : failuresFirst(r)) {
    std::string cls = caseStatusName(c->status);
    if (c->status == CaseStatus::NoGolden) cls = "nogolden";
    h << "<section class=\"case " << cls << "\" id=\"case-" << xmlEscape(c->name) << "\" data-name=\"" << xmlEscape(c->name) << "\">\n";
    h << "<h2><span class=\"badge\">" << caseStatusName(c->status) << "</span> " << xmlEscape(c->name) << "</h2>\n";
    if (!c->message.empty()) h << "<p class=\"why\">" << xmlEscape(c->message) << "</p>\n";
    if (!c->updated.empty()) h << "<p class=\"updated\">wrote " << xmlEscape(c->updated) << "</p>\n";
    figures(h, *c);
    images(h, *c);
    h << "<p class=\"meta\">" << xmlEscape(c->drawnWith) << (c->drawnWith.empty() ? "" : " &middot; ") << number(c->seconds, "%.2f")
      << " s &middot; golden " << xmlEscape(c->golden) << "</p>\n<pre class=\"command\">" << xmlEscape(c->command) << "</pre>\n</section>\n";
  }
  h << "<script>" << kScript << "</script>\n</body></html>\n";
  return h.str();
}

}  // namespace motorka::app
