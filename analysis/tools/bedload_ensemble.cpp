// bedload-ensemble: seed ensembles of a study as a statistical regression guard.
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/marked_block.hpp"
#include "lib/ensemble.hpp"
#include "tools/tool_args.hpp"

using nlohmann::json;
using namespace analysis::tools;

namespace {
const char* kUsage = R"(bedload-ensemble - seed ensembles as a regression guard of the physics

usage:
  bedload-ensemble fit SUMMARY_OR_DIR... --out ENSEMBLE.json
  bedload-ensemble compare BASELINE.json NOW.json [--alpha A] [--report REPORT.md]
  bedload-ensemble power BASELINE.json [--alpha A] [--splice FILE.md]

fit      groups the runs by seed, fits each seed's runs alone (as bedload-fit), and
         writes each fitted quantity's values, mean and spread over seeds; a
         quantity is guarded when every seed fitted it and its spread is at most
         half its mean
compare  Welch's t-test of each guarded quantity's mean, baseline against now, at
         A / m (m guarded quantities; Bonferroni, default A = 0.01): the
         comparison raises a false alarm with probability at most A; a baseline of
         another physics stamp than the new ensemble's is refused (exit 2)
power    what the baseline guards, as Markdown: the counts, and each guarded fitted
         value's mean, spread and the shift of it caught half the time and 9 times
         in 10; --splice writes it into FILE.md between the lines
         <!-- guard:begin --> and <!-- guard:end --> (doc/tests.md)

exit codes: 0 pass; 1 a guarded quantity differs (compare); 2 bad usage or input
)";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> a(argv + 1, argv + argc);
  if (a.empty() || a[0] == "--help") {
    std::cout << kUsage;
    return a.empty() ? 2 : 0;
  }
  try {
    if (a[0] == "fit") {
      std::string out;
      std::vector<std::string> inputs;
      for (size_t i = 1; i < a.size(); ++i) {
        if (a[i] == "--out")
          out = value_arg(a, i);
        else if (is_option(a[i]))
          throw std::invalid_argument("unknown option " + a[i]);
        else
          inputs.push_back(a[i]);
      }
      if (out.empty() || inputs.empty())
        throw std::invalid_argument("fit needs summaries and --out");
      const analysis::Table t = analysis::read_summaries(inputs);
      if (t.runs.empty()) throw std::invalid_argument("no usable run summary among the inputs");
      analysis::require_one_physics(t);
      json e = analysis::ensemble_of(t, analysis::Options{});
      e["runs"] = t.runs.size();
      e["engine_physics"] = t.runs.front().physics;
      bedload::write_file_atomic(out, e.dump(2) + "\n");
      int guarded = 0;
      for (auto it = e["quantities"].begin(); it != e["quantities"].end(); ++it)
        guarded += it.value()["guarded"].get<bool>();
      std::cerr << "bedload-ensemble: " << e["seeds"].size() << " seeds, " << e["quantities"].size()
                << " quantities, " << guarded << " guarded -> " << out << "\n";
      return 0;
    }
    if (a[0] == "compare") {
      if (a.size() < 3) throw std::invalid_argument("compare needs BASELINE.json NOW.json");
      double alpha = 0.01;
      std::string report;
      for (size_t i = 3; i < a.size(); ++i) {
        if (a[i] == "--alpha")
          alpha = number_arg(a, i);
        else if (a[i] == "--report")
          report = value_arg(a, i);
        else
          throw std::invalid_argument("unknown option " + a[i]);
      }
      if (!(alpha > 0 && alpha < 1)) throw std::invalid_argument("--alpha must be in (0, 1)");
      const auto c = analysis::compare_ensembles(read_json_file(a[1]), read_json_file(a[2]), alpha);
      std::cout << c.markdown;
      if (!report.empty())
        bedload::write_file_atomic(
            report, "# Seed-ensemble guard: " + a[2] + " against " + a[1] + "\n\n" + c.markdown);
      std::cerr << "bedload-ensemble: " << (c.failed ? "FAIL" : "pass") << ": " << c.failed
                << " of " << c.guarded << " guarded quantities differ at p < " << c.per_test_alpha
                << "\n";
      return c.failed ? 1 : 0;
    }
    if (a[0] == "power") {
      if (a.size() < 2) throw std::invalid_argument("power needs BASELINE.json");
      double alpha = 0.01;
      std::string splice;
      for (size_t i = 2; i < a.size(); ++i) {
        if (a[i] == "--alpha")
          alpha = number_arg(a, i);
        else if (a[i] == "--splice")
          splice = value_arg(a, i);
        else
          throw std::invalid_argument("unknown option " + a[i]);
      }
      if (!(alpha > 0 && alpha < 1)) throw std::invalid_argument("--alpha must be in (0, 1)");
      const std::string md = analysis::guard_markdown(read_json_file(a[1]), alpha);
      if (splice.empty()) {
        std::cout << md;
        return 0;
      }
      std::string text = bedload::read_whole_file(splice);
      if (!bedload::splice_marked_block(text, "guard", md))
        throw std::invalid_argument(splice + " has no <!-- guard:begin --> ... <!-- guard:end -->");
      bedload::write_file_atomic(splice, text);
      return 0;
    }
    throw std::invalid_argument("unknown command '" + a[0] + "' (fit, compare or power)");
  } catch (const std::exception& e) {
    std::cerr << "bedload-ensemble: error: " << e.what() << "\n";
    return 2;
  }
}
