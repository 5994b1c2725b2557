#include "reports/html.hpp"

#include <cmath>
#include <cstdio>

#include "contract/escape.hpp"

namespace reports {

std::string pretty_unit(std::string_view unit) {
  std::string u(unit);
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"^2", "²"}, {"^3", "³"}, {"^-1", "⁻¹"}}) {
    std::size_t p = 0;
    while ((p = u.find(from, p)) != std::string::npos) {
      u.replace(p, from.size(), to);
      p += to.size();
    }
  }
  return contract::xml_escape(u);
}

std::string html_number(double v, int digits) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  char buf[64];
  const double a = std::abs(v);
  if (v != 0 && (a >= 1e6 || a < 1e-3)) {
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
    std::string s = buf;
    const std::size_t e = s.find('e');
    std::string mant = s.substr(0, e);
    int exp = std::atoi(s.c_str() + e + 1);
    std::string out = mant + "×10<sup>" + std::to_string(exp) + "</sup>";
    if (out[0] == '-') out.replace(0, 1, "−");
    std::size_t m = out.find("<sup>-");
    if (m != std::string::npos) out.replace(m + 5, 1, "−");
    return out;
  }
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  std::string s = buf;
  if (s[0] == '-') s.replace(0, 1, "−");
  return s;
}

std::string html_page(std::string_view title, std::string_view body) {
  static const char* css = R"css(
:root { --ink: #1e1e1e; --muted: #5a5a5a; --line: #d6d6d6; --accent: #0b5fa5; --warn-bg: #fff3cd;
        --warn-line: #e0a800; --bad-bg: #fde2e1; --bad-line: #c0392b; --good-bg: #e3f4e8; --good-line: #2e8b57; }
* { box-sizing: border-box; }
body { margin: 0; font-family: "DejaVu Sans", system-ui, -apple-system, "Segoe UI", Roboto, sans-serif;
       color: var(--ink); background: #fafafa; line-height: 1.5; font-size: 16px; }
main { max-width: 1240px; margin: 0 auto; padding: 16px 20px 60px; background: #fff; }
h1 { font-size: 1.7rem; margin: 0.4em 0 0.2em; }
h2 { font-size: 1.3rem; margin: 1.8em 0 0.5em; border-bottom: 2px solid var(--line); padding-bottom: 0.2em; }
h3 { font-size: 1.08rem; margin: 1.3em 0 0.4em; }
a { color: var(--accent); }
nav { font-size: 0.95rem; margin-bottom: 0.6em; }
nav a { margin-right: 1em; white-space: nowrap; display: inline-block; }
p.lead { font-size: 1.05rem; }
.muted, caption, figcaption { color: var(--muted); }
.note { border-left: 5px solid var(--accent); background: #eaf2fb; padding: 0.6em 1em; margin: 1em 0; }
.warn { border-left: 5px solid var(--warn-line); background: var(--warn-bg); padding: 0.6em 1em; margin: 1em 0; }
.bad { border-left: 5px solid var(--bad-line); background: var(--bad-bg); padding: 0.6em 1em; margin: 1em 0; }
.good { border-left: 5px solid var(--good-line); background: var(--good-bg); padding: 0.6em 1em; margin: 1em 0; }
td.warn, td.bad, td.good { border-left: none; margin: 0; padding: 0.35em 0.6em; }
.table-wrap { overflow-x: auto; -webkit-overflow-scrolling: touch; margin: 0.6em 0 1em; }
table { border-collapse: collapse; font-size: 0.92rem; min-width: 100%; }
th, td { border: 1px solid var(--line); padding: 0.35em 0.6em; text-align: left; vertical-align: top; }
th { background: #f1f3f5; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.num small, td small { color: var(--muted); }
tr.group th { background: #e6ebf0; text-align: left; }
figure { margin: 1em 0 1.6em; }
figure img { display: block; width: 100%; max-width: 900px; height: auto; border: 1px solid var(--line); }
.grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(520px, 1fr)); gap: 12px 20px; }
.grid figure { margin: 0.4em 0; }
.grid figure img { max-width: 100%; }
code, pre { font-family: "DejaVu Sans Mono", ui-monospace, monospace; font-size: 0.88rem; }
pre { background: #f5f5f5; padding: 0.8em; overflow-x: auto; white-space: pre-wrap; word-break: break-word; }
ul.flags li { margin: 0.2em 0; }
details { margin: 0.8em 0; }
summary { cursor: pointer; }
@media (max-width: 600px) {
  main { padding: 10px 10px 40px; }
  h1 { font-size: 1.35rem; }
  .grid { grid-template-columns: 1fr; }
  table { font-size: 0.85rem; }
}
)css";
  std::string out;
  out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  out += "<title>" + contract::xml_escape(title) + "</title>\n<style>" + css + "</style>\n</head>\n<body>\n<main>\n";
  out += body;
  out += "\n</main>\n</body>\n</html>\n";
  return out;
}

}  // namespace reports
