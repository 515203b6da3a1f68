// bedload-check: fitted values against reference bands -> Markdown report.
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "core/atomic_file.hpp"
#include "lib/check.hpp"
#include "lib/first_screen.hpp"
#include "lib/matched_stage.hpp"
#include "lib/score.hpp"
#include "lib/summaries.hpp"
#include "tools/tool_args.hpp"

using nlohmann::json;
using namespace analysis::tools;

namespace {

const char* const kHelp =
    "usage: bedload-check --bands BANDS.json --report REPORT.md [--title T] [--strict]\n"
    "                     [--figures CAPTIONS.txt] [--runs DIR ...] [--append MD ...] "
    "[--verdict MD] "
    "[--lead TEXT] "
    "[--first-screen SPEC.json --findings FINDINGS.json --findings-runs DIR[,DIR] "
    "[--first-screen-md F.md]] "
    "[--stage-fits FITS.json --stage-runs DIR [--stage-md F.md]] [--momentum-bound BOUND.json] "
    "STUDY=FITS.json ...\n"
    "--stage-fits/--stage-runs: the matched-stage study (its fits, made with the threshold\n"
    "study's Theta_c, and its summaries): every band and finding moved to the Theta with the\n"
    "paper's (Theta - Theta_c)/Theta_c and scored there (lib/matched_stage.hpp), as a section\n"
    "of its own and as the first screen's stage-bands:ID and stage-findings:ID items;\n"
    "--stage-md writes that section alone too (doc/model.md's block).\n"
    "--momentum-bound: bedload-fit momentum-bound's JSON; items it finds beyond the flow's\n"
    "momentum say so, with the factor.\n"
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

// the command line
struct Options {
  std::string bands_path, report, title = "Reproduction report", preamble, figures_path;
  std::string verdict_path, lead, screen_path, findings_path, findings_runs, screen_md;
  std::string stage_fits, stage_runs, stage_md, momentum_bound;
  json bound;  // --momentum-bound's document, read once (null without it)
  bool strict = false;
  std::map<std::string, json> fits;
  std::vector<std::string> run_dirs, appendices;
};

Options parse_options(const std::vector<std::string>& a) {
  Options o;
  const std::map<std::string, std::string*> values = {{"--bands", &o.bands_path},
                                                      {"--report", &o.report},
                                                      {"--title", &o.title},
                                                      {"--preamble", &o.preamble},
                                                      {"--figures", &o.figures_path},
                                                      {"--verdict", &o.verdict_path},
                                                      {"--lead", &o.lead},
                                                      {"--first-screen", &o.screen_path},
                                                      {"--findings", &o.findings_path},
                                                      {"--findings-runs", &o.findings_runs},
                                                      {"--first-screen-md", &o.screen_md},
                                                      {"--stage-fits", &o.stage_fits},
                                                      {"--stage-runs", &o.stage_runs},
                                                      {"--stage-md", &o.stage_md},
                                                      {"--momentum-bound", &o.momentum_bound}};
  for (size_t i = 0; i < a.size(); ++i) {
    if (const auto it = values.find(a[i]); it != values.end()) {
      *it->second = value_arg(a, i);
    } else if (a[i] == "--strict") {
      o.strict = true;
    } else if (a[i] == "--runs") {
      o.run_dirs.push_back(value_arg(a, i));
    } else if (a[i] == "--append") {
      o.appendices.push_back(value_arg(a, i));
    } else {
      const auto [study, path] = assignment_arg(a[i], "STUDY=FITS.json");
      if (!std::ifstream(path)) {
        std::cerr << "bedload-check: " << path << " not found: its items count as missing\n";
        continue;
      }
      o.fits[study] = read_json_file(path);
    }
  }
  if (o.bands_path.empty() || o.report.empty())
    throw std::invalid_argument("--bands and --report are required");
  if (!o.momentum_bound.empty()) o.bound = read_json_file(o.momentum_bound);
  return o;
}

// which readings of the model and which engines made the runs behind the fits
std::string readings_and_engines(const std::map<std::string, json>& fits) {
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
  return used;
}

// a Markdown file's text with its headings one level down (under the report's title)
std::string demoted(const std::string& path, const char* option) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + " (" + option + "): cannot open");
  std::string out;
  for (std::string line; std::getline(in, line);)
    out += (line.rfind("#", 0) == 0 ? "#" : "") + line + "\n";
  return out;
}

std::vector<std::string> comma_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream list(text);
  for (std::string d; std::getline(list, d, ',');) out.push_back(d);
  return out;
}

// the bands and findings scored at the paper's transport stage (empty without --stage-fits)
struct StageTables {
  std::vector<analysis::CheckRow> bands;
  std::vector<analysis::ScoreRow> findings;
  std::vector<analysis::ScreenRow> rows;  // the section's table
  std::string section;                    // the report's section
};

// the bound's marks on a table's items (none without --momentum-bound)
void mark(const Options& o, std::vector<analysis::ScreenRow>& rows) {
  if (!o.bound.is_null()) analysis::mark_beyond_momentum(rows, o.bound);
}

StageTables stage_tables(const Options& o, const json& bands) {
  StageTables t;
  if (o.stage_fits.empty() && o.stage_runs.empty()) return t;
  if (o.stage_fits.empty() || o.stage_runs.empty() || o.findings_path.empty())
    throw std::invalid_argument("--stage-fits needs --stage-runs and --findings");
  const json fits = read_json_file(o.stage_fits);
  const analysis::Table runs = analysis::read_summaries(comma_list(o.stage_runs));
  std::vector<double> thetas;
  for (const auto& r : runs.runs) thetas.push_back(r.theta);
  const analysis::StageMap m = analysis::stage_map(bands, fits, thetas);
  std::vector<std::string> dropped;
  const json sb = analysis::bands_at_stage(bands, m, &dropped);
  const json sf = analysis::findings_at_stage(read_json_file(o.findings_path), m, &dropped);
  t.bands = analysis::check_bands(sb, {{"paper", fits}});
  t.findings = analysis::score_reading(sf, runs);
  t.rows = analysis::stage_rows(m, sb, t.bands, sf, t.findings);
  mark(o, t.rows);
  t.section = analysis::stage_section_markdown(m, t.rows, dropped);
  if (!o.stage_md.empty()) bedload::write_file_atomic(o.stage_md, t.section);
  return t;
}

// the first screen under its heading ("" without --first-screen); --first-screen-md gets the
// table alone (README.md's block)
std::string first_screen_text(const Options& o, const std::vector<analysis::CheckRow>& rows,
                              const StageTables& stage) {
  if (o.screen_path.empty()) return "";
  if (o.findings_path.empty() || o.findings_runs.empty())
    throw std::invalid_argument("--first-screen needs --findings and --findings-runs");
  const auto scored = analysis::score_reading(
      read_json_file(o.findings_path), analysis::read_summaries(comma_list(o.findings_runs)));
  auto screen = analysis::first_screen(read_json_file(o.screen_path), rows, scored, stage.bands,
                                       stage.findings);
  mark(o, screen);
  const std::string table = analysis::first_screen_markdown(screen);
  if (!o.screen_md.empty()) bedload::write_file_atomic(o.screen_md, table + "\n");
  return "## What reproduces, what does not\n\n" + table + "\n";
}

// a section per figure (captions file: lines "figNN caption")
std::string figures_text(const std::string& captions, const std::vector<analysis::CheckRow>& rows) {
  std::ifstream fin(captions);
  if (!fin) throw std::invalid_argument(captions + ": cannot open");
  std::vector<std::pair<std::string, std::string>> figs;
  for (std::string line; std::getline(fin, line);)
    if (!line.empty() && line[0] != '#')
      figs.emplace_back(line.substr(0, line.find(' ')), line.substr(line.find(' ') + 1));
  return analysis::figures_markdown(rows, figs);
}

// what the runs cost, from their summaries
std::string compute_cost(const std::vector<std::string>& run_dirs) {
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
  return c.str();
}

// one line per item on stderr; the number of items that count against --strict
int print_rows(const std::vector<analysis::CheckRow>& rows, const std::string& report) {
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
  return bad;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> a(argv + 1, argv + argc);
  if (a.empty() || a[0] == "--help") {
    std::cout << kHelp;
    return a.empty() ? 2 : 0;
  }
  try {
    const Options o = parse_options(a);
    std::ifstream bin(o.bands_path);
    if (!bin) throw std::invalid_argument(o.bands_path + ": cannot open");
    const json bands = json::parse(bin, nullptr, true, true);
    const auto rows = analysis::check_bands(bands, o.fits);
    const StageTables stage = stage_tables(o, bands);
    const std::string preamble =
        o.preamble + readings_and_engines(o.fits) +
        (bands.contains("source") ? "\n\nBands: " + bands["source"].get<std::string>() : "");
    // what the page is drawn from (one line, on top), then the first screen and the verdict
    const std::string verdict =
        (o.lead.empty() ? "" : "*" + o.lead + "*\n\n") + first_screen_text(o, rows, stage) +
        (o.verdict_path.empty() ? "" : demoted(o.verdict_path, "--verdict"));
    std::string text = analysis::report_markdown(rows, o.title, preamble, verdict);
    if (!stage.section.empty())
      text += "\n## At the paper's transport stage\n\n" + stage.section +
              "\n![The paper's laws at its transport stage](figures/matched_stage.png)\n";
    if (!o.figures_path.empty()) text += "\n" + figures_text(o.figures_path, rows);
    if (!o.run_dirs.empty()) text += "\n" + compute_cost(o.run_dirs);
    for (const auto& path : o.appendices) text += "\n" + demoted(path, "--append");
    bedload::write_file_atomic(o.report, text);
    const int bad = print_rows(rows, o.report);
    return o.strict && bad ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "bedload-check: error: " << e.what() << "\n";
    return 2;
  }
}
