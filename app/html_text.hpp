#pragma once
// Text in the pages and XML files motorka writes (bench's and check's index.html, junit.xml).
#include <string>

namespace motorka::app {

// Text and attribute values for HTML and XML: < > & " ' as entities, and the control characters
// XML 1.0 forbids (all below 0x20 but tab, newline and return) as '?'.
std::string xmlEscape(const std::string& s);

// A number through a printf format ("%.4f", "%g"), for the pages' figures.
std::string number(double v, const char* format);

}  // namespace motorka::app
