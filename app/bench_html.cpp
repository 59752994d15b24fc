#include "bench_html.hpp"

#include "html_text.hpp"
#include "image/output_file.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace motorka::app {
namespace {

std::string nName(const Config& c) {
  if (c.maxFlip > 0) return "FLIP<=" + number(c.maxFlip, "%g");
  return c.targetError > 0 ? "E=" + number(c.targetError, "%g") : c.n > 0 ? std::to_string(c.n) : "file's";
}

std::string shadowsName(const Config& c) {
  std::string s = shadowName(c.shadows) + std::string(" (lamp ") + lampName(c.lamp) + ")";
  if (c.shadowDensity > 0) s += ", density " + densityName(c.shadowDensity);
  return s;
}

// What the page's script knows of each row: its tooltip's facts and its images (empty: none).
nlohmann::json rowsJson(const std::filesystem::path& dir, const std::vector<Row>& rows) {
  nlohmann::json list = nlohmann::json::array();
  auto image = [&](const std::string& name) { return std::filesystem::is_regular_file(dir / name) ? name : std::string(); };
  for (const Row& r : rows) {
    const Config& c = r.config;
    list.push_back({{"scene", sceneLabel(c.scene)}, {"shading", modeName(c.mode)}, {"n", nName(c)}, {"size", sizeName(c.size)},
                    {"shadows", shadowsName(c)}, {"triangles", r.triangles}, {"gpu", r.gpu.median}, {"gpu95", r.gpu.p95},
                    {"wall", r.wall.median}, {"flip", r.error.flip}, {"frame", image(frameName(c))},
                    {"reference", image(referenceName(c))}, {"errorMap", image(errorMapName(c))}});
    if (c.maxFlip > 0) {  // what the plan chose, per object, and how it compares
      nlohmann::json& b = list.back();
      b["shading"] = "budget";
      b["budget"] = {{"maxFlip", c.maxFlip}, {"predicted", r.predictedFlip}, {"choices", r.choice},
                     {"uniform", r.uniformMs > 0 ? r.uniformRow + ", " + number(r.uniformMs, "%.3f") + " ms: " +
                                                       number(r.gpu.median / r.uniformMs, "%.2f") + "x"
                                                 : "no uniform row within the budget"}};
    }
  }
  return list;
}

void writePlots(std::ostringstream& html, const std::filesystem::path& dir, const std::vector<ScenePlot>& plots) {
  for (const ScenePlot& p : plots) {
    const std::string svgName = p.file.substr(0, p.file.size() - 4) + ".svg";
    writeTextOutput((dir / svgName).string(), bench::plotSvg(p.series, p.spec));
    const bench::PlotLayout layout = bench::layoutPlot(p.series, p.spec);
    html << "<figure class=\"plot\" data-scene=\"" << xmlEscape(p.scene) << "\">\n<div class=\"canvas\" style=\"width:" << p.spec.width
         << "px;height:" << p.spec.height << "px\"><img src=\"" << xmlEscape(svgName) << "\" alt=\"" << xmlEscape(p.spec.title) << "\" width=\""
         << p.spec.width << "\" height=\"" << p.spec.height << "\">\n<svg class=\"points\" width=\"" << p.spec.width << "\" height=\""
         << p.spec.height << "\" viewBox=\"0 0 " << p.spec.width << ' ' << p.spec.height << "\">\n";
    for (const bench::PlotLayout::Point& pt : layout.points) {
      html << "<circle class=\"point\" data-row=\"" << p.rowOf[pt.series][pt.index] << "\" cx=\"" << number(pt.x, "%.1f") << "\" cy=\""
           << number(pt.y, "%.1f") << "\" r=\"8\"/>\n";
    }
    html << "</svg></div></figure>\n";
  }
}

void writeTable(std::ostringstream& html, const std::vector<Row>& rows) {
  html << "<h2 id=\"results-title\">Results</h2>\n<p class=\"filters\">scene <select id=\"filter-scene\"><option value=\"\">all</option>";
  std::vector<std::string> scenes;
  for (const Row& r : rows) {
    if (std::find(scenes.begin(), scenes.end(), sceneLabel(r.config.scene)) == scenes.end()) scenes.push_back(sceneLabel(r.config.scene));
  }
  for (const std::string& s : scenes) html << "<option>" << xmlEscape(s) << "</option>";
  html << "</select> shading <select id=\"filter-mode\"><option value=\"\">all</option><option>gouraud</option><option>phong</option>"
          "<option>npr</option><option>budget</option></select> (click a column's name to sort by it)</p>\n<table id=\"results\"><thead><tr>";
  const char* columns[] = {"scene", "shading", "N", "size", "shadows", "triangles", "GPU ms median", "GPU ms p95", "CPU ms", "wall ms",
                           "FLIP", "PSNR dB", "off > 5/255"};
  for (const char* c : columns) html << "<th>" << c << "</th>";
  html << "</tr></thead>\n<tbody>\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const Config& c = r.config;
    auto cell = [&](const std::string& text, double value) {
      html << "<td data-value=\"" << (std::isfinite(value) ? number(value, "%.9g") : "1e300") << "\">" << xmlEscape(text) << "</td>";
    };
    html << "<tr data-row=\"" << i << "\" data-scene=\"" << xmlEscape(sceneLabel(c.scene)) << "\" data-mode=\"" << rowShading(c) << "\">";
    html << "<td>" << xmlEscape(sceneLabel(c.scene)) << "</td><td>" << rowShading(c) << "</td>";
    cell(nName(c), c.maxFlip > 0 ? -1 - c.maxFlip : c.targetError > 0 ? -c.targetError : double(c.n));
    cell(sizeName(c.size), double(c.size.width) * double(c.size.height));
    html << "<td>" << xmlEscape(shadowsName(c)) << "</td>";
    cell(std::to_string(r.triangles), double(r.triangles));
    cell(number(r.gpu.median, "%.3f"), r.gpu.median);
    cell(number(r.gpu.p95, "%.3f"), r.gpu.p95);
    cell(number(r.cpu.median, "%.3f"), r.cpu.median);
    cell(number(r.wall.median, "%.3f"), r.wall.median);
    cell(number(r.error.flip, "%.5f"), r.error.flip);
    cell(std::isfinite(r.error.psnr) ? number(r.error.psnr, "%.1f") : "identical", r.error.psnr);
    cell(number(100 * r.error.offFraction, "%.2f%%"), r.error.offFraction);
    html << "</tr>\n";
  }
  html << "</tbody></table>\n";
}

// Markdown bullets ("- text") as a list; the rest as paragraphs.
void writeCosts(std::ostringstream& html, const std::string& markdown) {
  std::istringstream in(markdown);
  std::string line;
  bool list = false;
  while (std::getline(in, line)) {
    if (line.empty() || line.rfind("## ", 0) == 0) continue;
    const bool bullet = line.rfind("- ", 0) == 0;
    if (bullet && !list) html << "<ul>\n";
    if (!bullet && list) html << "</ul>\n";
    list = bullet;
    html << (bullet ? "<li>" : "<p>") << xmlEscape(bullet ? line.substr(2) : line) << (bullet ? "</li>\n" : "</p>\n");
  }
  if (list) html << "</ul>\n";
}

const char* const kStyle = R"(body{font-family:"DejaVu Sans",sans-serif;margin:1.5em;color:#222}
.canvas{position:relative}.canvas img,.canvas svg.points{position:absolute;left:0;top:0}
circle.point{fill:transparent;stroke:none;cursor:pointer}circle.point:hover,circle.point.chosen{stroke:#000;stroke-width:2}
#tooltip{position:fixed;background:#fffbe6;border:1px solid #999;padding:4px 8px;font-size:13px;pointer-events:none;
white-space:pre;z-index:2}.trade{display:flex;gap:16px;align-items:flex-start}figure.plot{margin:0 0 12px 0}
#images{position:sticky;top:8px;width:270px;font-size:13px}#images h3{font-size:14px;font-weight:normal;white-space:pre-line}
#images figure{margin:0 0 8px 0}#images img{max-width:260px;height:auto;border:1px solid #ccc}
table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}
th{cursor:pointer;background:#f0f0f0}td:nth-child(-n+2),td:nth-child(5){text-align:left}tr.hidden{display:none}
code{background:#f4f4f4;padding:1px 4px})";

const char* const kScript = R"(const tip = document.getElementById('tooltip');
function describe(r) {
  let text = r.scene + ', ' + r.shading + ', N = ' + r.n + ', ' + r.size + '\nshadows ' + r.shadows + '\n' + r.triangles +
    ' triangles\nGPU ' + r.gpu.toFixed(3) + ' ms median, ' + r.gpu95.toFixed(3) + ' ms p95\nmean FLIP ' + r.flip.toFixed(5);
  if (r.budget) text += ' (predicted ' + r.budget.predicted.toFixed(5) + ', budget ' + r.budget.maxFlip + ')\nagainst uniform: ' +
    r.budget.uniform;
  return text;
}
function choices(r) {  // a budget row's objects: mode/N:measured share
  return r.budget ? '\n' + r.budget.choices.split('; ').join('\n') : '';
}
function show(i) {
  const r = rows[i], box = document.getElementById('images');
  document.querySelectorAll('circle.point').forEach(c => c.classList.toggle('chosen', +c.dataset.row === i));
  document.getElementById('images-title').textContent = describe(r) + choices(r);
  const missing = document.getElementById('images-missing');
  missing.hidden = !!r.frame;
  for (const [id, name] of [['img-frame', r.frame], ['img-reference', r.reference], ['img-error', r.errorMap]]) {
    const img = document.getElementById(id);
    img.parentElement.hidden = !name;
    if (name) img.src = name;
  }
  box.hidden = false;
}
document.querySelectorAll('circle.point').forEach(c => {
  c.addEventListener('mouseenter', e => {
    tip.textContent = describe(rows[+c.dataset.row]);
    tip.style.left = (e.clientX + 14) + 'px';
    tip.style.top = (e.clientY + 14) + 'px';
    tip.hidden = false;
  });
  c.addEventListener('mouseleave', () => { tip.hidden = true; });
  c.addEventListener('click', () => show(+c.dataset.row));
});
const table = document.getElementById('results'), body = table.tBodies[0];
table.querySelectorAll('th').forEach((th, column) => {
  th.addEventListener('click', () => {
    const ascending = th.dataset.order !== 'ascending';
    table.querySelectorAll('th').forEach(h => delete h.dataset.order);
    th.dataset.order = ascending ? 'ascending' : 'descending';
    const key = tr => { const td = tr.cells[column]; return td.dataset.value !== undefined ? +td.dataset.value : td.textContent; };
    const sorted = [...body.rows].sort((a, b) => {
      const x = key(a), y = key(b);
      const order = typeof x === 'number' ? x - y : String(x).localeCompare(String(y));
      return ascending ? order : -order;
    });
    sorted.forEach(tr => body.appendChild(tr));
  });
});
function filter() {
  const scene = document.getElementById('filter-scene').value, mode = document.getElementById('filter-mode').value;
  for (const tr of body.rows) tr.classList.toggle('hidden', (scene && tr.dataset.scene !== scene) || (mode && tr.dataset.mode !== mode));
}
document.getElementById('filter-scene').addEventListener('change', filter);
document.getElementById('filter-mode').addEventListener('change', filter);
)";

}  // namespace

void writeHtmlReport(const std::filesystem::path& dir, const std::vector<Row>& rows, const std::vector<ScenePlot>& plots,
                     const HtmlReport& report) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>motorka bench</title>\n<style>" << kStyle
       << "</style></head><body>\n<h1>motorka bench</h1>\n<p>Device: " << xmlEscape(report.device) << " (" << xmlEscape(report.driver)
       << "), LP_NUM_THREADS=" << xmlEscape(report.threads) << ".<br>Command: <code id=\"command\">" << xmlEscape(report.command)
       << "</code></p>\n<h2>The trade</h2>\n<p>Every configuration is a point: hover for what it is, click for its frame, the "
          "exact frame and the error map between them.</p>\n";
  html << "<div class=\"trade\"><div class=\"plots\">\n";
  writePlots(html, dir, plots);
  writeTable(html, rows);  // in the same column, so that the images stay in view beside it too
  html << "</div>\n<aside id=\"images\" hidden><h3 id=\"images-title\"></h3>"
          "<p id=\"images-missing\" hidden>This run wrote no frames (bench --no-images).</p><div class=\"trio\">"
          "<figure><img id=\"img-frame\" alt=\"frame\"><figcaption>motorka's frame</figcaption></figure>"
          "<figure><img id=\"img-reference\" alt=\"reference\"><figcaption>the exact frame (reference)</figcaption></figure>"
          "<figure><img id=\"img-error\" alt=\"error map\"><figcaption>FLIP between them (magma: black none, pale yellow "
          "most)</figcaption></figure></div></aside></div>\n<div id=\"tooltip\" role=\"tooltip\" hidden></div>\n";
  html << "<h2>Engine costs</h2>\n";
  writeCosts(html, report.engineCosts);
  std::string data = rowsJson(dir, rows).dump();
  for (size_t at = 0; (at = data.find("</", at)) != std::string::npos; at += 3) data.replace(at, 2, "<\\/");
  html << "<script>\nconst rows = " << data << ";\n" << kScript << "</script>\n</body></html>\n";
  writeTextOutput((dir / "index.html").string(), html.str());
}

}  // namespace motorka::app
