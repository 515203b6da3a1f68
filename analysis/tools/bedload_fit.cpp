// bedload-fit: the paper's laws fitted to a set of run summaries.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/utc_time.hpp"
#include "io/h5_file.hpp"
#include "lib/analyze.hpp"
#include "lib/convergence.hpp"
#include "lib/longterm.hpp"
#include "lib/momentum_bound.hpp"
#include "lib/regress.hpp"
#include "lib/seed_scatter.hpp"
#include "lib/threshold_study.hpp"
#include "lib/time_step_bias.hpp"
#include "tools/tool_args.hpp"
#include "version.hpp"

using nlohmann::json;

namespace {

using namespace analysis::tools;

void write_atomic(const std::string& path, const std::string& text) {
  bedload::write_file_atomic(path, text);
}

const char* kUsage = R"(bedload-fit - fit the paper's laws (Eqs. 21-27, 32-33) to run summaries

usage:
  bedload-fit SUMMARY_OR_DIR... [--out fits.json] [--tables DIR] [--theta-c X | --theta-c-from FITS]
              [--tail-sigma-min S] [--exp-cover-phi PHI] [--keep-going]
              [--tensile-strength PA] [--young PA] [--kv K]
  bedload-fit incision --phi-e W_PER_M2 [--tensile-strength PA] [--young PA] [--kv K]
  bedload-fit mill --mass KG --grain-d M --mill-d M [--rho-s KG_PER_M3]
  bedload-fit regress RECORDED_FITS.json NEW_FITS.json [--rtol R]
  bedload-fit convergence SUMMARY_OR_DIR... --knob KEY --reference VALUE [--tied KEY ...]
              [--out F.json] [--table F.dat]
  bedload-fit bias SUMMARY_OR_DIR... --knob KEY --reference VALUE [--tied KEY ...]
              [--out F.json] [--table F.dat] [--markdown F.md]
  bedload-fit thresholds SUMMARY_OR_DIR... [--out F.json] [--markdown F.md]
              [--stage-template STUDY.json --stages S1,S2,... --stage-out STUDY.json]
  bedload-fit scatter SUMMARY_OR_DIR... [--markdown F.md]
  bedload-fit momentum-bound SCENES_DIR --bands BANDS.json [--runs SUMMARY_OR_DIR ...]
              [--theta-c-from THRESHOLDS.json] [--out F.json] [--markdown F.md] [--strict]
  bedload-fit longterm FITS.json SUMMARY_OR_DIR...
              (--conditions F.csv | --theta-lognormal MEDIAN,GSD
               [--sigma S | --sigma-lognormal MEDIAN,GSD | --sigma-tied A,B]) [--bins N]
              [--draws N] [--seed S] [--exp-cover-phi PHI] [--out F.json] [--table F.dat]
              [rock options]
  bedload-fit incision-table FITS.json SUMMARY_OR_DIR... [--theta FROM:TO:STEP]
              [--sigma FROM:TO:STEP] [--csv F.csv] [--h5 F.h5] [--draws N] [rock options]

longterm: the mean incision rate over a distribution of flows and supplies
(beyond the paper, Sect. 4.4): a CSV of duration,theta,sigma rows (a hydrograph
and a supply record), or Theta lognormal with sigma fixed, lognormal or tied
to Theta as sigma = A Theta^B. Two routes on the same input, from the Eq. 25
fits of FITS.json and from the runs' own grid, each with its error by sampling,
and the linear and exponential cover models calibrated on the same runs. Time
outside what the runs cover is left out, with a warning giving its share.
bias: a knob's bias on paired seeds (each seed run at the reference and at
every other value, same bed and start): per scene and value the relative bias
of Q_s, Phi_E, C, the impact rate, the energy per impact and the kinetic
energy with its standard error from the pairs, one run's own error, and the
seeds a 2-standard-error resolution of 3 % (Q_s) or 5 % (the others) takes.
thresholds: the threshold study (pipeline/studies/threshold_*.json) per start
(rest, moving) and run length: per sigma Theta_c with n held at 1.5 and free,
then the bedrock's (sigma <= 0.6) and the cover's thresholds combined over
sigma, and whether the two longest run lengths agree within one standard
error; --out is readable by --theta-c-from (the bedrock's, from rest);
--stage-out writes the stage template's study with Theta = Theta_c (1 + stage).
scatter: each run's claimed error against the seeds' scatter: for every two runs
of a study that differ only in their seed, z = (x_a - x_b) / sqrt(e_a^2 + e_b^2)
in Q_s, Phi_E and C; rms z per study and regime (1 when the errors hold the
seeds' scatter; a normal z has median |z| 0.674).
momentum-bound: what a flow forced by stress can carry at a given Theta
(doc/model.md): mu_eff, the drag a carried pebble needs over its immersed weight,
from the scenes' summaries (pipeline/studies/momentum_mu.json); then every run
of --runs (momentum balance, forcing by stress) against the bound, and the
paper's sigma0 and sigma_m (from BANDS.json) at its Theta and, with
--theta-c-from, at the matched stage, each with its factor beyond the bound.
--strict: exit 1 when a run lies beyond the bound.
incision-table: I(Theta, sigma) in m/yr with its error on a regular grid
(law route), for a landscape-evolution model (CSV and HDF5, with units,
reading and engine).

Directories are searched for *.summary.json. Runs whose status is not
"completed" are skipped and listed; runs whose engines had different
physics versions (provenance.physics) are refused, never mixed. Every fit
reports its parameters with standard errors (covariance scaled by chi2/dof),
chi2/dof, the number of points and the solver status; a fit that cannot be trusted is recorded with
ok = false and the reason, never with numbers.

exit codes: 0 all fits converged; 2 bad usage or input; 3 some fit failed
(fits.json still written; --keep-going makes that exit 0)
)";

// --tensile-strength, --young and --kv, wherever they stand
struct RockArgs {
  laws::Rock rock;
  bool read(const Args& a, size_t& i) {
    if (a[i] == "--tensile-strength")
      rock.tensile_strength = number_arg(a, i);
    else if (a[i] == "--young")
      rock.young = number_arg(a, i);
    else if (a[i] == "--kv")
      rock.k_v = number_arg(a, i);
    else
      return false;
    return true;
  }
};

// incision-table: I(Theta, sigma) on a grid by the law route, to CSV and HDF5
void write_incision_table(const analysis::longterm::IncisionTable& t,
                          const analysis::longterm::Options& opt, const std::string& fits_path,
                          const std::string& readings, const std::string& engines,
                          const std::string& csv_path, const std::string& h5_path) {
  const std::string method =
      "law route of bedload-fit longterm: Eq. 25 fits, linear in sigma between the fitted "
      "sigma; I = Phi_E / eps_v (Eq. 34); error: the fits' covariance sampled (" +
      std::to_string(opt.draws) + " draws); NaN outside the runs' range";
  if (!csv_path.empty()) {
    std::ostringstream c;
    c << "# I(Theta, sigma) from " << fits_path << "; reading: " << readings
      << "; engine: " << engines << "\n"
      << "# " << method << "; eps_v = " << laws::eps_v(opt.rock) << " J/m^3\n"
      << "theta,sigma,phi_e_W_per_m2,incision_m_per_yr,incision_stderr_m_per_yr\n";
    for (size_t i = 0; i < t.theta.size(); ++i)
      for (size_t j = 0; j < t.sigma.size(); ++j) {
        const size_t at = i * t.sigma.size() + j;
        char row[160];
        std::snprintf(row, sizeof row, "%.6g,%.6g,%.6g,%.6g,%.6g\n", t.theta[i], t.sigma[j],
                      t.phi_e[at], t.incision[at], t.incision_err[at]);
        c << row;
      }
    write_atomic(csv_path, c.str());
  }
  if (!h5_path.empty()) {
    const unsigned long long nt = t.theta.size(), ns = t.sigma.size();
    bedload::write_arrays_h5(h5_path,
                             {{"theta", {nt}, t.theta, "- (Shields number, Eq. 13)"},
                              {"sigma", {ns}, t.sigma, "- (sediment supply, Eq. 5)"},
                              {"phi_e", {nt, ns}, t.phi_e, "W/m^2"},
                              {"incision", {nt, ns}, t.incision, "m/yr"},
                              {"incision_stderr", {nt, ns}, t.incision_err, "m/yr"}},
                             {{"source", fits_path},
                              {"reading", readings},
                              {"engine", engines},
                              {"method", method},
                              {"layout", "incision[i][j] at theta[i], sigma[j]"},
                              {"eps_v_J_per_m3", std::to_string(laws::eps_v(opt.rock))},
                              {"program", std::string("bedload-fit ") + BEDLOAD_VERSION + " (" +
                                              BEDLOAD_GIT_DESCRIBE + ")"}});
  }
  std::cerr << "bedload-fit incision-table: " << t.theta.size() << " x " << t.sigma.size()
            << " grid" << (csv_path.empty() ? "" : " -> " + csv_path)
            << (h5_path.empty() ? "" : " -> " + h5_path) << "\n";
}

// longterm's answer in one line, on stderr
void print_longterm_line(const json& j) {
  // the answer in one line
  auto mm = [](const json& route) { return route.value("mean_mm_per_yr", std::nan("")); };
  // the 68 % interval of the draws (a heavy tail of the law's draws makes their standard
  // deviation a poor summary; it is in the JSON)
  auto bound_mm = [](const json& route, int end) {
    return route.contains("interval_68_m_per_yr")
               ? 1e3 * route["interval_68_m_per_yr"][end].get<double>()
               : std::nan("");
  };
  char line[512];
  std::snprintf(
      line, sizeof line,
      "bedload-fit longterm: mean incision %.3g mm/yr (Eq. 25 law; 68 %% of draws in %.3g-%.3g), "
      "%.3g mm/yr (run grid; %.3g-%.3g); linear cover %.3g, exponential cover %.3g mm/yr; "
      "%.0f %% of the time below the threshold\n",
      mm(j["law"]), bound_mm(j["law"], 0), bound_mm(j["law"], 1), mm(j["grid"]),
      bound_mm(j["grid"], 0), bound_mm(j["grid"], 1),
      j["cover_models"].contains("linear") ? mm(j["cover_models"]["linear"]) : std::nan(""),
      j["cover_models"].contains("exponential") ? mm(j["cover_models"]["exponential"])
                                                : std::nan(""),
      100 * j["time_below_threshold_fraction"].get<double>());
  std::cerr << line;
}

int longterm_command(const Args& a) {
  RockArgs rock;
  namespace lt = analysis::longterm;
  lt::Options opt;
  lt::Parametric par;
  std::string conditions_path, out_path, table_path, csv_path, h5_path;
  bool parametric = false;
  std::vector<std::string> inputs;
  size_t first = 0;
  std::vector<double> theta_grid = range_arg({"--theta", "0:0.11:0.005"}, first);
  first = 0;
  std::vector<double> sigma_grid = range_arg({"--sigma", "0.1:4:0.1"}, first);
  for (size_t i = 1; i < a.size(); ++i) {
    if (rock.read(a, i)) continue;
    if (a[i] == "--conditions")
      conditions_path = value_arg(a, i);
    else if (a[i] == "--theta-lognormal")
      std::tie(par.theta_median, par.theta_gsd) = pair_arg(a, i), parametric = true;
    else if (a[i] == "--sigma" && a[0] == "longterm")
      par.sigma_kind = lt::Parametric::Sigma::Fixed, par.sigma_value = number_arg(a, i);
    else if (a[i] == "--sigma-lognormal")
      par.sigma_kind = lt::Parametric::Sigma::Lognormal,
      std::tie(par.sigma_median, par.sigma_gsd) = pair_arg(a, i);
    else if (a[i] == "--sigma-tied")
      par.sigma_kind = lt::Parametric::Sigma::Tied, std::tie(par.tie_a, par.tie_b) = pair_arg(a, i);
    else if (a[i] == "--bins")
      par.bins = static_cast<int>(number_arg(a, i));
    else if (a[i] == "--draws")
      opt.draws = static_cast<int>(number_arg(a, i));
    else if (a[i] == "--seed")
      opt.seed = static_cast<std::uint64_t>(number_arg(a, i));
    else if (a[i] == "--exp-cover-phi")
      opt.exp_cover_phi = number_arg(a, i);
    else if (a[i] == "--out")
      out_path = value_arg(a, i);
    else if (a[i] == "--table")
      table_path = value_arg(a, i);
    else if (a[i] == "--theta" && a[0] == "incision-table")
      theta_grid = range_arg(a, i);
    else if (a[i] == "--sigma" && a[0] == "incision-table")
      sigma_grid = range_arg(a, i);
    else if (a[i] == "--csv")
      csv_path = value_arg(a, i);
    else if (a[i] == "--h5")
      h5_path = value_arg(a, i);
    else if (is_option(a[i]))
      throw std::invalid_argument("unknown option " + a[i]);
    else
      inputs.push_back(a[i]);
  }
  opt.rock = rock.rock;  // as the rock options set it
  if (opt.draws < 0 || opt.draws > 1000000)
    throw std::invalid_argument("--draws must be in [0, 1e6]");
  if (par.bins < 1 || par.bins > 5000) throw std::invalid_argument("--bins must be in [1, 5000]");
  if (inputs.size() < 2)
    throw std::invalid_argument(a[0] +
                                " needs FITS.json and the run summaries (or their directories)");
  std::ifstream fin(inputs[0]);
  if (!fin) throw std::invalid_argument(inputs[0] + ": cannot open");
  const json fits = json::parse(fin);
  const analysis::Table runs = analysis::read_summaries({inputs.begin() + 1, inputs.end()});
  if (runs.runs.empty()) throw std::invalid_argument("no usable run summary among the inputs");
  double theta_max = 0;
  for (const auto& r : runs.runs) theta_max = std::max(theta_max, r.theta);
  const lt::Eq25Surface law = lt::eq25_surface(fits, theta_max);
  // the reading and engines of the runs, for the outputs' provenance
  std::string readings, engines;
  const json reading_counts = fits.value("readings", json::object()),
             engine_counts = fits.value("engines", json::object());
  for (auto it = reading_counts.begin(); it != reading_counts.end(); ++it)
    readings += (readings.empty() ? "" : "; ") + it.key();
  for (auto it = engine_counts.begin(); it != engine_counts.end(); ++it)
    engines += (engines.empty() ? "" : "; ") + it.key();
  if (a[0] == "incision-table") {
    write_incision_table(lt::incision_table(law, theta_grid, sigma_grid, opt), opt, inputs[0],
                         readings, engines, csv_path, h5_path);
    return 0;
  }
  if (conditions_path.empty() == !parametric)
    throw std::invalid_argument(
        "longterm needs either --conditions F.csv or --theta-lognormal MEDIAN,GSD");
  const std::vector<lt::Condition> cs =
      parametric ? lt::discretise(par) : lt::read_conditions(conditions_path);
  const lt::RunGrid grid = lt::run_grid(runs);
  const lt::CoverModels cover = lt::cover_models(law.theta_c, grid, runs, opt.exp_cover_phi);
  std::string table;
  json j = lt::mean_incision(cs, law, grid, cover, opt, &table);
  j["input"] =
      parametric ? json{{"theta_lognormal", {par.theta_median, par.theta_gsd}}, {"bins", par.bins}}
                 : json{{"conditions", conditions_path}};
  j["fits"] = inputs[0];
  j["reading"] = readings;
  j["engine"] = engines;
  if (!out_path.empty()) write_atomic(out_path, j.dump(2) + "\n");
  if (!table_path.empty()) write_atomic(table_path, table);
  for (const auto& w : j["warnings"])
    std::cerr << "bedload-fit longterm: warning: " << w.get<std::string>() << "\n";
  std::cout << j.dump(2) << "\n";
  print_longterm_line(j);
  return 0;
}

// incision: Eq. 34 for one Phi_E
int incision_command(const Args& a) {
  RockArgs rock;
  double phi = std::nan("");
  for (size_t i = 1; i < a.size(); ++i) {
    if (rock.read(a, i)) continue;
    if (a[i] == "--phi-e")
      phi = number_arg(a, i);
    else
      throw std::invalid_argument("unknown option " + a[i]);
  }
  if (std::isnan(phi)) throw std::invalid_argument("incision needs --phi-e");
  const double i_ms = laws::incision_rate(phi, rock.rock);
  const json j = {{"phi_e_W_per_m2", phi},
                  {"eps_v_J_per_m3", laws::eps_v(rock.rock)},
                  {"incision_m_per_s", i_ms},
                  {"incision_m_per_yr", i_ms * laws::kSecondsPerYear},
                  {"incision_mm_per_day", i_ms * 86400 * 1e3}};
  std::cout << j.dump(2) << "\n";
  return 0;
}

// mill: the sigma of a mill experiment
int mill_command(const Args& a) {
  double mass = std::nan(""), d = std::nan(""), D = std::nan(""), rho = 2500;
  for (size_t i = 1; i < a.size(); ++i) {
    if (a[i] == "--mass")
      mass = number_arg(a, i);
    else if (a[i] == "--grain-d")
      d = number_arg(a, i);
    else if (a[i] == "--mill-d")
      D = number_arg(a, i);
    else if (a[i] == "--rho-s")
      rho = number_arg(a, i);
    else
      throw std::invalid_argument("unknown option " + a[i]);
  }
  if (std::isnan(mass) || std::isnan(d) || std::isnan(D))
    throw std::invalid_argument("mill needs --mass, --grain-d, --mill-d");
  std::cout << json{{"sigma", laws::mill_sigma(mass, rho, d, D)}}.dump(2) << "\n";
  return 0;
}

// regress: a fits document against a recorded one
int regress_command(const Args& a) {
  if (a.size() < 3) throw std::invalid_argument("regress needs RECORDED.json NOW.json");
  double rtol = 1e-9;
  for (size_t i = 3; i < a.size(); ++i) {
    if (a[i] == "--rtol")
      rtol = number_arg(a, i);
    else
      throw std::invalid_argument("unknown option " + a[i]);
  }
  const auto r = analysis::regress_fits(read_json_file(a[1]), read_json_file(a[2]), rtol);
  for (const auto& p : r.problems) std::cerr << "bedload-fit regress: " << p << "\n";
  std::cerr << "bedload-fit regress: " << r.compared << " values compared, " << r.problems.size()
            << " differ beyond rtol " << rtol << " (" << a[2] << " against " << a[1] << ")\n";
  return r.problems.empty() ? 0 : 1;
}

// the arguments of the two commands that compare runs along one knob (convergence, bias)
struct KnobArgs {
  std::string knob, out, table_path, markdown_path;
  double ref = std::nan("");
  std::vector<std::string> in, tied;
};

KnobArgs knob_args(const Args& a, const std::string& command, bool markdown) {
  KnobArgs k;
  k.out = command + ".json";
  for (size_t i = 1; i < a.size(); ++i) {
    if (a[i] == "--knob")
      k.knob = value_arg(a, i);
    else if (a[i] == "--tied")
      k.tied.push_back(value_arg(a, i));
    else if (a[i] == "--reference")
      k.ref = number_arg(a, i);
    else if (a[i] == "--out")
      k.out = value_arg(a, i);
    else if (a[i] == "--table")
      k.table_path = value_arg(a, i);
    else if (markdown && a[i] == "--markdown")
      k.markdown_path = value_arg(a, i);
    else if (is_option(a[i]))
      throw std::invalid_argument("unknown option " + a[i]);
    else
      k.in.push_back(a[i]);
  }
  if (k.knob.empty() || std::isnan(k.ref) || k.in.empty())
    throw std::invalid_argument(command + " needs summaries, --knob and --reference");
  return k;
}

void write_knob_outputs(const KnobArgs& k, const json& j, const std::string& table) {
  write_atomic(k.out, j.dump(2) + "\n");
  if (!k.table_path.empty()) write_atomic(k.table_path, table);
  std::cout << table;
}

// convergence: an observable against one knob (speed against error)
int convergence_command(const Args& a) {
  const KnobArgs k = knob_args(a, "convergence", false);
  std::string table;
  write_knob_outputs(k, analysis::convergence(k.in, k.knob, k.ref, table, k.tied), table);
  return 0;
}

// bias: a knob against its reference, paired seed by seed
int bias_command(const Args& a) {
  const KnobArgs k = knob_args(a, "bias", true);
  std::string table;
  const json j = analysis::paired_bias(k.in, k.knob, k.ref, k.tied, table);
  if (!k.markdown_path.empty()) write_atomic(k.markdown_path, analysis::bias_markdown(j));
  write_knob_outputs(k, j, table);
  return 0;
}

// thresholds: the threshold study's table and the thresholds every stage mapping reads
int thresholds_command(const Args& a) {
  std::string out = "thresholds.json", markdown_path, templ, stage_out;
  std::vector<double> stages;
  std::vector<std::string> in;
  for (size_t i = 1; i < a.size(); ++i) {
    if (a[i] == "--out")
      out = value_arg(a, i);
    else if (a[i] == "--markdown")
      markdown_path = value_arg(a, i);
    else if (a[i] == "--stage-template")
      templ = value_arg(a, i);
    else if (a[i] == "--stage-out")
      stage_out = value_arg(a, i);
    else if (a[i] == "--stages") {
      std::stringstream ss(value_arg(a, i));
      for (std::string item; std::getline(ss, item, ',');) {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (end == item.c_str() || *end != '\0' || !(v > 0) || v > 100)
          throw std::invalid_argument("--stages: '" + item + "' is not a stage in (0, 100]");
        stages.push_back(v);
      }
    } else if (is_option(a[i]))
      throw std::invalid_argument("unknown option " + a[i]);
    else
      in.push_back(a[i]);
  }
  if (in.empty()) throw std::invalid_argument("thresholds needs the threshold study's summaries");
  if (templ.empty() != stage_out.empty() || templ.empty() != stages.empty())
    throw std::invalid_argument("--stage-template, --stages and --stage-out go together");
  const analysis::Table table = analysis::read_summaries(in);
  analysis::require_one_physics(table);
  const json j = analysis::threshold_study(table);
  write_atomic(out, j.dump(2) + "\n");
  const std::string md = analysis::threshold_markdown(j);
  if (!markdown_path.empty()) write_atomic(markdown_path, md);
  if (!templ.empty())
    write_atomic(stage_out, analysis::stage_study(j, read_json_file(templ), stages).dump(1) + "\n");
  std::cout << md;
  return 0;
}

// scatter: the runs' claimed errors against the scatter of seeds
int scatter_command(const Args& a) {
  std::string markdown_path;
  std::vector<std::string> in;
  for (size_t i = 1; i < a.size(); ++i) {
    if (a[i] == "--markdown")
      markdown_path = value_arg(a, i);
    else if (is_option(a[i]))
      throw std::invalid_argument("unknown option " + a[i]);
    else
      in.push_back(a[i]);
  }
  if (in.empty()) throw std::invalid_argument("scatter needs run summaries");
  const std::string md =
      analysis::seed_scatter_markdown(analysis::seed_scatter(analysis::read_summaries(in)));
  if (!markdown_path.empty()) write_atomic(markdown_path, md);
  std::cout << md;
  return 0;
}

// the bedrock's threshold from rest in a fits or thresholds document (--theta-c-from)
double theta_c_from(const std::string& path) {
  if (const auto tc = analysis::first_theta_c(read_json_file(path))) return *tc;
  throw std::invalid_argument(path + " (--theta-c-from): holds no theta_c");
}

// momentum-bound: the scenes' mu_eff, the runs against the bound, the paper's findings beyond it
int momentum_bound_command(const Args& a) {
  std::string out, markdown_path, bands_path;
  std::vector<std::string> scenes, runs;
  double theta_c_model = 0;
  bool strict = false;
  for (size_t i = 1; i < a.size(); ++i) {
    if (a[i] == "--out")
      out = value_arg(a, i);
    else if (a[i] == "--markdown")
      markdown_path = value_arg(a, i);
    else if (a[i] == "--bands")
      bands_path = value_arg(a, i);
    else if (a[i] == "--runs")
      runs.push_back(value_arg(a, i));
    else if (a[i] == "--theta-c-from")
      theta_c_model = theta_c_from(value_arg(a, i));
    else if (a[i] == "--strict")
      strict = true;
    else if (is_option(a[i]))
      throw std::invalid_argument("unknown option " + a[i]);
    else
      scenes.push_back(a[i]);
  }
  if (scenes.empty() || bands_path.empty())
    throw std::invalid_argument("momentum-bound needs the scenes' summaries and --bands");
  const analysis::MomentumScale scale = analysis::momentum_scale(analysis::read_summaries(scenes));
  const auto tested = runs.empty() ? std::vector<analysis::RunAgainstBound>{}
                                   : analysis::runs_against_bound(
                                         scale, analysis::read_summaries(runs));
  const auto paper =
      analysis::paper_against_bound(scale, read_json_file(bands_path), theta_c_model);
  if (!out.empty()) write_atomic(out, analysis::bound_json(scale, tested, paper).dump(2) + "\n");
  const std::string md = analysis::bound_markdown(scale, tested, paper);
  if (!markdown_path.empty()) write_atomic(markdown_path, md);
  std::cout << md;
  int beyond = 0;
  for (const auto& r : tested) beyond += !r.within;
  return strict && beyond ? 1 : 0;
}

// the fits of the paper's laws to run summaries
int fit_command(const Args& a) {
  RockArgs rock;
  analysis::Options opt;
  std::string out_path = "fits.json", tables_dir;
  bool keep_going = false;
  std::vector<std::string> inputs;
  for (size_t i = 0; i < a.size(); ++i) {
    if (rock.read(a, i)) continue;
    if (a[i] == "--out")
      out_path = value_arg(a, i);
    else if (a[i] == "--tables")
      tables_dir = value_arg(a, i);
    else if (a[i] == "--theta-c")
      opt.theta_c = number_arg(a, i);
    else if (a[i] == "--theta-c-from")
      opt.theta_c = theta_c_from(value_arg(a, i));
    else if (a[i] == "--tail-sigma-min")
      opt.tail_sigma_min = number_arg(a, i);
    else if (a[i] == "--exp-cover-phi")
      opt.exp_cover_phi = number_arg(a, i);
    else if (a[i] == "--keep-going")
      keep_going = true;
    else if (is_option(a[i]))
      throw std::invalid_argument("unknown option " + a[i]);
    else
      inputs.push_back(a[i]);
  }
  opt.rock = rock.rock;
  if (inputs.empty()) throw std::invalid_argument("no summaries given");
  const analysis::Table table = analysis::read_summaries(inputs);
  for (const auto& s : table.skipped) std::cerr << "bedload-fit: skipped " << s << "\n";
  if (table.runs.empty()) throw std::invalid_argument("no usable run summary among the inputs");
  analysis::require_one_physics(table);
  analysis::Output res = analysis::analyze(table, opt);
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  res.fits["provenance"] = {{"program", "bedload-fit"},
                            {"version", BEDLOAD_VERSION},
                            {"git_describe", BEDLOAD_GIT_DESCRIBE},
                            {"created_utc", bedload::utc_now_iso()},
                            {"host", host}};
  write_atomic(out_path, res.fits.dump(2) + "\n");
  if (!tables_dir.empty()) {
    std::filesystem::create_directories(tables_dir);
    for (const auto& [name, text] : res.tables) write_atomic(tables_dir + "/" + name, text);
  }
  std::cerr << "bedload-fit: " << table.runs.size() << " runs, " << res.fits["fits"].size()
            << " fits, " << res.failures << " failed -> " << out_path << "\n";
  for (const auto& f : res.fits["fits"])
    if (!f["ok"].get<bool>())
      std::cerr << "bedload-fit: FAILED " << f["problem"].get<std::string>() << "\n";
  return res.failures && !keep_going ? 3 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> a(argv + 1, argv + argc);
  try {
    if (a.empty() || a[0] == "--help" || a[0] == "-h") {
      std::cout << kUsage;
      return a.empty() ? 2 : 0;
    }
    if (a[0] == "--version") {
      std::cout << "bedload-fit " << BEDLOAD_VERSION << " (" << BEDLOAD_GIT_DESCRIBE << ")\n";
      return 0;
    }
    if (a[0] == "incision") return incision_command(a);
    if (a[0] == "mill") return mill_command(a);
    if (a[0] == "regress") return regress_command(a);
    if (a[0] == "convergence") return convergence_command(a);
    if (a[0] == "bias") return bias_command(a);
    if (a[0] == "thresholds") return thresholds_command(a);
    if (a[0] == "momentum-bound") return momentum_bound_command(a);
    if (a[0] == "scatter") return scatter_command(a);
    if (a[0] == "longterm" || a[0] == "incision-table") return longterm_command(a);
    return fit_command(a);
  } catch (const std::invalid_argument& e) {
    std::cerr << "bedload-fit: error: " << e.what() << " (see bedload-fit --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bedload-fit: error: " << e.what() << "\n";
    return 2;
  }
}
