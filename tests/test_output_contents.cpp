// What a run's files hold, read back value by value: a scene whose every state is known (pebbles
// falling in vacuum above the roughness, no flow, no contact) run through the real command line
// (BEDLOAD_EXE), its HDF5 file read with the HDF5 C API and its XDMF index parsed, each dataset
// and attribute compared with its closed form.
//
// The closed forms: the pebbles start at rest on the first lattice layer, z0 = 1.6 R, in a box of
// 2 x 1 m (x and y differ, so a swap shows). With no fluid (density and viscosity 0, Theta 0, no
// feedback) the only force is the weight m g, constant, so velocity Verlet integrates it exactly:
// z(t) = z0 - g t^2 / 2, v_z(t) = -g t, x, y and the spin unchanged. What remains is rounding:
// a = (rho V g) / (rho V) is g to an ulp, and 5000 steps of adds leave z and v_z within 1e-12 of
// the closed form; the tolerance 1e-10 (m, m/s) is a hundredfold above that and 10^5 below the
// error of a frame off by one step (g t dt ~ 5e-6) or of a half-step velocity (g dt / 2 ~ 5e-5).
// The run ends at 0.05 s, when the pebbles are 18 mm above the plane (z = R) and 7.7 mm above the
// roughness spheres' reach (their centres at h_b - R = -0.04 m, 2R away at z = 0.06): nothing
// touches, so every power, rate and overlap is 0.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_scratch.hpp"
#include "h5_read.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kExe = BEDLOAD_EXE;
constexpr double kPi = 3.14159265358979323846;

// the scene (every value also in the manifest below)
constexpr double kLx = 2.0, kLy = 1.0, kLz = 1.5;  // box edges, all different
constexpr double kG = 9.8, kR = 0.05, kRhoS = 2500.0;
constexpr double kChi = 0.36, kBedHeight = 0.01;
constexpr int kN = 6;
constexpr double kDt = 1e-5, kDuration = 0.05, kSnapshot = 0.01, kWindow = 0.01;
constexpr double kSample = 0.0025;
constexpr long long kSeed = 7;
constexpr double kTol = 1e-10;  // m and m/s: rounding only (see the top of the file)

json manifest() {
  return json{{"fluid.density", 0.0},
              {"fluid.viscosity", 0.0},
              {"flow.shields", 0.0},
              {"flow.feedback", "none"},
              {"bedrock.chi", kChi},
              {"bedrock.height", kBedHeight},
              {"sediment.count", kN},
              {"gravity", kG},
              {"box.length_x", kLx},
              {"box.width_y", kLy},
              {"box.height_z", kLz},
              {"pebble.radius", kR},
              {"pebble.density", kRhoS},
              {"time.dt", kDt},
              {"time.duration", kDuration},
              {"time.transient", 0.02},
              {"output.window", kWindow},
              {"output.sample_interval", kSample},
              {"output.snapshot_interval", kSnapshot},
              {"output.progress", false},
              {"seed", kSeed}};
}

using bedload::test::dims_of;
using bedload::test::exists;
using bedload::test::exit_code;
using bedload::test::slurp;

// a scratch directory of this file's tests
struct Scratch : bedload::test::Scratch {
  explicit Scratch(const std::string& name) : bedload::test::Scratch("contents", name) {}
};

// Runs bedload with args and the extra environment; returns the wait status.
int run_cli(const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
  return bedload::test::run_program(kExe, args, -1, SIGKILL, env);
}

std::string output_of(const std::string& cmd) {
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[512];
  while (p && fgets(buf, sizeof buf, p)) out += buf;
  if (p) pclose(p);
  return out;
}

// ---- reading HDF5 with its C API ----

struct H5File {
  hid_t id = -1;
  explicit H5File(const std::string& path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  }
  ~H5File() {
    if (id >= 0) H5Fclose(id);
  }
  operator hid_t() const { return id; }
};

size_t count_of(const std::vector<hsize_t>& d) {
  size_t n = 1;
  for (auto x : d) n *= x;
  return n;
}

std::vector<double> read_doubles(hid_t f, const std::string& path) {
  std::vector<double> v(count_of(dims_of(f, path)));
  if (!exists(f, path)) {
    ADD_FAILURE() << path << ": no such dataset";
    return {};
  }
  const hid_t set = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << path;
  H5Dclose(set);
  return v;
}

std::vector<long long> read_int64s(hid_t f, const std::string& path) {
  std::vector<long long> v(count_of(dims_of(f, path)));
  if (!exists(f, path)) {
    ADD_FAILURE() << path << ": no such dataset";
    return {};
  }
  const hid_t set = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  const hid_t t = H5Dget_type(set);
  EXPECT_EQ(H5Tget_class(t), H5T_INTEGER) << path << ": steps are integers";
  H5Tclose(t);
  EXPECT_GE(H5Dread(set, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << path;
  H5Dclose(set);
  return v;
}

// a scalar fixed-size string, of a dataset (attr empty) or of an attribute of the object at path
std::string read_string(hid_t f, const std::string& path, const std::string& attr = "") {
  if (!exists(f, path)) {
    ADD_FAILURE() << path << ": no such object";
    return "";
  }
  std::string out;
  if (attr.empty()) {
    const hid_t set = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
    const hid_t t = H5Dget_type(set);
    if (H5Tget_class(t) == H5T_STRING && !H5Tis_variable_str(t)) {
      std::vector<char> buf(H5Tget_size(t) + 1, '\0');
      H5Dread(set, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
      out = buf.data();
    } else {
      ADD_FAILURE() << path << ": not a fixed-size string";
    }
    H5Tclose(t);
    H5Dclose(set);
    return out;
  }
  if (H5Aexists_by_name(f, path.c_str(), attr.c_str(), H5P_DEFAULT) <= 0) {
    ADD_FAILURE() << path << ": no attribute " << attr;
    return "";
  }
  const hid_t a = H5Aopen_by_name(f, path.c_str(), attr.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  if (H5Tget_class(t) == H5T_STRING && !H5Tis_variable_str(t)) {
    std::vector<char> buf(H5Tget_size(t) + 1, '\0');
    H5Aread(a, t, buf.data());
    out = buf.data();
  } else {
    ADD_FAILURE() << path << " @" << attr << ": not a fixed-size string";
  }
  H5Tclose(t);
  H5Aclose(a);
  return out;
}

// a numeric attribute, as doubles
std::vector<double> read_attr_doubles(hid_t f, const std::string& path, const std::string& attr) {
  if (!exists(f, path) || H5Aexists_by_name(f, path.c_str(), attr.c_str(), H5P_DEFAULT) <= 0) {
    ADD_FAILURE() << path << ": no attribute " << attr;
    return {};
  }
  const hid_t a = H5Aopen_by_name(f, path.c_str(), attr.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  const hid_t sp = H5Aget_space(a);
  std::vector<double> v(static_cast<size_t>(H5Sget_simple_extent_npoints(sp)));
  const hid_t t = H5Aget_type(a);
  const H5T_class_t c = H5Tget_class(t);
  if (c == H5T_FLOAT || c == H5T_INTEGER)
    H5Aread(a, H5T_NATIVE_DOUBLE, v.data());
  else
    ADD_FAILURE() << path << " @" << attr << ": not numeric";
  H5Tclose(t);
  H5Sclose(sp);
  H5Aclose(a);
  return v;
}

std::vector<std::string> attr_names(hid_t f, const std::string& path) {
  std::vector<std::string> names;
  const hid_t o = H5Oopen(f, path.c_str(), H5P_DEFAULT);
  if (o < 0) return names;
  hsize_t at = 0;
  H5Aiterate2(
      o, H5_INDEX_NAME, H5_ITER_INC, &at,
      [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
        static_cast<std::vector<std::string>*>(out)->push_back(name);
        return 0;
      },
      &names);
  H5Oclose(o);
  return names;
}

// every object below the root, by its path
std::vector<std::string> object_paths(hid_t f) {
  std::vector<std::string> paths;
  H5Lvisit(
      f, H5_INDEX_NAME, H5_ITER_INC,
      [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
        static_cast<std::vector<std::string>*>(out)->push_back(std::string("/") + name);
        return 0;
      },
      &paths);
  return paths;
}

bool is_dataset(hid_t f, const std::string& path) {
  const hid_t o = H5Oopen(f, path.c_str(), H5P_DEFAULT);
  if (o < 0) return false;
  const bool d = H5Iget_type(o) == H5I_DATASET;
  H5Oclose(o);
  return d;
}

bool is_string_dataset(hid_t f, const std::string& path) {
  const hid_t set = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  const hid_t t = H5Dget_type(set);
  const bool s = H5Tget_class(t) == H5T_STRING;
  H5Tclose(t);
  H5Dclose(set);
  return s;
}

// ---- the closed forms ----

double mass() { return 4.0 / 3.0 * kPi * kR * kR * kR * kRhoS; }
double z_start() { return 1.6 * kR; }  // the lattice's first layer (engine/setup/scene.cpp)
double z_at(double t) { return z_start() - 0.5 * kG * t * t; }
long long steps_of(double interval) { return std::llround(interval / kDt); }

// the first lattice layer: sites (i + 1/2) Lx / nx, (j + 1/2) Ly / ny, i outer, j inner
std::pair<double, double> lattice_site(int q) {
  const double a = 2.02 * kR;
  const int nx = static_cast<int>(std::floor(kLx / a)), ny = static_cast<int>(std::floor(kLy / a));
  const int i = q / ny, j = q % ny;
  return {(i + 0.5) * kLx / nx, (j + 0.5) * kLy / ny};
}

// the snapshot steps: every snapshot interval from 0, and the last step
std::vector<long long> snapshot_steps() {
  std::vector<long long> s;
  const long long every = steps_of(kSnapshot), end = steps_of(kDuration);
  for (long long k = 0; k < end; k += every) s.push_back(k);
  s.push_back(end);
  return s;
}

// One run of the known scene, shared by the tests below (it takes some 40 ms)
class KnownRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = std::make_unique<Scratch>("known");
    std::ofstream(*scratch_ / "m.json") << manifest().dump(2) << "\n";
    status_ = run_cli({"run", *scratch_ / "m.json", "--out", *scratch_ / "a.h5", "--quiet"});
  }
  static void TearDownTestSuite() { scratch_.reset(); }
  void SetUp() override { ASSERT_EQ(exit_code(status_), 0) << "the known scene did not run"; }
  static std::string at(const std::string& f) { return *scratch_ / f; }
  static std::unique_ptr<Scratch> scratch_;
  static int status_;
};
std::unique_ptr<Scratch> KnownRun::scratch_;
int KnownRun::status_ = -1;

}  // namespace

// position, velocity and angular velocity at every snapshot: steps, times, shapes, units, values
TEST_F(KnownRun, FramesHoldTheFreeFallAtEverySnapshot) {
  H5File f(at("a.h5"));
  ASSERT_GE(f.id, 0);
  const std::vector<long long> steps = snapshot_steps();
  const hsize_t frames = steps.size();
  ASSERT_EQ(frames, 6u);
  const std::string peb = "/particles/pebbles/";
  const std::map<std::string, std::string> units = {
      {"position", "m"}, {"velocity", "m/s"}, {"angular_velocity", "rad/s"}};
  std::map<std::string, std::vector<double>> value;
  for (const auto& [name, unit] : units) {
    const std::string g = peb + name;
    EXPECT_EQ(read_string(f, g, "unit"), unit) << g;
    EXPECT_EQ(read_int64s(f, g + "/step"), steps) << g << "/step";
    const std::vector<double> t = read_doubles(f, g + "/time");
    ASSERT_EQ(t.size(), frames) << g << "/time";
    for (size_t k = 0; k < frames; ++k)
      EXPECT_DOUBLE_EQ(t[k], steps[k] * kDt) << g << "/time, frame " << k;
    EXPECT_EQ(dims_of(f, g + "/value"), (std::vector<hsize_t>{frames, kN, 3})) << g;
    value[name] = read_doubles(f, g + "/value");
    ASSERT_EQ(value[name].size(), frames * kN * 3) << g;
  }
  const auto& pos = value["position"];
  const auto& vel = value["velocity"];
  const auto& spin = value["angular_velocity"];
  for (size_t k = 0; k < frames; ++k) {
    const double t = steps[k] * kDt;
    for (int i = 0; i < kN; ++i) {
      const size_t o = (k * kN + i) * 3;
      const auto [x0, y0] = lattice_site(i);
      EXPECT_NEAR(pos[o], x0, 1e-12) << "x, frame " << k << ", pebble " << i;
      EXPECT_NEAR(pos[o + 1], y0, 1e-12) << "y, frame " << k << ", pebble " << i;
      EXPECT_EQ(pos[o], pos[i * 3]) << "x moved, frame " << k << ", pebble " << i;
      EXPECT_EQ(pos[o + 1], pos[i * 3 + 1]) << "y moved, frame " << k << ", pebble " << i;
      EXPECT_NEAR(pos[o + 2], z_at(t), kTol) << "z, frame " << k << ", pebble " << i;
      EXPECT_EQ(vel[o], 0.0) << "v_x, frame " << k << ", pebble " << i;
      EXPECT_EQ(vel[o + 1], 0.0) << "v_y, frame " << k << ", pebble " << i;
      EXPECT_NEAR(vel[o + 2], -kG * t, kTol) << "v_z, frame " << k << ", pebble " << i;
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(spin[o + c], 0.0) << "spin " << c << ", frame " << k << ", pebble " << i;
    }
  }
}

// the box, the radii and the roughness spheres
TEST_F(KnownRun, BoxRadiiAndBedrockAreTheScenes) {
  H5File f(at("a.h5"));
  ASSERT_GE(f.id, 0);
  const std::string peb = "/particles/pebbles";
  EXPECT_EQ(read_attr_doubles(f, peb + "/box", "edges"), (std::vector<double>{kLx, kLy, kLz}))
      << "edges in the order x, y, z";
  EXPECT_EQ(read_string(f, peb + "/box", "boundary"), "periodic periodic none");
  EXPECT_EQ(read_attr_doubles(f, peb + "/box", "dimension"), std::vector<double>{3});
  EXPECT_EQ(read_attr_doubles(f, peb, "radius"), std::vector<double>{kR});
  EXPECT_EQ(read_doubles(f, peb + "/radius"), std::vector<double>(kN, kR));
  // N_b = round(chi W L / (pi R^2)) (Eq. 4), each centre at h_b - R, inside the box, no two
  // closer than 2R across the periodic sides
  const int nb = static_cast<int>(std::lround(kChi * kLx * kLy / (kPi * kR * kR)));
  ASSERT_EQ(nb, 92);
  const std::string bed = "/particles/bedrock";
  ASSERT_EQ(dims_of(f, bed + "/position"), (std::vector<hsize_t>{hsize_t(nb), 3}));
  EXPECT_EQ(read_attr_doubles(f, bed, "radius"), std::vector<double>{kR});
  EXPECT_EQ(read_doubles(f, bed + "/radius"), std::vector<double>(nb, kR));
  const std::vector<double> b = read_doubles(f, bed + "/position");
  ASSERT_EQ(b.size(), size_t(3 * nb));
  for (int k = 0; k < nb; ++k) {
    EXPECT_NEAR(b[3 * k + 2], kBedHeight - kR, 1e-15) << "bedrock sphere " << k;
    EXPECT_TRUE(b[3 * k] >= 0 && b[3 * k] < kLx) << "x of bedrock sphere " << k << ": " << b[3 * k];
    EXPECT_TRUE(b[3 * k + 1] >= 0 && b[3 * k + 1] < kLy)
        << "y of bedrock sphere " << k << ": " << b[3 * k + 1];
  }
  double closest2 = 1e300;
  for (int k = 0; k < nb; ++k)
    for (int l = k + 1; l < nb; ++l) {
      double dx = b[3 * l] - b[3 * k], dy = b[3 * l + 1] - b[3 * k + 1];
      dx -= kLx * std::round(dx / kLx);
      dy -= kLy * std::round(dy / kLy);
      closest2 = std::min(closest2, dx * dx + dy * dy);
    }
  EXPECT_GE(std::sqrt(closest2), 2 * kR * (1 - 1e-12)) << "two roughness spheres overlap";
}

// every window series: its times, its unit, and its value in a scene without contact or flow
TEST_F(KnownRun, ObservablesAreTheFreeFallsClosedForms) {
  H5File f(at("a.h5"));
  ASSERT_GE(f.id, 0);
  const long long per_window = steps_of(kWindow), per_sample = steps_of(kSample);
  const size_t windows = static_cast<size_t>(steps_of(kDuration) / per_window);
  ASSERT_EQ(windows, 5u);
  EXPECT_EQ(read_attr_doubles(f, "/observables", "window_s"), std::vector<double>{kWindow});
  // kinetic energy: the mean over the window's samples (steps j * per_sample in the window) of
  // N m (g t)^2 / 2, the spin adding nothing
  auto kinetic = [&](size_t w) {
    double sum = 0;
    int n = 0;
    const long long first = static_cast<long long>(w) * per_window;
    for (long long s = first + per_sample; s <= first + per_window; s += per_sample) {
      const double v = kG * s * kDt;
      sum += 0.5 * kN * mass() * v * v;
      ++n;
    }
    return sum / n;
  };
  const double nan = std::nan("");
  struct Series {
    std::string unit;
    std::function<double(size_t)> value;  // NaN: not defined in this scene
  };
  auto zero = [](size_t) { return 0.0; };
  const std::map<std::string, Series> expected = {
      {"q_s", {"kg/(m s)", zero}},  // N m <v_x> / (L W), v_x = 0
      {"phi_e", {"W/m^2", zero}},
      {"bed_friction_power", {"W/m^2", zero}},
      {"pair_dissipation_power", {"W/m^2", zero}},
      {"impact_rate", {"1/(m^2 s)", zero}},
      {"cover", {"-", zero}},  // every pebble moves at the largest speed, above the floor
      {"kinetic_energy", {"J", kinetic}},
      {"max_overlap", {"m", zero}},
      {"max_speed", {"m/s", [&](size_t w) { return kG * (w + 1) * per_window * kDt; }}},
      {"drag_budget", {"-", [&](size_t) { return nan; }}},       // no stress: 0 / 0
      {"bed_fluid_stress", {"-", [&](size_t) { return nan; }}},  // no fluid column
  };
  // the summary's own units table names the same units
  const json sum = json::parse(slurp(at("a.summary.json")));
  const std::map<std::string, std::string> summary_name = {
      {"q_s", "Q_s"},
      {"phi_e", "Phi_E"},
      {"cover", "cover"},
      {"bed_friction_power", "bed_friction_power"},
      {"pair_dissipation_power", "pair_dissipation_power"},
      {"impact_rate", "impact_rate"},
      {"kinetic_energy", "kinetic_energy"}};
  for (const auto& [name, s] : expected) {
    const std::string g = "/observables/" + name;
    EXPECT_EQ(read_string(f, g, "unit"), s.unit) << g;
    if (summary_name.count(name)) {
      EXPECT_EQ(sum["units"].value(summary_name.at(name), "?"), s.unit) << g;
    }
    const std::vector<double> t = read_doubles(f, g + "/time"), v = read_doubles(f, g + "/value");
    ASSERT_EQ(t.size(), windows) << g;
    ASSERT_EQ(v.size(), windows) << g;
    for (size_t w = 0; w < windows; ++w) {
      EXPECT_DOUBLE_EQ(t[w], (w + 1) * per_window * kDt) << g << ", window " << w;
      const double want = s.value(w);
      if (std::isnan(want)) {
        EXPECT_TRUE(std::isnan(v[w])) << g << ", window " << w << ": " << v[w];
      } else if (want == 0) {
        EXPECT_EQ(v[w], 0.0) << g << ", window " << w;
      } else {
        EXPECT_NEAR(v[w], want, 1e-9 * want) << g << ", window " << w;
      }
    }
  }
  EXPECT_FALSE(exists(f, "/observables/fluid_column")) << "flow.feedback none keeps no column";
}

// what ran and with what: provenance, parameters, summary
TEST_F(KnownRun, ProvenanceParametersAndSummaryAreTheRunsOwn) {
  H5File f(at("a.h5"));
  ASSERT_GE(f.id, 0);
  // bedload --version: "bedload VERSION (GIT_DESCRIBE, physics STAMP, kernel ISA)"
  const std::string version_line = output_of(kExe + " --version");
  std::smatch v;
  ASSERT_TRUE(std::regex_search(
      version_line, v, std::regex(R"(^bedload (\S+) \(([^,]+), physics (\S+), kernel (\S+)\))")))
      << version_line;
  const json prov = json::parse(read_string(f, "/provenance/json"));
  EXPECT_EQ(prov.value("program", ""), "bedload");
  EXPECT_EQ(prov.value("version", ""), v[1].str());
  EXPECT_EQ(prov.value("git_describe", ""), v[2].str());
  EXPECT_EQ(prov.value("physics", ""), v[3].str());
  EXPECT_EQ(prov.value("isa", ""), v[4].str());
  EXPECT_EQ(prov.value("seed", -1LL), kSeed);
  for (const char* k : {"started_utc", "finished_utc", "wall_s", "resumed_from_step"})
    EXPECT_FALSE(prov.contains(k)) << k << ": a wall-clock field outside /provenance/timing";
  // each provenance entry as an attribute: strings as they are, the rest as JSON text
  const std::vector<std::string> prov_attrs = attr_names(f, "/provenance");
  EXPECT_EQ(prov_attrs.size(), prov.size());
  for (auto it = prov.begin(); it != prov.end(); ++it)
    EXPECT_EQ(read_string(f, "/provenance", it.key()),
              it.value().is_string() ? it.value().get<std::string>() : it.value().dump())
        << "/provenance @" << it.key();
  EXPECT_EQ(read_string(f, "/provenance", "seed"), std::to_string(kSeed));
  EXPECT_EQ(read_string(f, "/h5md/creator", "version"), v[1].str());
  EXPECT_EQ(read_string(f, "/h5md/creator", "name"), "bedload");
  // the manifest verbatim; the resolved keys hold its values; /parameters' attributes agree
  EXPECT_EQ(read_string(f, "/parameters/manifest"), slurp(at("m.json")));
  const json resolved = json::parse(read_string(f, "/parameters/resolved"));
  const json m = manifest();
  for (auto it = m.begin(); it != m.end(); ++it) {
    ASSERT_TRUE(resolved.contains(it.key())) << it.key();
    if (it.value().is_number())
      EXPECT_EQ(resolved[it.key()].get<double>(), it.value().get<double>()) << it.key();
    else
      EXPECT_EQ(resolved[it.key()], it.value()) << it.key();
  }
  EXPECT_EQ(resolved["gravity"].get<double>(), 9.8);
  EXPECT_EQ(resolved["box.length_x"].get<double>(), 2.0);
  EXPECT_EQ(resolved["box.width_y"].get<double>(), 1.0);
  size_t scalars = 0;
  for (auto it = resolved.begin(); it != resolved.end(); ++it) {
    const std::string& k = it.key();
    if (it.value().is_number()) {
      EXPECT_EQ(read_attr_doubles(f, "/parameters", k),
                std::vector<double>{it.value().get<double>()})
          << k;
    } else if (it.value().is_boolean()) {
      EXPECT_EQ(read_attr_doubles(f, "/parameters", k),
                std::vector<double>{it.value().get<bool>() ? 1.0 : 0.0})
          << k;
    } else if (it.value().is_string()) {
      EXPECT_EQ(read_string(f, "/parameters", k), it.value().get<std::string>()) << k;
    } else {
      continue;
    }
    ++scalars;
  }
  EXPECT_EQ(attr_names(f, "/parameters").size(), scalars) << "an attribute of no resolved key";
  // the derived numbers of this scene
  const json derived = json::parse(read_string(f, "/parameters/derived"));
  EXPECT_EQ(derived["n_pebbles"], kN);
  EXPECT_EQ(derived["n_bedrock_spheres"], 92);
  EXPECT_NEAR(derived["mass_kg"].get<double>(), mass(), 1e-12 * mass());
  EXPECT_EQ(derived["steps"], steps_of(kDuration));
  // /summary/json: the summary beside the file without its wall-clock fields and its file name
  json file_summary = json::parse(slurp(at("a.summary.json")));
  const json stored = json::parse(read_string(f, "/summary/json"));
  for (const char* k : {"wall_s", "ns_per_particle_step", "output_h5"}) {
    EXPECT_TRUE(file_summary.contains(k)) << k;
    EXPECT_FALSE(stored.contains(k)) << k;
    file_summary.erase(k);
  }
  for (const char* k : {"wall_s", "started_utc", "finished_utc", "resumed_from_step"}) {
    EXPECT_TRUE(file_summary["provenance"].contains(k)) << "provenance." << k;
    file_summary["provenance"].erase(k);
  }
  EXPECT_EQ(stored, file_summary);
  EXPECT_EQ(stored["parameters"], resolved);
  EXPECT_EQ(stored["derived"], derived);
  EXPECT_EQ(stored["provenance"], prov);
  EXPECT_EQ(stored["steps"], steps_of(kDuration));
  EXPECT_EQ(stored["status"], "completed");
}

namespace {
// one hyperslab of an XDMF block: its selection (start, stride, count) and the dataset it reads
struct Slab {
  std::vector<hsize_t> select;
  std::vector<hsize_t> dims;
  std::string path;
};
bool parse_slab(const std::string& block, Slab& s) {
  static const std::regex re(R"re(Format="XML">([0-9 ]+)</DataItem>\s*)re"
                             R"re(<DataItem Dimensions="([0-9 ]+)"[^>]*Format="HDF">)re"
                             R"re([^:<]+:([^<]+)</DataItem>)re");
  std::smatch m;
  if (!std::regex_search(block, m, re)) return false;
  auto numbers = [](const std::string& t) {
    std::vector<hsize_t> v;
    std::istringstream in(t);
    for (hsize_t x; in >> x;) v.push_back(x);
    return v;
  };
  s.select = numbers(m[1]);
  s.dims = numbers(m[2]);
  s.path = m[3];
  return true;
}
// the text between open (the first after from) and its closing tag
std::string block_of(const std::string& x, const std::string& open, const std::string& close) {
  const size_t a = x.find(open);
  if (a == std::string::npos) return "";
  const size_t b = x.find(close, a);
  return b == std::string::npos ? "" : x.substr(a, b - a);
}
}  // namespace

// each frame's grid reads its own frame: Geometry from position, the Attribute velocity from
// velocity, angular_velocity from angular_velocity, each hyperslab at that frame's index; the
// values it selects are the closed form at that frame's time
TEST_F(KnownRun, XdmfFramesReadTheirOwnDatasetAtTheirOwnIndex) {
  const std::string x = slurp(at("a.xmf"));
  ASSERT_FALSE(x.empty());
  H5File f(at("a.h5"));
  ASSERT_GE(f.id, 0);
  const std::vector<long long> steps = snapshot_steps();
  const size_t frames = steps.size();
  const std::string peb = "/particles/pebbles/";
  std::map<std::string, std::vector<double>> data;
  for (const char* a : {"position", "velocity", "angular_velocity"})
    data[a] = read_doubles(f, peb + a + "/value");
  size_t grids = 0;
  for (size_t at_ = x.find("<Grid Name=\"pebbles_"); at_ != std::string::npos;
       at_ = x.find("<Grid Name=\"pebbles_", at_ + 1), ++grids) {
    const size_t end = x.find("</Grid>", at_);
    ASSERT_NE(end, std::string::npos);
    const std::string grid = x.substr(at_, end - at_);
    const size_t k = std::stoul(grid.substr(std::string("<Grid Name=\"pebbles_").size()));
    EXPECT_EQ(k, grids) << "grids in frame order";
    ASSERT_LT(k, frames);
    const double t = steps[k] * kDt;
    std::smatch tm;
    ASSERT_TRUE(std::regex_search(grid, tm, std::regex(R"re(<Time Value="([^"]+)"/>)re")));
    EXPECT_NEAR(std::stod(tm[1]), t, 1e-9) << "frame " << k;
    // block name -> the dataset it must read
    const std::vector<std::pair<std::string, std::string>> blocks = {
        {"<Geometry", "position"},
        {"<Attribute Name=\"velocity\"", "velocity"},
        {"<Attribute Name=\"angular_velocity\"", "angular_velocity"}};
    for (const auto& [open, name] : blocks) {
      const std::string b = block_of(grid, open, open[1] == 'G' ? "</Geometry>" : "</Attribute>");
      Slab s;
      ASSERT_TRUE(parse_slab(b, s)) << "frame " << k << ": no hyperslab in " << open;
      EXPECT_EQ(s.path, peb + name + "/value") << "frame " << k << ", " << open;
      EXPECT_EQ(s.dims, (std::vector<hsize_t>{frames, kN, 3})) << "frame " << k << ", " << open;
      ASSERT_EQ(s.select, (std::vector<hsize_t>{k, 0, 0, 1, 1, 1, 1, kN, 3}))
          << "frame " << k << ", " << open << ": not frame " << k << " whole";
      // what the selection reads, through the dataset it names, against the closed form
      ASSERT_TRUE(data.count(s.path.substr(peb.size(), s.path.size() - peb.size() - 6)));
      const std::vector<double>& d =
          data[s.path.substr(peb.size(), s.path.size() - peb.size() - 6)];
      ASSERT_EQ(d.size(), frames * kN * 3);
      for (int i = 0; i < kN; ++i) {
        const double* p = d.data() + (s.select[0] * kN + i) * 3;
        double want[3] = {0, 0, 0};
        if (name == "position") {
          const auto [x0, y0] = lattice_site(i);
          want[0] = x0, want[1] = y0, want[2] = z_at(t);
        } else if (name == "velocity") {
          want[2] = -kG * t;
        }
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(p[c], want[c], kTol)
              << "frame " << k << ", " << name << " of pebble " << i << ", component " << c;
      }
    }
    const std::string r = block_of(grid, "<Attribute Name=\"radius\"", "</Attribute>");
    EXPECT_NE(r.find(":/particles/pebbles/radius</DataItem>"), std::string::npos) << "frame " << k;
  }
  EXPECT_EQ(grids, frames);
  const std::string bed = block_of(x, "<Grid Name=\"bedrock\"", "</Grid>");
  EXPECT_NE(block_of(bed, "<Geometry", "</Geometry>").find(":/particles/bedrock/position<"),
            std::string::npos);
  EXPECT_NE(block_of(bed, "<Attribute Name=\"radius\"", "</Attribute>")
                .find(":/particles/bedrock/radius<"),
            std::string::npos);
}

namespace {
// every dataset's values and every attribute's text or numbers, by path
std::map<std::string, std::string> contents(const std::string& file) {
  std::map<std::string, std::string> out;
  H5File f(file);
  EXPECT_GE(f.id, 0) << file;
  if (f.id < 0) return out;
  auto attrs = [&](const std::string& path) {
    for (const std::string& a : attr_names(f, path)) {
      const hid_t at = H5Aopen_by_name(f, path.c_str(), a.c_str(), H5P_DEFAULT, H5P_DEFAULT);
      const hid_t t = H5Aget_type(at);
      const bool text = H5Tget_class(t) == H5T_STRING;
      H5Tclose(t);
      H5Aclose(at);
      std::string v;
      if (text) {
        v = read_string(f, path, a);
      } else {
        for (double d : read_attr_doubles(f, path, a)) v += json(d).dump() + " ";
      }
      out[path + " @" + a] = v;
    }
  };
  attrs("/");
  for (const std::string& p : object_paths(f)) {
    attrs(p);
    if (!is_dataset(f, p)) {
      out[p] = "(group)";
      continue;
    }
    if (p.rfind("/provenance/timing/", 0) == 0) {  // wall-clock values: only there
      out[p] = "(timing)";
      continue;
    }
    std::string v;
    if (is_string_dataset(f, p)) {
      v = read_string(f, p);
    } else {
      for (auto d : dims_of(f, p)) v += std::to_string(d) + "x";
      v += ":";
      // json prints the shortest text that reads back as the same double (NaN as null)
      for (double d : read_doubles(f, p)) v += json(d).dump() + " ";
    }
    out[p] = v;
  }
  return out;
}
}  // namespace

// a run killed in a checkpoint write and resumed holds the values of the run never stopped
TEST_F(KnownRun, AResumedRunReadsBackTheSameValues) {
  const std::vector<std::string> args = {
      "run",  at("m.json"), "--out",  at("r.h5"), "--checkpoint-every",
      "0.01", "--resume",   "--quiet"};
  // checkpoints at 0.01, 0.02, 0.03 s ...: killed inside the third, the second is whole
  const int st = run_cli(args, {"BEDLOAD_FAULT_KILL_IN_CHECKPOINT=3"});
  ASSERT_TRUE(WIFSIGNALED(st) && WTERMSIG(st) == SIGKILL) << "status " << st;
  ASSERT_FALSE(fs::exists(at("r.h5"))) << "a killed run has no final file";
  ASSERT_EQ(exit_code(run_cli(args)), 0);
  const json sum = json::parse(slurp(at("r.summary.json")));
  EXPECT_EQ(sum["provenance"]["resumed_from_step"], 2 * steps_of(0.01)) << "it did not resume";
  {
    H5File f(at("r.h5"));
    ASSERT_GE(f.id, 0);
    EXPECT_EQ(read_int64s(f, "/provenance/timing/resumed_from_step"),
              std::vector<long long>{2 * steps_of(0.01)});
  }
  const auto a = contents(at("a.h5")), r = contents(at("r.h5"));
  EXPECT_GT(a.size(), 60u);
  EXPECT_EQ(a.size(), r.size());
  for (const auto& [path, value] : a) {
    ASSERT_TRUE(r.count(path)) << path << ": not in the resumed run's file";
    EXPECT_EQ(r.at(path), value) << path;
  }
  // and the XDMF index beside each differs only in the file name it points at
  std::string xa = slurp(at("a.xmf")), xr = slurp(at("r.xmf"));
  xa = std::regex_replace(xa, std::regex(R"(a\.h5)"), "F");
  xr = std::regex_replace(xr, std::regex(R"(r\.h5)"), "F");
  EXPECT_EQ(xa, xr);
}

// The summary's standard error against the scatter it stands for. One bed (one seed) run for
// 32 s after its transient: the means of its 16 stretches of 2 s (20 windows, several times the
// flux's correlation time of about 0.5 s) are nearly independent, so their scatter over sqrt(16)
// is the error of the run's mean, computed here from the series text without the engine's
// estimator. Measured (AMD EPYC Zen 5, 2026-12-24): 0.95 for Q_s, 0.73 for Phi_E, 0.90 for C.
// A factor 2 either way fails: an error taken from uncorrelated windows (about half the truth
// for Q_s here) or one that forgets 1/sqrt(n). The runs' scatter between beds (seeds) is another
// matter: it is larger than any one run's error (doc/tests.md).
TEST(SummaryErrors, TheRunsErrorIsTheScatterOfItsIndependentStretches) {
  Scratch s("errors");
  std::ofstream(s / "m.json") << json{
      {"box.length_x", 0.6},
      {"box.width_y", 0.6},
      {"sediment.sigma", 0.3},
      {"flow.shields", 0.15},
      {"time.dt", 1e-5},
      {"time.duration", 33.0},
      {"time.transient", 1.0},
      {"output.window", 0.1},
      {"output.snapshot_interval", 0},
      {"output.progress", false},
      {"seed", 3}}.dump();
  ASSERT_EQ(exit_code(run_cli({"run", s / "m.json", "--out", s / "e.h5", "--quiet"})), 0);
  const json sum = json::parse(slurp(s / "e.summary.json"));
  std::istringstream series(slurp(s / "e.series.dat"));
  // columns: t_end q_s phi_e bed_friction pair_dissipation impact_rate cover ...
  std::vector<std::vector<double>> after(3);
  for (std::string line; std::getline(series, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::vector<double> v;
    for (double x; row >> x;) v.push_back(x);
    ASSERT_GE(v.size(), 7u);
    if (v[0] > 1.0 + 1e-9)
      after[0].push_back(v[1]), after[1].push_back(v[2]), after[2].push_back(v[6]);
  }
  ASSERT_EQ(after[0].size(), 320u);
  const char* names[] = {"Q_s", "Phi_E", "cover"};
  for (int q = 0; q < 3; ++q) {
    std::vector<double> means;
    for (size_t k = 0; k < 16; ++k) {
      double m = 0;
      for (size_t i = 20 * k; i < 20 * (k + 1); ++i) m += after[q][i];
      means.push_back(m / 20);
    }
    double mean = 0, var = 0;
    for (double m : means) mean += m / 16;
    for (double m : means) var += (m - mean) * (m - mean) / 15;
    const double scatter = std::sqrt(var / 16), claimed = sum[names[q]]["stderr"].get<double>();
    EXPECT_NEAR(sum[names[q]]["mean"].get<double>(), mean, 1e-9 * std::fabs(mean) + 1e-12)
        << names[q] << ": the summary's mean is the stretches' mean";
    EXPECT_GT(claimed, 0.5 * scatter)
        << names[q] << ": error " << claimed << ", scatter " << scatter;
    EXPECT_LT(claimed, 2.0 * scatter)
        << names[q] << ": error " << claimed << ", scatter " << scatter;
  }
}
