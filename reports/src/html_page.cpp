#include "html_page.hpp"

#include "html_assets.hpp"
#include "markup_escape.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

namespace ocpaudit::detail {

namespace {

constexpr std::string_view style = R"css(
:root { font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: #222; }
body { margin: 0 auto; max-width: 1320px; padding: 0 16px 32px; font-size: 14px; }
h1 { margin: 0; font-size: 22px; } h2 { font-size: 17px; margin-top: 28px; border-bottom: 1px solid #ddd; }
header.verdict { padding: 10px 16px; margin: 12px 0; border-radius: 4px; }
header.verdict p { margin: 4px 0 0; font-family: monospace; }
.verdict.pass { background: #dfd; } .verdict.fail, .verdict.error { background: #fdd; }
.verdict.inconclusive { background: #ffc; }
nav a { margin-right: 12px; }
table { border-collapse: collapse; margin: 6px 0; font-size: 12.5px; }
th, td { border: 1px solid #ddd; padding: 2px 6px; text-align: left; vertical-align: top; }
thead th { background: #f3f3f3; }
tr.pass td:nth-child(2) { color: #070; } tr.fail { background: #fee; } tr.inconclusive { background: #ffd; }
tr.skipped { color: #777; }
table.checks td:last-child { max-width: 520px; }
.error { color: #b00; font-weight: bold; }
.note { color: #555; font-size: 12px; }
.charts { display: grid; grid-template-columns: repeat(auto-fill, minmax(610px, 1fr)); gap: 12px 20px; }
figure { margin: 0; break-inside: avoid; } figcaption { font-size: 12px; color: #444; }
figcaption b { color: #222; font-size: 13px; }
pre { font-size: 11.5px; overflow-x: auto; }
#render-status { display: none; }
.vega-bindings { font-size: 12px; margin-top: 4px; } .vega-bind { display: inline-block; margin-right: 14px; }
.vega-bind-name { display: inline-block; min-width: 64px; }
/* NOTE: printed on any paper (headless Chromium's is Letter): every chart
   scaled to the page's width (the SVG keeps its viewBox), never split across
   pages; nothing interactive (the navigation, the 3-D view's sliders, the text
   report); each of the page's main parts (plots, checks, tables, provenance)
   starts a page. */
@media print {
  @page { margin: 12mm; }
  body { max-width: none; padding: 0; font-size: 9.5pt; } nav, details, .vega-bindings { display: none; }
  .charts { display: block; } figure { break-inside: avoid; page-break-inside: avoid; margin: 0 0 10pt; }
  figure svg { max-width: 100%; height: auto; }
  h2 { break-after: avoid; page-break-after: avoid; }
  h2#plots, h2#checks, h2#mse, h2#provenance { break-before: page; page-break-before: always; }
  table { font-size: 7.5pt; } tr { break-inside: avoid; } table.checks td:last-child { max-width: none; }
  header.verdict, tr.fail, tr.inconclusive { -webkit-print-color-adjust: exact; print-color-adjust: exact; }
}
)css";

// NOTE: runs first, in <head>, so that an error while a library loads is recorded
// too; one recorded after the driver wrote the status (a later script, an
// interaction) writes it again (status.write, which the driver sets and
// JSON.stringify leaves out).
constexpr std::string_view monitor = R"js(
(function () {
  var status = window.ocpaudit_status = { charts: [], errors: [], warnings: [], resources: [], done: false };
  function note(list, what) { list.push(String(what)); if (status.write) status.write(); }
  window.addEventListener('error', function (e) {
    note(status.errors, e.message || (e.target && (e.target.src || e.target.href)) || 'error');
  }, true);
  window.addEventListener('unhandledrejection', function (e) { note(status.errors, 'unhandled: ' + e.reason); });
  document.addEventListener('securitypolicyviolation', function (e) {
    note(status.errors, 'blocked ' + e.blockedURI + ' (' + e.violatedDirective + ')');
  });
  var consoleError = console.error, consoleWarn = console.warn;
  console.error = function () { note(status.errors, Array.prototype.map.call(arguments, String).join(' ')); consoleError.apply(console, arguments); };
  console.warn = function () { note(status.warnings, Array.prototype.map.call(arguments, String).join(' ')); consoleWarn.apply(console, arguments); };
})();
)js";

// NOTE: counts, per chart, the items of every mark the chart's data draw
// (role "mark": not axes, legends or titles); a line mark has one item per point.
// `ast: true` with vega-interpreter's evaluator: Vega reads its expressions as
// syntax trees, never as code through the Function constructor (html_page.hpp).
constexpr std::string_view driver = R"js(
(function () {
  var status = window.ocpaudit_status;
  var out = document.getElementById('render-status');
  function write() { out.textContent = JSON.stringify(status); }
  status.write = write;
  function count(mark) {
    if (!mark) return 0;
    if (mark.marktype && mark.marktype !== 'group') return mark.role === 'mark' ? mark.items.length : 0;
    var n = 0;
    (mark.items || []).forEach(function (item) { (item.items || []).forEach(function (m) { n += count(m); }); });
    return n;
  }
  var charts = JSON.parse(document.getElementById('ocpaudit-charts').textContent);
  var started = performance.now();
  Promise.all(charts.map(function (c) {
    if (typeof vegaEmbed !== 'function') { status.errors.push(c.id + ': vegaEmbed is not loaded'); return null; }
    if (typeof vega === 'undefined' || !vega.expressionInterpreter) { status.errors.push(c.id + ': vega-interpreter is not loaded'); return null; }
    return vegaEmbed('#' + c.id, c.spec, { actions: false, renderer: 'svg', mode: c.mode, ast: true,
                                           expr: vega.expressionInterpreter }).then(function (r) {
      status.charts.push({ id: c.id, expected: c.expected, rendered: count(r.view.scenegraph().root) });
    }).catch(function (e) { status.errors.push(c.id + ': ' + e); });
  })).then(function () {
    status.render_ms = performance.now() - started;
    status.resources = performance.getEntriesByType('resource').map(function (e) { return e.name; });
    status.done = true; write();
  });
  write();
})();
)js";

/// @p code for a <script> element: "</script" (any case) and "<!--" would end or
/// change the element early; both are escaped as JavaScript reads them the same
/// inside a string (the minified libraries hold neither today).
std::string script_safe(std::string_view code)
{
    std::string out(code);
    for (std::size_t at = 0; (at = out.find('<', at)) != std::string::npos; ++at) {
        std::string ahead = out.substr(at, 8);
        std::transform(ahead.begin(), ahead.end(), ahead.begin(), [](unsigned char c) { return std::tolower(c); });
        if (ahead == "</script") out.replace(at, 2, "<\\/");
        else if (ahead.rfind("<!--", 0) == 0) out.replace(at, 4, "<\\!--");
    }
    return out;
}

} // namespace

double chart_rounded(double v) { return std::isfinite(v) ? std::stod(fmt::format("{:.8g}", v)) : v; }

std::string html_page_begin(std::string_view title)
{
    return fmt::format("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
                       "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src "
                       "'unsafe-inline'; style-src 'unsafe-inline'; img-src data:; font-src data:\">\n"
                       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                       "<title>{}</title>\n<style>{}</style>\n<script>{}</script></head><body>\n",
                       xml_escaped(title), style, monitor);
}

std::string html_chart_grid(const std::vector<html_chart>& charts)
{
    std::string out = "<div class=\"charts\">\n";
    for (const auto& c : charts)
        fmt::format_to(std::back_inserter(out), "<figure id=\"figure-{2}\"><figcaption><b>{0}</b><br>{1}</figcaption><div id=\"{2}\"></div></figure>\n",
                       xml_escaped(c.title), xml_escaped(c.note), c.id);
    return out + "</div>\n";
}

std::string html_page_end(const std::vector<html_chart>& charts)
{
    std::string out = "<pre id=\"render-status\"></pre>\n";
    auto to = std::back_inserter(out);
    nlohmann::json list = nlohmann::json::array();
    for (const auto& c : charts) list.push_back({{"id", c.id}, {"mode", c.mode()}, {"expected", c.expected}, {"spec", c.spec()}});
    // NOTE: '<' occurs in JSON only inside strings, where \u003c is the same character.
    std::string data = list.dump();
    for (std::size_t at = data.find('<'); at != std::string::npos; at = data.find('<', at)) data.replace(at, 1, "\\u003c");
    fmt::format_to(to, "<script type=\"application/json\" id=\"ocpaudit-charts\">{}</script>\n", data);
    if (!charts.empty())
        for (const auto& s : html_scripts())
            fmt::format_to(to, "<script>/* {} {} */\n{}</script>\n", s.name, s.version, script_safe(s.code));
    fmt::format_to(to, "<script>{}</script>\n</body></html>\n", driver);
    return out;
}

} // namespace ocpaudit::detail
