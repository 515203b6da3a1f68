// The manifest boundary: defaults, documented errors, README agreement.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "setup/manifest.hpp"
#include "setup/study.hpp"

using namespace bedload;
using nlohmann::json;

namespace {
std::string error_of(const json& in) {
  try {
    json r = resolve_manifest(in, "m.json");
    Params p = params_from_resolved(r, "m.json");
    check_consistency(p, derive(p), "m.json");
  } catch (const ManifestError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Manifest, EmptyManifestGivesThePaperDefaults) {
  const Params p = params_from_resolved(resolve_manifest(json::object(), "m"), "m");
  const Derived d = derive(p);
  EXPECT_EQ(d.n_bedrock, 92);   // chi = 0.36
  EXPECT_EQ(d.n_pebbles, 153);  // sigma = 0.6 -> 254.6 * 0.6
  EXPECT_NEAR(d.mass, 1.309, 1e-3);
  EXPECT_NEAR(d.weight, 7.70, 0.01);
  EXPECT_NEAR(d.z_roughness, -0.01, 1e-15);
  EXPECT_EQ(p.dt, 1e-6);
  EXPECT_NEAR(d.z0, 0.05 / 15, 1e-15);
  EXPECT_NEAR(d.slice, 0.05 / 3.5, 1e-15);
}

TEST(Manifest, UnknownKeyIsRejectedByName) {
  const std::string e = error_of({{"flow", {{"shield", 0.05}}}});
  EXPECT_NE(e.find("unknown key 'flow.shield'"), std::string::npos) << e;
}

TEST(Manifest, NegativeRadiusNamesKeyValueAndRange) {
  const std::string e = error_of({{"pebble", {{"radius", -0.05}}}});
  EXPECT_NE(e.find("'pebble.radius'"), std::string::npos) << e;
  EXPECT_NE(e.find("-0.05"), std::string::npos) << e;
  EXPECT_NE(e.find("allowed: a number in [0.0001, 1]"), std::string::npos) << e;
}

TEST(Manifest, NonNumericValueIsRejected) {
  const std::string e = error_of({{"flow", {{"shields", "high"}}}});
  EXPECT_NE(e.find("'flow.shields' = \"high\": not a number"), std::string::npos) << e;
}

TEST(Manifest, SigmaTooLargeForTheBoxIsRejected) {
  const std::string e = error_of({{"sediment", {{"sigma", 9.0}}}, {"box", {{"height_z", 0.5}}}});
  EXPECT_NE(e.find("sediment supply too large for the box"), std::string::npos) << e;
}

TEST(Manifest, SigmaAndCountTogetherAreRejected) {
  const std::string e = error_of({{"sediment", {{"sigma", 1.0}, {"count", 10}}}});
  EXPECT_NE(e.find("give one of"), std::string::npos) << e;
}

TEST(Manifest, UnknownChoiceListsTheChoices) {
  const std::string e = error_of({{"contact", {{"damping_mode", "paper"}}}});
  EXPECT_NE(e.find("bedrock_restitution|per_pair_restitution|literal"), std::string::npos) << e;
}

TEST(Manifest, TimeStepBeyondTheStabilityBoundNeedsForce) {
  EXPECT_NE(error_of({{"time", {{"dt", 1e-4}}}}).find("stability bound"), std::string::npos);
  EXPECT_EQ(error_of({{"time", {{"dt", 1e-4}, {"force_dt", true}}}}), "");
}

TEST(Manifest, FlatAndNestedKeysAreTheSame) {
  const json a = resolve_manifest({{"flow.shields", 0.05}}, "m");
  const json b = resolve_manifest({{"flow", {{"shields", 0.05}}}}, "m");
  EXPECT_EQ(a, b);
}

TEST(Manifest, OverrideWinsAndIsValidated) {
  json in = {{"flow", {{"shields", 0.05}}}};
  apply_override(in, "flow.shields=0.07");
  apply_override(in, "contact.damping_mode=literal");
  const json r = resolve_manifest(in, "m");
  EXPECT_EQ(r["flow.shields"], 0.07);
  EXPECT_EQ(r["contact.damping_mode"], "literal");
  json bad = json::object();
  apply_override(bad, "flow.shields=7");
  EXPECT_THROW(resolve_manifest(bad, "m"), ManifestError);
}

// One key table feeds every copy of it: README, doc/manifest.md, the fuzz dictionary.
std::string source_file(const std::string& rel) {
  std::ifstream in(std::string(BEDLOAD_SOURCE_DIR) + "/" + rel, std::ios::binary);
  EXPECT_TRUE(in) << rel << " not found";
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Manifest, TheDocsKeyTablesAreTheCodesTable) {
  for (const char* doc : {"doc/manifest.md"}) {  // the one page with the table
    const std::string text = source_file(doc);
    EXPECT_EQ(splice_key_table(text, doc), text)
        << doc << ": its key table is not the engine's (make keys-table)";
  }
}

TEST(Manifest, FuzzDictionaryIsGeneratedFromTheKeyTable) {
  const std::string dict = source_file("tests/fuzz/manifest.dict");
  EXPECT_EQ(dict, fuzz_dictionary()) << "tests/fuzz/manifest.dict is stale: make keys-table";
  for (const KeySpec& k : manifest_keys())
    EXPECT_NE(dict.find(std::string("\"") + k.name + "\""), std::string::npos) << k.name;
}

TEST(Manifest, EveryKeyButTheFidelityPresetSetsAParamsField) {
  // a value away from the default must change the run's parameters
  const Params base = params_from_resolved(resolve_manifest(json::object(), "m"), "m");
  for (const KeySpec& k : manifest_keys()) {
    if (std::string(k.name) == "fidelity") {
      EXPECT_EQ(k.store, nullptr);
      continue;
    }
    ASSERT_NE(k.store, nullptr) << k.name;
    json v;
    const json def = json::parse(k.fallback);
    switch (k.type) {
      case KeyType::Boolean:
        v = !def.get<bool>();
        break;
      case KeyType::Choice: {
        std::stringstream ss(choices_of(k));
        for (std::string c; std::getline(ss, c, '|');)
          if (c != def.get<std::string>()) {
            v = c;
            break;
          }
        break;
      }
      default:
        v = def.get<double>() == k.max ? k.min : (k.max > 1e6 ? def.get<double>() + 1 : k.max);
    }
    Params p;
    std::memcpy(static_cast<void*>(&p), &base, sizeof(Params));  // the same bytes, padding included
    k.store(p, v);
    EXPECT_NE(std::memcmp(&p, &base, sizeof(Params)), 0)
        << k.name << " = " << v.dump() << " changes no field";
  }
}

TEST(Study, SeedPerPointGivesEveryPointItsOwnStableSeed) {
  const json study = {{"base", {{"time.duration", 1.0}, {"time.transient", 0.5}}},
                      {"seed_per_point", true},
                      {"sweep", {{"flow.shields", {0.03, 0.06}}, {"sediment.sigma", {0.3, 0.6}}}}};
  const auto points = expand_study(study, "studies/a.json");
  ASSERT_EQ(points.size(), 4u);
  std::set<long long> seeds;
  for (const auto& p : points) seeds.insert(p.manifest["seed"].get<long long>());
  EXPECT_EQ(seeds.size(), 4u) << "every point its own bed";
  // the same again, and a point added elsewhere in the sweep changes no other point's seed
  EXPECT_EQ(expand_study(study, "studies/a.json")[1].manifest["seed"], points[1].manifest["seed"]);
  json wider = study;
  wider["sweep"]["sediment.sigma"] = {0.3, 0.6, 1.0};
  auto seed_of = [](const std::vector<StudyPoint>& ps, double theta, double sigma) {
    for (const auto& p : ps)
      if (p.manifest["flow.shields"] == theta && p.manifest["sediment.sigma"] == sigma)
        return p.manifest["seed"].get<long long>();
    return -1LL;
  };
  const auto more = expand_study(wider, "studies/a.json");
  for (double th : {0.03, 0.06})
    for (double sg : {0.3, 0.6})
      EXPECT_EQ(seed_of(more, th, sg), seed_of(points, th, sg)) << th << " " << sg;
  // another study's points get other seeds; without the key every point has seed 1
  EXPECT_NE(expand_study(study, "studies/b.json")[0].manifest["seed"], points[0].manifest["seed"]);
  json shared = study;
  shared.erase("seed_per_point");
  for (const auto& p : expand_study(shared, "studies/a.json")) EXPECT_EQ(p.manifest["seed"], 1);
  json bad = study;
  bad["seeds"] = {-3};
  EXPECT_THROW(expand_study(bad, "studies/a.json"), ManifestError);
}

// What the docs call a key's default is the key table's default: "Default (`key = v`",
// "`key = v` (default", "`choice` (default" and "`choice` (**the default" are checked
// in every Markdown file a user reads.
TEST(Docs, TheDefaultsTheDocsNameAreTheKeyTables) {
  auto default_of = [](const std::string& name) -> const KeySpec* {
    for (const KeySpec& k : manifest_keys())
      if (name == k.name) return &k;
    return nullptr;
  };
  auto same = [](const KeySpec& k, std::string v) {
    const json def = json::parse(k.fallback);
    if (def.is_string()) return v == def.get<std::string>();
    try {
      return json::parse(v) == def ||
             (def.is_number() && json::parse(v).is_number() &&
              std::fabs(json::parse(v).get<double>() - def.get<double>()) < 1e-12);
    } catch (...) {
      return false;
    }
  };
  const std::regex key_then_default(
      R"(`([a-z_]+(?:\.[a-z_]+)*) = ([^`]+)`\)?\s+\(\**(?:the )?default)");
  const std::regex default_then_key(R"([Dd]efault\**:?\s+\(`([a-z_]+(?:\.[a-z_]+)*) = ([^`]+)`)");
  const std::regex choice_then_default(R"(`([a-z_]+)`\s+\(\**(?:the )?default)");
  int checked = 0;
  for (const char* doc : {"README.md", "doc/model.md", "doc/manifest.md", "doc/numerics.md",
                          "doc/speed.md", "doc/fitting.md", "doc/tests.md", "pipeline/README.md",
                          "bench/lammps/README.md", "reference_data/README.md"}) {
    const std::string text = source_file(doc);
    for (const std::regex* re : {&key_then_default, &default_then_key})
      for (std::sregex_iterator it(text.begin(), text.end(), *re), end; it != end; ++it) {
        const KeySpec* k = default_of((*it)[1]);
        if (!k) continue;
        ++checked;
        EXPECT_TRUE(same(*k, (*it)[2])) << doc << " calls `" << (*it)[1] << " = " << (*it)[2]
                                        << "` the default; the key table says " << k->fallback;
      }
    for (std::sregex_iterator it(text.begin(), text.end(), choice_then_default), end; it != end;
         ++it) {
      const std::string value = (*it)[1];
      for (const KeySpec& k : manifest_keys()) {
        if (k.type != KeyType::Choice ||
            ("|" + choices_of(k) + "|").find("|" + value + "|") == std::string::npos)
          continue;
        ++checked;
        EXPECT_EQ(json::parse(k.fallback).get<std::string>(), value)
            << doc << " calls `" << value << "` the default of " << k.name;
      }
    }
  }
  EXPECT_GE(checked, 3) << "the patterns found too few claims to be checking anything";
}
