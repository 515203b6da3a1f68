// The report's first screen (see first_screen.hpp).
#include "lib/first_screen.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/number_text.hpp"

namespace analysis {

using bedload::number_text;
using nlohmann::json;

ScreenItem screen_item(const CheckRow& r) {
  ScreenItem s;
  s.ref = "bands:" + r.id;
  s.what = r.what;
  s.paper = r.paper;
  s.value = r.value;
  s.err = r.stderr_;
  s.detail = r.detail;
  s.verdict = r.verdict == "pass"   ? "in band"
              : r.verdict == "FAIL" ? "out"
                                    : r.verdict;  // undetermined, invalid, missing
  return s;
}

ScreenItem screen_item(const ScoreRow& r) {
  ScreenItem s;
  s.ref = "findings:" + r.id;
  s.what = r.what;
  s.paper = r.paper;
  s.value = r.value;
  s.err = r.err;
  s.detail = r.detail;
  s.verdict = r.verdict;  // in band, out, undetermined, missing
  return s;
}

std::string finding_word(const std::vector<ScreenItem>& items) {
  int in = 0, out = 0, invalid = 0;
  for (const auto& i : items)
    in += i.verdict == "in band", out += i.verdict == "out", invalid += i.verdict == "invalid";
  const int n = static_cast<int>(items.size());
  // fits outside their law's domain (the law's shape is not in these runs, or its result is
  // not determined) are named: they are neither a pass nor a fail
  const std::string outside = invalid ? "; " + std::to_string(invalid) + " fit" +
                                            (invalid > 1 ? "s" : "") + " outside the law's domain"
                                      : "";
  if (n > 0 && in == n) return "reproduces";
  if (in == 0 && out == 0) return "not decided (no item scored either way" + outside + ")";
  if (in == 0)
    return "does not reproduce" + (outside.empty() ? "" : " (" + outside.substr(2) + ")");
  return "partly (" + std::to_string(in) + " of " + std::to_string(n) + " in band" + outside + ")";
}

std::string off_by(const ScreenItem& item) {
  if (item.verdict != "out" || !std::isfinite(item.paper) || item.paper == 0) return "";
  return number_text(item.value / item.paper, 2) + " × the paper's";
}

namespace {

// one item of the spec by its reference, "missing" when the tables do not hold it
ScreenItem lookup_item(const std::string& ref, const std::vector<CheckRow>& bands,
                       const std::vector<ScoreRow>& findings,
                       const std::vector<CheckRow>& stage_bands,
                       const std::vector<ScoreRow>& stage_findings) {
  const auto colon = ref.find(':');
  const std::string table = ref.substr(0, colon), id = ref.substr(colon + 1);
  const bool stage = table.rfind("stage-", 0) == 0;
  const std::string kind = stage ? table.substr(6) : table;
  if (colon == std::string::npos || (kind != "bands" && kind != "findings"))
    throw std::invalid_argument("first screen item '" + ref +
                                "': must be bands:ID, findings:ID, stage-bands:ID or "
                                "stage-findings:ID");
  ScreenItem item;
  item.verdict = "missing";
  item.detail = "no such item among the " + table;
  item.paper = std::nan("");
  if (kind == "bands") {
    for (const auto& c : stage ? stage_bands : bands)
      if (c.id == id) item = screen_item(c);
  } else {
    for (const auto& f : stage ? stage_findings : findings)
      if (f.id == id) item = screen_item(f);
  }
  item.ref = ref;
  return item;
}

}  // namespace

std::vector<ScreenRow> first_screen(const json& spec, const std::vector<CheckRow>& bands,
                                    const std::vector<ScoreRow>& findings,
                                    const std::vector<CheckRow>& stage_bands,
                                    const std::vector<ScoreRow>& stage_findings) {
  std::vector<ScreenRow> rows;
  for (const json& r : spec.at("rows")) {
    ScreenRow row;
    row.finding = r.at("finding").get<std::string>();
    for (const json& ref : r.at("items"))
      row.items.push_back(
          lookup_item(ref.get<std::string>(), bands, findings, stage_bands, stage_findings));
    row.word = finding_word(row.items);
    rows.push_back(row);
  }
  return rows;
}

void mark_beyond_momentum(std::vector<ScreenRow>& rows, const json& bound) {
  for (auto& row : rows)
    for (auto& item : row.items)
      for (const json& b : bound.at("by_ref"))
        if (b.at("ref").get<std::string>() == item.ref && b.at("factor").get<double>() > 1)
          item.beyond_momentum = b["factor"].get<double>();
}

std::string first_screen_markdown(const std::vector<ScreenRow>& rows) {
  std::ostringstream s;
  s << "| finding | compared | paper | here | item |\n|---|---|---|---|---|\n";
  for (const auto& row : rows) {
    for (size_t k = 0; k < row.items.size(); ++k) {
      const ScreenItem& i = row.items[k];
      s << "| " << (k == 0 ? row.finding + ": **" + row.word + "**" : "") << " | "
        << (i.what.empty() ? i.ref : i.what) << " | "
        << (std::isfinite(i.paper) ? number_text(i.paper, 3) : "—") << " | ";
      if (i.verdict == "missing")
        s << "—";
      else
        s << number_text(i.value, 3) << " ± " << number_text(i.err, 2);
      const std::string off = off_by(i);
      const std::string beyond =
          i.beyond_momentum > 1 ? "; beyond the flow's momentum (" +
                                      number_text(i.beyond_momentum, 2) + " × the most it carries)"
                                : "";
      s << " | " << i.verdict << (off.empty() ? "" : ", " + off) << beyond << " |\n";
    }
  }
  return s.str();
}

}  // namespace analysis
