// bedload-fit: the paper's laws fitted to a set of run summaries.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "analyze.hpp"
#include "convergence.hpp"
#include "regress.hpp"
#include "version.hpp"

using nlohmann::json;

namespace {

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

Directories are searched for *.summary.json. Runs whose status is not
"completed" are skipped and listed; runs whose engines had different
physics versions (provenance.physics) are refused, never mixed. Every fit reports its parameters with
standard errors (covariance scaled by chi2/dof), chi2/dof, the number of
points and the solver status; a fit that cannot be trusted is recorded with
ok = false and the reason, never with numbers.

exit codes: 0 all fits converged; 2 bad usage or input; 3 some fit failed
(fits.json still written; --keep-going makes that exit 0)
)";

std::string iso_now() {
  char buf[32];
  std::time_t t = std::time(nullptr);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

void write_atomic(const std::string& path, const std::string& text) { bedload::write_file_atomic(path, text); }

double number_arg(const std::vector<std::string>& a, size_t& i) {
  if (i + 1 >= a.size()) throw std::invalid_argument(a[i] + " needs a value");
  const std::string& v = a[++i];
  size_t used = 0;
  double x = 0;
  try {
    x = std::stod(v, &used);
  } catch (...) {
    used = 0;
  }
  if (used != v.size() || !std::isfinite(x)) throw std::invalid_argument(a[i - 1] + ": '" + v + "' is not a number");
  return x;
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
    laws::Rock rock;
    auto rock_arg = [&](size_t& i) {
      if (a[i] == "--tensile-strength") rock.tensile_strength = number_arg(a, i);
      else if (a[i] == "--young") rock.young = number_arg(a, i);
      else if (a[i] == "--kv") rock.k_v = number_arg(a, i);
      else return false;
      return true;
    };
    if (a[0] == "incision") {
      double phi = std::nan("");
      for (size_t i = 1; i < a.size(); ++i) {
        if (rock_arg(i)) continue;
        if (a[i] == "--phi-e") phi = number_arg(a, i);
        else throw std::invalid_argument("unknown option " + a[i]);
      }
      if (std::isnan(phi)) throw std::invalid_argument("incision needs --phi-e");
      const double i_ms = laws::incision_rate(phi, rock);
      const json j = {{"phi_e_W_per_m2", phi},
                      {"eps_v_J_per_m3", laws::eps_v(rock)},
                      {"incision_m_per_s", i_ms},
                      {"incision_m_per_yr", i_ms * laws::kSecondsPerYear},
                      {"incision_mm_per_day", i_ms * 86400 * 1e3}};
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    if (a[0] == "mill") {
      double mass = std::nan(""), d = std::nan(""), D = std::nan(""), rho = 2500;
      for (size_t i = 1; i < a.size(); ++i) {
        if (a[i] == "--mass") mass = number_arg(a, i);
        else if (a[i] == "--grain-d") d = number_arg(a, i);
        else if (a[i] == "--mill-d") D = number_arg(a, i);
        else if (a[i] == "--rho-s") rho = number_arg(a, i);
        else throw std::invalid_argument("unknown option " + a[i]);
      }
      if (std::isnan(mass) || std::isnan(d) || std::isnan(D)) throw std::invalid_argument("mill needs --mass, --grain-d, --mill-d");
      std::cout << json{{"sigma", laws::mill_sigma(mass, rho, d, D)}}.dump(2) << "\n";
      return 0;
    }
    if (a[0] == "regress") {
      if (a.size() < 3) throw std::invalid_argument("regress needs RECORDED.json NOW.json");
      double rtol = 1e-9;
      for (size_t i = 3; i < a.size(); ++i) {
        if (a[i] == "--rtol") rtol = number_arg(a, i);
        else throw std::invalid_argument("unknown option " + a[i]);
      }
      auto load = [](const std::string& path) {
        std::ifstream in(path);
        if (!in) throw std::invalid_argument(path + ": cannot open");
        return json::parse(in);
      };
      const auto r = analysis::regress_fits(load(a[1]), load(a[2]), rtol);
      for (const auto& p : r.problems) std::cerr << "bedload-fit regress: " << p << "\n";
      std::cerr << "bedload-fit regress: " << r.compared << " values compared, " << r.problems.size()
                << " differ beyond rtol " << rtol << " (" << a[2] << " against " << a[1] << ")\n";
      return r.problems.empty() ? 0 : 1;
    }
    if (a[0] == "convergence") {
      std::string knob, out = "convergence.json", table_path;
      double ref = std::nan("");
      std::vector<std::string> in, tied;
      for (size_t i = 1; i < a.size(); ++i) {
        if (a[i] == "--knob" && i + 1 < a.size()) knob = a[++i];
        else if (a[i] == "--tied" && i + 1 < a.size()) tied.push_back(a[++i]);
        else if (a[i] == "--reference") ref = number_arg(a, i);
        else if (a[i] == "--out" && i + 1 < a.size()) out = a[++i];
        else if (a[i] == "--table" && i + 1 < a.size()) table_path = a[++i];
        else if (!a[i].empty() && a[i][0] == '-') throw std::invalid_argument("unknown option " + a[i]);
        else in.push_back(a[i]);
      }
      if (knob.empty() || std::isnan(ref) || in.empty())
        throw std::invalid_argument("convergence needs summaries, --knob and --reference");
      std::string table;
      const json j = analysis::convergence(in, knob, ref, table, tied);
      write_atomic(out, j.dump(2) + "\n");
      if (!table_path.empty()) write_atomic(table_path, table);
      std::cout << table;
      return 0;
    }
    analysis::Options opt;
    std::string out_path = "fits.json", tables_dir;
    bool keep_going = false;
    std::vector<std::string> inputs;
    for (size_t i = 0; i < a.size(); ++i) {
      if (rock_arg(i)) continue;
      if (a[i] == "--out") { if (i + 1 >= a.size()) throw std::invalid_argument("--out needs a value"); out_path = a[++i]; }
      else if (a[i] == "--tables") { if (i + 1 >= a.size()) throw std::invalid_argument("--tables needs a value"); tables_dir = a[++i]; }
      else if (a[i] == "--theta-c") opt.theta_c = number_arg(a, i);
      else if (a[i] == "--theta-c-from") {
        if (i + 1 >= a.size()) throw std::invalid_argument("--theta-c-from needs a fits.json");
        std::ifstream in(a[++i]);
        if (!in) throw std::invalid_argument(a[i] + ": cannot open");
        const json f = json::parse(in);
        for (const auto& fam : f.at("families"))
          if (fam.contains("theta_c")) { opt.theta_c = fam["theta_c"]["value"].get<double>(); break; }
        if (!opt.theta_c) throw std::invalid_argument(a[i] + ": holds no theta_c");
      }
      else if (a[i] == "--tail-sigma-min") opt.tail_sigma_min = number_arg(a, i);
      else if (a[i] == "--exp-cover-phi") opt.exp_cover_phi = number_arg(a, i);
      else if (a[i] == "--keep-going") keep_going = true;
      else if (!a[i].empty() && a[i][0] == '-') throw std::invalid_argument("unknown option " + a[i]);
      else inputs.push_back(a[i]);
    }
    opt.rock = rock;
    if (inputs.empty()) throw std::invalid_argument("no summaries given");
    const analysis::Table table = analysis::read_summaries(inputs);
    for (const auto& s : table.skipped) std::cerr << "bedload-fit: skipped " << s << "\n";
    if (table.runs.empty()) throw std::invalid_argument("no usable run summary among the inputs");
    analysis::require_one_physics(table);
    analysis::Output res = analysis::analyze(table, opt);
    char host[256] = "unknown";
    gethostname(host, sizeof host - 1);
    res.fits["provenance"] = {{"program", "bedload-fit"}, {"version", BEDLOAD_VERSION},
                              {"git_describe", BEDLOAD_GIT_DESCRIBE}, {"created_utc", iso_now()},
                              {"host", host}};
    write_atomic(out_path, res.fits.dump(2) + "\n");
    if (!tables_dir.empty()) {
      std::filesystem::create_directories(tables_dir);
      for (const auto& [name, text] : res.tables) write_atomic(tables_dir + "/" + name, text);
    }
    std::cerr << "bedload-fit: " << table.runs.size() << " runs, " << res.fits["fits"].size()
              << " fits, " << res.failures << " failed -> " << out_path << "\n";
    for (const auto& f : res.fits["fits"])
      if (!f["ok"].get<bool>()) std::cerr << "bedload-fit: FAILED " << f["problem"].get<std::string>() << "\n";
    return res.failures && !keep_going ? 3 : 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << "bedload-fit: error: " << e.what() << " (see bedload-fit --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bedload-fit: error: " << e.what() << "\n";
    return 2;
  }
}
