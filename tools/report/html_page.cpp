#include "html_page.h"

#include <fstream>
#include <sstream>
#include <vector>

namespace report {
namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                       static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += digits[(v >> s) & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (rest == 2) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += digits[(v >> 18) & 63], out += digits[(v >> 12) & 63];
    out += rest == 2 ? digits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// **bold** and `code` within a line (escaped first).
std::string inline_markup(const std::string& text) {
  std::string in = escaped(text), out;
  bool bold = false, code = false;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (!code && in.compare(i, 2, "**") == 0) {
      out += bold ? "</b>" : "<b>", bold = !bold, ++i;
    } else if (in[i] == '`') {
      out += code ? "</code>" : "<code>", code = !code;
    } else {
      out += in[i];
    }
  }
  return out;
}

std::string image(const std::string& line, const std::filesystem::path& base) {
  const auto close = line.find("](");
  const std::string alt = line.substr(2, close - 2);
  const std::string file = line.substr(close + 2, line.size() - close - 3);
  std::ifstream in(base / file, std::ios::binary);
  if (!in) return "<p><i>(" + escaped(alt) + ": " + escaped(file) + " missing)</i></p>\n";
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return "<p><img alt=\"" + escaped(alt) + "\" src=\"data:image/png;base64," + base64(bytes.str()) +
         "\"></p>\n";
}

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 1; i < row.size(); ++i) {
    if (row[i] == '|')
      out.push_back(cell), cell.clear();
    else
      cell += row[i];
  }
  return out;
}

}  // namespace

std::string html_page(const std::string& markdown, const std::filesystem::path& base,
                      const std::string& title) {
  std::string html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + escaped(title) +
      "</title>\n<style>body{font-family:sans-serif;max-width:70em;margin:2em auto;padding:0 1em}"
      "table{border-collapse:collapse}td,th{border:1px solid #999;padding:.2em .5em}"
      "img{max-width:100%}pre{background:#f4f4f4;padding:.5em}</style></head><body>\n";
  std::istringstream in(markdown);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.starts_with("## ")) {
      html += "<h2>" + inline_markup(l.substr(3)) + "</h2>\n";
    } else if (l.starts_with("# ")) {
      html += "<h1>" + inline_markup(l.substr(2)) + "</h1>\n";
    } else if (l.starts_with("![")) {
      html += image(l, base);
    } else if (l.starts_with("```")) {
      html += "<pre>";
      for (++i; i < lines.size() && !lines[i].starts_with("```"); ++i)
        html += escaped(lines[i]) + "\n";
      html += "</pre>\n";
    } else if (l.starts_with("- ")) {
      html += "<ul>\n";
      for (; i < lines.size() && lines[i].starts_with("- "); ++i)
        html += "<li>" + inline_markup(lines[i].substr(2)) + "</li>\n";
      --i;
      html += "</ul>\n";
    } else if (l.starts_with("|")) {
      html += "<table>\n";
      bool header = true;
      for (; i < lines.size() && lines[i].starts_with("|"); ++i) {
        if (lines[i].starts_with("|---")) continue;
        html += "<tr>";
        for (const std::string& c : cells(lines[i]))
          html += (header ? "<th>" : "<td>") + inline_markup(c) + (header ? "</th>" : "</td>");
        html += "</tr>\n";
        header = false;
      }
      --i;
      html += "</table>\n";
    } else if (!l.empty()) {
      html += "<p>" + inline_markup(l) + "</p>\n";
    }
  }
  return html + "</body></html>\n";
}

}  // namespace report
