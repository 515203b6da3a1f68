// Markdown -> self-contained HTML (see markdown_html.hpp).
#include "lib/markdown_html.hpp"

#include <fstream>
#include <sstream>
#include <vector>

#include "core/atomic_file.hpp"

namespace analysis {

namespace {

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&')
      o += "&amp;";
    else if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

// inline markup of one line: `code`, **bold**, [text](url)
std::string inline_html(const std::string& s) {
  std::string o;
  for (size_t i = 0; i < s.size();) {
    if (s[i] == '`') {
      const size_t j = s.find('`', i + 1);
      if (j != std::string::npos) {
        o += "<code>" + escape(s.substr(i + 1, j - i - 1)) + "</code>";
        i = j + 1;
        continue;
      }
    }
    if (s.compare(i, 2, "**") == 0) {
      const size_t j = s.find("**", i + 2);
      if (j != std::string::npos) {
        o += "<strong>" + inline_html(s.substr(i + 2, j - i - 2)) + "</strong>";
        i = j + 2;
        continue;
      }
    }
    if (s[i] == '[') {
      const size_t close = s.find("](", i);
      const size_t end = close == std::string::npos ? close : s.find(')', close);
      if (close != std::string::npos && end != std::string::npos && s.find('\n', i) > end) {
        o += "<a href=\"" + escape(s.substr(close + 2, end - close - 2)) + "\">" +
             inline_html(s.substr(i + 1, close - i - 1)) + "</a>";
        i = end + 1;
        continue;
      }
    }
    o += escape(std::string(1, s[i]));
    ++i;
  }
  return o;
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> c;
  std::string t = line;
  if (!t.empty() && t.front() == '|') t.erase(0, 1);
  if (!t.empty() && t.back() == '|') t.pop_back();
  std::stringstream ss(t);
  for (std::string x; std::getline(ss, x, '|');) {
    const size_t a = x.find_first_not_of(' '), b = x.find_last_not_of(' ');
    c.push_back(a == std::string::npos ? "" : x.substr(a, b - a + 1));
  }
  return c;
}

}  // namespace

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string o;
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    o += t[v >> 18], o += t[(v >> 12) & 63], o += t[(v >> 6) & 63], o += t[v & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned v = static_cast<unsigned char>(in[i]) << 16;
    o += t[v >> 18], o += t[(v >> 12) & 63], o += "==";
  } else if (i + 2 == in.size()) {
    const unsigned v =
        (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8);
    o += t[v >> 18], o += t[(v >> 12) & 63], o += t[(v >> 6) & 63], o += '=';
  }
  return o;
}

std::string markdown_to_html(const std::string& md, const std::string& base_dir,
                             const std::string& title) {
  std::vector<std::string> lines;
  {
    std::stringstream ss(md);
    for (std::string l; std::getline(ss, l);) lines.push_back(l);
  }
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
    << escape(title)
    << "</title>\n<style>\n"
       "body{font-family:'DejaVu Sans',sans-serif;max-width:1200px;margin:2em auto;padding:0 "
       "1em;line-height:1.45;color:#222}\n"
       "table{border-collapse:collapse;margin:1em 0;font-size:90%}th,td{border:1px solid "
       "#ccc;padding:3px 7px;text-align:left}\n"
       "th{background:#f2f2f2}tr:nth-child(even){background:#fafafa}code{background:#f4f4f4;"
       "padding:0 3px}\n"
       "img{max-width:100%;border:1px solid #ddd}figure{margin:1em "
       "0}.missing{color:#b00;font-weight:bold}\n"
       "</style>\n</head>\n<body>\n";
  size_t i = 0;
  while (i < lines.size()) {
    const std::string& l = lines[i];
    if (l.empty()) {
      ++i;
      continue;
    }
    if (l == "<details>" || l == "</details>") {  // a folded part (the report's provenance)
      o << l << "\n";
      ++i;
    } else if (l.rfind("<summary>", 0) == 0 && l.size() > 19 &&
               l.compare(l.size() - 10, 10, "</summary>") == 0) {
      o << "<summary>" << inline_html(l.substr(9, l.size() - 19)) << "</summary>\n";
      ++i;
    } else if (l[0] == '#') {
      size_t h = 0;
      while (h < l.size() && l[h] == '#') ++h;
      h = std::min<size_t>(h, 6);
      o << "<h" << h << ">" << inline_html(l.substr(l.find_first_not_of("# "))) << "</h" << h
        << ">\n";
      ++i;
    } else if (l.rfind("![", 0) == 0 && l.find("](") != std::string::npos) {
      const size_t a = l.find("](");
      const std::string alt = l.substr(2, a - 2), path = l.substr(a + 2, l.find(')', a) - a - 2);
      const std::string bytes = bedload::read_whole_file(base_dir + "/" + path);
      if (bytes.empty())
        o << "<p class=\"missing\">figure " << escape(path) << " did not come out</p>\n";
      else
        o << "<figure><img alt=\"" << escape(alt) << "\" src=\"data:image/png;base64,"
          << base64(bytes) << "\"></figure>\n";
      ++i;
    } else if (l[0] == '|') {
      o << "<table>\n";
      bool head = i + 1 < lines.size() && lines[i + 1].rfind("|---", 0) == 0;
      for (const auto& c : cells(l))
        o << (head ? "<th>" : "<td>") << inline_html(c) << (head ? "</th>" : "</td>");
      o << "\n";
      i += head ? 2 : 1;
      for (; i < lines.size() && !lines[i].empty() && lines[i][0] == '|'; ++i) {
        o << "<tr>";
        for (const auto& c : cells(lines[i])) o << "<td>" << inline_html(c) << "</td>";
        o << "</tr>\n";
      }
      o << "</table>\n";
    } else if (l.rfind("- ", 0) == 0) {
      o << "<ul>\n";
      for (; i < lines.size() && lines[i].rfind("- ", 0) == 0; ++i)
        o << "<li>" << inline_html(lines[i].substr(2)) << "</li>\n";
      o << "</ul>\n";
    } else {
      std::string para = lines[i++];  // at least this line (one starting with '<' included)
      for (; i < lines.size() && !lines[i].empty() && lines[i][0] != '#' && lines[i][0] != '|' &&
             lines[i][0] != '<' && lines[i].rfind("- ", 0) != 0 && lines[i].rfind("![", 0) != 0;
           ++i)
        para += (para.empty() ? "" : " ") + lines[i];
      o << "<p>" << inline_html(para) << "</p>\n";
    }
  }
  o << "</body>\n</html>\n";
  return o.str();
}

}  // namespace analysis
