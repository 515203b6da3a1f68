// The law table (analysis/lib/law_registry.hpp): every law has a fit and a domain rule, and a law
// added as one entry is fitted by the chain, judged by its rule and read by a band, with no other
// change (a toy law: Q_s = a (Theta - Theta_c)^2 per sigma).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "lib/analyze.hpp"
#include "lib/check.hpp"
#include "lib/law_registry.hpp"

using nlohmann::json;

TEST(LawTable, EveryLawHasOneNameAFitAndADomainRule) {
  std::set<std::string> names;
  for (const auto& l : analysis::law_table()) {
    EXPECT_FALSE(l.name.empty());
    EXPECT_TRUE(names.insert(l.name).second) << l.name << " twice";
    EXPECT_TRUE(static_cast<bool>(l.fit)) << l.name << " has no fit";
    EXPECT_TRUE(static_cast<bool>(l.domain)) << l.name << " has no domain rule";
    EXPECT_FALSE(l.curve.empty()) << l.name << " has no curve";
    EXPECT_EQ(analysis::find_law(l.name), &l);
  }
  EXPECT_EQ(analysis::find_law("no_such_law"), nullptr);
  analysis::Law nameless;
  EXPECT_THROW(analysis::register_law(nameless), std::invalid_argument);
  analysis::Law ruleless = analysis::law(analysis::LawId::threshold_n_held);
  ruleless.name = "a_law_without_a_rule";
  ruleless.domain = nullptr;
  EXPECT_THROW(analysis::register_law(ruleless), std::invalid_argument) << "a law needs a rule";
  EXPECT_THROW(analysis::register_law(analysis::law(analysis::LawId::eq22)), std::invalid_argument)
      << "a name already taken";
}

TEST(LawTable, AHeldExponentLawIsOneEntryTheChainFitsAndABandReads) {
  // one entry: the threshold law with n held at 2 instead of 1.5
  analysis::Law toy = analysis::law(analysis::LawId::threshold_n_held);
  toy.name = "threshold_power_law_n_2";
  toy.curve = "Q_s = a (Theta - Theta_c)^2";
  toy.held = {{"n", 2.0}};
  analysis::register_law(toy);
  // runs whose flux is 500 (Theta - 0.03)^2 at two sigmas, a 2 % error
  analysis::Table t;
  for (double s : {0.3, 2.0})
    for (double th : {0.0, 0.01, 0.02, 0.04, 0.05, 0.06, 0.08, 0.1}) {
      analysis::Run r;
      r.file = "toy";
      r.theta = th;
      r.sigma = r.sigma_nominal = s;
      r.chi = 0.36;
      r.h_b = 0.04;
      const double q = th > 0.03 ? 500 * (th - 0.03) * (th - 0.03) : 0.0;
      r.q_s = q;
      r.q_s_err = 0.02 * q + 1e-4;
      r.phi_e = 0.01 * q + 1e-3;
      r.phi_e_err = 1e-3;
      t.runs.push_back(r);
    }
  const analysis::Output o = analysis::analyze(t, {});
  int toys = 0;
  for (const auto& f : o.fits["fits"]) {
    if (f["law"] != "threshold_power_law_n_2") continue;
    ++toys;
    ASSERT_TRUE(f["ok"].get<bool>()) << f.dump();
    EXPECT_NEAR(f["parameters"]["theta_c"]["value"].get<double>(), 0.03, 1e-6);
    EXPECT_NEAR(f["parameters"]["a"]["value"].get<double>(), 500, 1e-3);
    EXPECT_FALSE(f["parameters"].contains("n")) << "n is held";
    EXPECT_EQ(f["domain"], "valid") << "the threshold's rule judged it";
  }
  EXPECT_EQ(toys, 2) << "one fit per sigma";
  // one band reads it
  const json bands = {{"items",
                       {{{"id", "toy"},
                         {"study", "s"},
                         {"fit", {{"law", "threshold_power_law_n_2"}, {"where", {{"sigma", 2}}}}},
                         {"parameter", "theta_c"},
                         {"paper", 0.03},
                         {"band", {0.029, 0.031}}}}}};
  const auto rows = analysis::check_bands(bands, {{"s", o.fits}});
  EXPECT_EQ(rows.at(0).verdict, "pass") << rows[0].detail;
}
