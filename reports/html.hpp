#pragma once
// HTML building blocks (escaping is contract::xml_escape, for every string that comes from an input
// file): number and unit formatting, the page skeleton with its inline (responsive) CSS. No JavaScript, no network.
#include <string>
#include <string_view>

namespace reports {

// "dyn/cm^2" -> "dyn/cm²", "cm^2/s" -> "cm²/s" (then escaped).
std::string pretty_unit(std::string_view unit);
// A table number: 4 significant digits, "−" minus, "n/a" for NaN (plain text, HTML-safe).
std::string html_number(double v, int digits = 4);

// The whole document around `body`; `title` is escaped here.
std::string html_page(std::string_view title, std::string_view body);

}  // namespace reports
