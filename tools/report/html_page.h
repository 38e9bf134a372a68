#pragma once
// The report's Markdown as one self-contained HTML page: headings, paragraphs, bullet lists,
// tables, fenced code, **bold**, `code`, and images embedded as base64 data (read from
// `base`, the Markdown file's folder), so that the page travels alone. Only the subset the
// report writes is understood; anything else passes as text, escaped.
#include <filesystem>
#include <string>

namespace report {

std::string html_page(const std::string& markdown, const std::filesystem::path& base,
                      const std::string& title);

}  // namespace report
