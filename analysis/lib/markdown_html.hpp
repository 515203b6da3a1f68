// The report as one self-contained HTML page: the small Markdown the tools
// write (headings, paragraphs, lists, pipe tables, code spans, bold, links,
// images) turned into HTML, each image inlined as a data: URI, so that the
// page opens anywhere with no network and no folder beside it.
#pragma once

#include <string>

namespace analysis {

// Images are read relative to base_dir; a missing image becomes a visible note.
std::string markdown_to_html(const std::string& markdown, const std::string& base_dir,
                             const std::string& title);

std::string base64(const std::string& bytes);

}  // namespace analysis
