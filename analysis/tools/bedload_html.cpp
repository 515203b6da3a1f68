// bedload-html: a Markdown report as one self-contained HTML page (images inlined).
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/atomic_file.hpp"
#include "lib/markdown_html.hpp"

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::cerr << "usage: bedload-html REPORT.md REPORT.html [TITLE]\n"
                 "Images (![..](path)) are read relative to REPORT.md's folder and inlined.\n";
    return 2;
  }
  const std::string md = argv[1], html = argv[2];
  std::ifstream in(md);
  if (!in) {
    std::cerr << "bedload-html: error: " << md << ": cannot open\n";
    return 2;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string dir =
      md.find('/') == std::string::npos ? "." : md.substr(0, md.find_last_of('/'));
  try {
    bedload::write_file_atomic(
        html, analysis::markdown_to_html(ss.str(), dir, argc == 4 ? argv[3] : "Report"));
  } catch (const std::exception& e) {
    std::cerr << "bedload-html: error: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "bedload-html: " << md << " -> " << html << "\n";
  return 0;
}
