// The window series table (engine/core/window_series.hpp) is the one list every layer reads. A
// new summary observable takes at most four files: its Series value and entry in
// core/window_series.hpp (its names in the HDF5 file, the series text and the summary, its unit,
// its aggregation, its time mean), its value in run/observables.cpp, its test, and that test's
// line in tests/CMakeLists.txt where the test is a new file, for a value read off what the window
// already holds (its accumulators, its samples, the state at its end); a value summed over the
// window in a new accumulator also needs that field (core/state.hpp or the Recorder) and the
// checkpoint's list of fields. Nothing else names it: the
// checkpoints, the HDF5 writer, the series text, the run summary and the summaries reader go
// through the table.
//
// A test cannot add a line to the built-in table, so the toy here is added at run time
// (add_window_series, with its value in the entry's at_window_end): this file and its line in
// tests/CMakeLists.txt. The toy, the pebbles' mean height at each window's end, rides a scene
// whose every state is known (six pebbles in free fall in vacuum above roughness spheres they
// never reach, as in test_output_contents): z(t) = z0 - g t^2 / 2, integrated exactly by velocity
// Verlet up to rounding (1e-10 m). It comes out of the run's window series, its summary (time
// mean and units), its HDF5 dataset, its series-text column, a checkpoint round trip and the
// analysis' summaries reader.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/number_text.hpp"
#include "io/output_h5.hpp"
#include "io/series_text.hpp"
#include "lib/summaries.hpp"
#include "run/checkpoint.hpp"
#include "run/run.hpp"
#include "setup/manifest.hpp"

namespace fs = std::filesystem;
using namespace bedload;
using nlohmann::json;

namespace {

constexpr double kG = 9.8, kTol = 1e-10;

double mean_height(const Model&, const State& s) {
  double z = 0;
  for (int i = 0; i < s.peb.n; ++i) z += s.peb.z[i];
  return z / s.peb.n;
}

// the toy's whole entry: the one place its names, unit and aggregation are written
const SeriesEntry kToy = {"mean_height",     "mean_height_m",           "mean_height", "m", "",
                          Aggregate::at_end, SummaryReading::time_mean, &mean_height};
const size_t kToyIndex = add_window_series(kToy);  // before any run, as add_window_series asks

json manifest() {
  return json{{"fluid.density", 0.0},
              {"fluid.viscosity", 0.0},
              {"flow.shields", 0.0},
              {"flow.feedback", "none"},
              {"bedrock.chi", 0.36},
              {"bedrock.height", 0.01},
              {"sediment.count", 6},
              {"gravity", kG},
              {"box.length_x", 2.0},
              {"box.width_y", 1.0},
              {"box.height_z", 1.5},
              {"pebble.radius", 0.05},
              {"time.dt", 1e-5},
              {"time.duration", 0.05},
              {"time.transient", 0.02},
              {"output.window", 0.01},
              {"output.sample_interval", 0.0025},
              {"output.progress", false},
              {"seed", 7}};
}

struct ToyRun {
  json resolved;
  Params params;
  RunResult result;
  double z0 = 0;  // the pebbles' mean height at t = 0 (the first frame)
};

const ToyRun& toy_run() {
  static const ToyRun run = [] {
    ToyRun t;
    t.resolved = resolve_manifest(manifest(), "toy");
    t.params = params_from_resolved(t.resolved, "toy");
    t.result = run_simulation(t.params, RunOptions{});
    const std::vector<double>& first = t.result.snapshots.position;
    for (int i = 0; i < t.result.state.peb.n; ++i) t.z0 += first[3 * i + 2];
    t.z0 /= t.result.state.peb.n;
    return t;
  }();
  return run;
}

std::string scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("bedload_window_series_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

std::vector<double> read_h5_doubles(const std::string& path, const std::string& dataset) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  std::vector<double> v(static_cast<size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space), H5Dclose(d), H5Fclose(f);
  return v;
}

std::string read_h5_unit(const std::string& path, const std::string& group) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t a = H5Aopen_by_name(f, group.c_str(), "unit", H5P_DEFAULT, H5P_DEFAULT);
  const hid_t type = H5Aget_type(a);
  std::string s(H5Tget_size(type), '\0');
  H5Aread(a, type, s.data());
  H5Tclose(type), H5Aclose(a), H5Fclose(f);
  return s.substr(0, s.find('\0'));
}

}  // namespace

TEST(WindowSeries, TheBuiltInTableHasOneEntryPerSeriesAndDistinctNames) {
  ASSERT_EQ(kToyIndex, index_of(Series::count)) << "the toy comes after the built-in series";
  const std::vector<SeriesEntry>& all = window_series();
  for (size_t i = 0; i < all.size(); ++i)
    for (size_t k = i + 1; k < all.size(); ++k) {
      EXPECT_NE(std::string(all[i].h5_name), all[k].h5_name);
      EXPECT_NE(std::string(all[i].column), all[k].column);
    }
  SeriesEntry twin = kToy;
  twin.h5_name = "another_name";  // its column and key are taken
  EXPECT_THROW(add_window_series(twin), std::invalid_argument);
  SeriesEntry no_value = kToy;
  no_value.h5_name = no_value.column = no_value.summary_key = "no_value";
  no_value.at_window_end = nullptr;
  EXPECT_THROW(add_window_series(no_value), std::invalid_argument);
}

TEST(WindowSeries, AToyObservableFromOneEntryReachesEveryOutput) {
  const ToyRun& t = toy_run();
  const RunResult& r = t.result;
  ASSERT_EQ(r.status, "completed");
  const WindowSeries& w = r.recorder.series;
  const std::vector<double>& toy = w.values[kToyIndex];
  ASSERT_EQ(w.t_end.size(), 5u);
  ASSERT_EQ(toy.size(), w.t_end.size());
  double after_transient = 0;
  for (size_t i = 0; i < toy.size(); ++i) {
    EXPECT_NEAR(toy[i], t.z0 - 0.5 * kG * w.t_end[i] * w.t_end[i], kTol) << "window " << i;
    if (i >= 2) after_transient += toy[i] / 3;  // the windows ending at 0.03, 0.04, 0.05 s
  }
  // the summary: its time mean under its key, and its unit
  EXPECT_NEAR(r.summary.at("mean_height").at("mean").get<double>(), after_transient, kTol);
  EXPECT_EQ(r.summary.at("mean_height").at("windows").get<long>(), 3);
  EXPECT_EQ(r.summary.at("units").at("mean_height").get<std::string>(), "m");

  // the HDF5 file: /observables/mean_height, its values and its unit
  const std::string h5 = scratch("toy.h5");
  write_run_h5(h5, r, OutputMeta{manifest().dump(), t.resolved, json::object()});
  EXPECT_EQ(read_h5_doubles(h5, "/observables/mean_height/value"), toy);
  EXPECT_EQ(read_h5_doubles(h5, "/observables/mean_height/time"), w.t_end);
  EXPECT_EQ(read_h5_unit(h5, "/observables/mean_height"), "m");

  // the series text: the last column, named in the header, in the file's number format
  write_series_text(scratch("toy"), r, "toy");
  std::ifstream in(scratch("toy") + ".series.dat");
  std::string line, header;
  std::getline(in, line);  // provenance
  std::getline(in, header);
  EXPECT_EQ(header.substr(header.rfind(' ') + 1), "mean_height_m");
  for (size_t i = 0; std::getline(in, line); ++i) {
    ASSERT_LT(i, toy.size());
    EXPECT_EQ(line.substr(line.rfind(' ') + 1), exact_number_text(toy[i])) << "window " << i;
  }

  // the analysis' summaries reader: the toy's time mean by the table's key
  json summary = r.summary;
  summary["parameters"] = t.resolved;
  summary["derived"] = derived_json(t.params, r.model.d);
  const analysis::Run read = analysis::run_from_summary(summary, "toy");
  ASSERT_EQ(read.series_mean.size(), window_series().size());
  EXPECT_EQ(read.series_mean[kToyIndex], r.summary["mean_height"]["mean"].get<double>());
  EXPECT_EQ(read.q_s, r.summary["Q_s"]["mean"].get<double>()) << "the named fields as before";
  fs::remove_all(fs::path(h5).parent_path());
}

TEST(WindowSeries, ACheckpointCarriesTheToySeries) {
  const ToyRun& t = toy_run();
  RunResult r = t.result;
  const std::string path = scratch("toy.checkpoint");
  const RunIdentity id{"toy physics", "toy manifest"};
  write_checkpoint(path, id, CheckpointData{&r.state, &r.recorder, &r.snapshots, 0});
  RunResult back = t.result;
  back.recorder = Recorder{};
  CheckpointData d{&back.state, &back.recorder, &back.snapshots, 0};
  ASSERT_TRUE(read_checkpoint(path, id, d));
  const std::vector<std::vector<double>>& was = t.result.recorder.series.values;
  const std::vector<std::vector<double>>& is = back.recorder.series.values;
  ASSERT_EQ(is.size(), was.size());
  for (size_t k = 0; k < was.size(); ++k)  // bit for bit (the NaN of the fluid's series too)
    EXPECT_TRUE(is[k].size() == was[k].size() &&
                std::memcmp(is[k].data(), was[k].data(), was[k].size() * sizeof(double)) == 0)
        << window_series()[k].h5_name;
  EXPECT_EQ(back.recorder.series.values[kToyIndex].size(), 5u);
  fs::remove_all(fs::path(path).parent_path());
}
