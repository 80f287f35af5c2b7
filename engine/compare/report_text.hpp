// Escaping for the report's HTML, XML and JSON, and the counts its parts show.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace crystals::compare {

struct ReportRow;

std::string jsonString(std::string_view text);  // with its quotes
std::string xmlText(std::string_view text);     // also for HTML text and attribute values
std::string urlPath(std::string_view path);     // each byte but [A-Za-z0-9._/-] as %XX

struct Counts {
    size_t match = 0, differs = 0, missing = 0;
};
Counts countOf(const std::vector<ReportRow>& rows);

}  // namespace crystals::compare
