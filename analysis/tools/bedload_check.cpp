// bedload-check: fitted values against reference bands -> Markdown report.
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "core/atomic_file.hpp"
#include "lib/check.hpp"
#include "lib/first_screen.hpp"
#include "lib/score.hpp"
#include "lib/summaries.hpp"
#include "tools/tool_args.hpp"

using nlohmann::json;
using namespace analysis::tools;

int main(int argc, char** argv) {
  std::vector<std::string> a(argv + 1, argv + argc);
  if (a.empty() || a[0] == "--help") {
    std::cout
        << "usage: bedload-check --bands BANDS.json --report REPORT.md [--title T] [--strict]\n"
           "                     [--figures CAPTIONS.txt] [--runs DIR ...] [--append MD ...] "
           "[--verdict MD] "
           "[--lead TEXT] "
           "[--first-screen SPEC.json --findings FINDINGS.json --findings-runs DIR[,DIR] "
           "[--first-screen-md F.md]] "
           "STUDY=FITS.json ...\n"
           "--first-screen: the paper's headline findings on top, each a few items of the bands "
           "and\n"
           "of the findings (scored on the summaries in --findings-runs), and the word each "
           "takes:\n"
           "'reproduces' only when every item is in band (lib/first_screen.hpp); --verdict's text\n"
           "follows it; --first-screen-md writes the table alone too (README.md's block).\n"
           "--lead: one line on top, under the title (what the report is drawn from).\n"
           "--verdict: a Markdown file (its headings one level down) right after the title, before "
           "the\n"
           "table; the preamble (provenance) then follows the table, folded.\n"
           "--append: a Markdown file added at the end, its headings one level down (the report "
           "is\n"
           "written once, under a temporary name first).\n"
           "--figures: a section per figure (lines 'figNN caption'; images figures/figNN.png "
           "beside\n"
           "the report) with what matches and what does not; --runs: the compute cost of the runs "
           "in\n"
           "DIR (summaries). bedload-html turns the report into one self-contained page.\n"
           "Compares fitted values with the bands; writes the report. A value whose standard\n"
           "error is wider than its band is 'undetermined', counted apart; a fit outside its\n"
           "law's physical domain (a threshold <= 0 or above the first moving Theta, an exponent\n"
           "outside [0.5, 5], an error larger than its value) is 'invalid', never a pass.\n"
           "Exit 0, or 1 with --strict when an item fails, is missing or is invalid (unless the\n"
           "item says known_invalid: its baseline fit was invalid too); 2 on bad input.\n";
    return a.empty() ? 2 : 0;
  }
  try {
    std::string bands_path, report, title = "Reproduction report", preamble;
    bool strict = false;
    std::map<std::string, json> fits;
    std::string figures_path;
    std::vector<std::string> run_dirs, appendices;
    std::string verdict_path, lead, screen_path, findings_path, findings_runs, screen_md;
    for (size_t i = 0; i < a.size(); ++i) {
      if (a[i] == "--bands")
        bands_path = value_arg(a, i);
      else if (a[i] == "--report")
        report = value_arg(a, i);
      else if (a[i] == "--title")
        title = value_arg(a, i);
      else if (a[i] == "--preamble")
        preamble = value_arg(a, i);
      else if (a[i] == "--strict")
        strict = true;
      else if (a[i] == "--figures")
        figures_path = value_arg(a, i);
      else if (a[i] == "--runs")
        run_dirs.push_back(value_arg(a, i));
      else if (a[i] == "--append")
        appendices.push_back(value_arg(a, i));
      else if (a[i] == "--verdict")
        verdict_path = value_arg(a, i);
      else if (a[i] == "--lead")
        lead = value_arg(a, i);
      else if (a[i] == "--first-screen")
        screen_path = value_arg(a, i);
      else if (a[i] == "--findings")
        findings_path = value_arg(a, i);
      else if (a[i] == "--findings-runs")
        findings_runs = value_arg(a, i);
      else if (a[i] == "--first-screen-md")
        screen_md = value_arg(a, i);
      else {
        const auto [study, path] = assignment_arg(a[i], "STUDY=FITS.json");
        if (!std::ifstream(path)) {
          std::cerr << "bedload-check: " << path << " not found: its items count as missing\n";
          continue;
        }
        fits[study] = read_json_file(path);
      }
    }
    if (bands_path.empty() || report.empty())
      throw std::invalid_argument("--bands and --report are required");
    std::ifstream bin(bands_path);
    if (!bin) throw std::invalid_argument(bands_path + ": cannot open");
    const json bands = json::parse(bin, nullptr, true, true);
    const auto rows = analysis::check_bands(bands, fits);
    // which readings of the model and which engines made the runs behind the fits
    std::string used;
    for (const auto& [study, f] : fits) {
      for (const char* what : {"readings", "engines"}) {
        if (!f.contains(what)) continue;
        used += std::string("\n\n") + (what[0] == 'r' ? "Model reading" : "Engine") + " of the `" +
                study + "` runs:";
        for (auto it = f.at(what).begin(); it != f.at(what).end(); ++it)
          used += "\n- " + it.key() + " (" + std::to_string(it.value().get<int>()) + " runs)";
      }
    }
    preamble += used;
    // a Markdown file's text with its headings one level down (under the report's title)
    auto demoted = [](const std::string& path, const char* option) {
      std::ifstream in(path);
      if (!in) throw std::invalid_argument(path + " (" + option + "): cannot open");
      std::string out;
      for (std::string line; std::getline(in, line);)
        out += (line.rfind("#", 0) == 0 ? "#" : "") + line + "\n";
      return out;
    };
    // what the page is drawn from (one line, on top), then the first screen and the verdict
    std::string screen;
    if (!screen_path.empty()) {
      if (findings_path.empty() || findings_runs.empty())
        throw std::invalid_argument("--first-screen needs --findings and --findings-runs");
      std::vector<std::string> dirs;
      std::stringstream list(findings_runs);
      for (std::string d; std::getline(list, d, ',');) dirs.push_back(d);
      const auto scored =
          analysis::score_reading(read_json_file(findings_path), analysis::read_summaries(dirs));
      screen = "## What reproduces, what does not\n\n" +
               analysis::first_screen_markdown(
                   analysis::first_screen(read_json_file(screen_path), rows, scored)) +
               "\n";
      if (!screen_md.empty())  // the table alone (README.md's block)
        bedload::write_file_atomic(screen_md, screen.substr(screen.find('|')));
    }
    const std::string verdict = (lead.empty() ? "" : "*" + lead + "*\n\n") + screen +
                                (verdict_path.empty() ? "" : demoted(verdict_path, "--verdict"));
    std::string text = analysis::report_markdown(
        rows, title,
        preamble +
            (bands.contains("source") ? "\n\nBands: " + bands["source"].get<std::string>() : ""),
        verdict);
    if (!figures_path.empty()) {
      std::ifstream fin(figures_path);
      if (!fin) throw std::invalid_argument(figures_path + ": cannot open");
      std::vector<std::pair<std::string, std::string>> figs;
      for (std::string line; std::getline(fin, line);)
        if (!line.empty() && line[0] != '#')
          figs.emplace_back(line.substr(0, line.find(' ')), line.substr(line.find(' ') + 1));
      text += "\n" + analysis::figures_markdown(rows, figs);
    }
    if (!run_dirs.empty()) {
      // what the runs cost, from their summaries
      const analysis::Table t = analysis::read_summaries(run_dirs);
      std::map<std::string, int> engines, readings;
      for (const auto& r : t.runs) ++engines[r.engine], ++readings[r.reading];
      std::ostringstream c;
      c << "## Compute cost\n\n| runs | simulated | core-hours (wall time of each single-threaded "
           "run, summed) |\n|---|---|---|\n| "
        << t.runs.size() + t.skipped.size() << " | " << static_cast<long>(t.simulated_s) << " s | "
        << t.wall_s / 3600 << " |\n\n";
      for (const auto& [e, n] : engines) c << "- engine " << e << ": " << n << " runs\n";
      for (const auto& [r, n] : readings) c << "- reading: " << r << " (" << n << " runs)\n";
      text += "\n" + c.str();
    }
    for (const auto& path : appendices) text += "\n" + demoted(path, "--append");
    bedload::write_file_atomic(report, text);
    int bad = 0, passed = 0, invalid = 0;
    for (const auto& r : rows) {
      std::cerr << "bedload-check: " << r.verdict << " " << r.id << " = " << r.value << " +- "
                << r.stderr_ << (r.band_text.empty() ? "" : " band " + r.band_text)
                << (r.detail.empty() ? "" : " (" + r.detail + ")") << "\n";
      bad += r.verdict == "FAIL" || (r.verdict == "invalid" && !r.known_invalid) ||
             r.verdict == "missing";
      passed += r.verdict == "pass";
      invalid += r.verdict == "invalid";
    }
    std::cerr << "bedload-check: " << passed << "/" << rows.size() << " pass, " << invalid
              << " invalid, " << bad << " count against --strict -> " << report << "\n";
    return strict && bad ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "bedload-check: error: " << e.what() << "\n";
    return 2;
  }
}
