// bedload: the command-line front end. Parse, validate, run, write.
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "run/bench_scene.hpp"
#include "cli/kernel_dispatch.hpp"
#include "core/atomic_file.hpp"
#include "core/isa.hpp"
#include "core/utc_time.hpp"
#include "io/input_h5.hpp"
#include "io/output_h5.hpp"
#include "io/output_xdmf.hpp"
#include "io/series_text.hpp"
#include "run/checkpoint.hpp"
#include "run/reference_scenes.hpp"
#include "run/run.hpp"
#include "setup/error_budget.hpp"
#include "setup/manifest.hpp"
#include "setup/physics_stamp.hpp"
#include "setup/study.hpp"
#include "version.hpp"

using namespace bedload;
using nlohmann::json;

namespace {

// The one piece of global state: a signal handler can only reach a global.
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

const char* kUsage = R"(bedload - DEM of pebbles carried by a turbulent flow over rough bedrock
(Aubert, Langlois & Allemand 2016, doi:10.5194/esurf-4-327-2016;
the model as implemented: doc/model.md)

usage:
  bedload run MANIFEST.json [--out FILE.h5] [--summary FILE.json] [--set key=value ...] [--quiet]
              [--resume] [--checkpoint-every S]
  bedload validate MANIFEST.json [--set key=value ...]
  bedload info MANIFEST.json [--set key=value ...] [--json]
  bedload keys [--markdown | --fuzz-dict | --splice FILE.md]
  bedload bench MANIFEST.json [--settle S] [--steps N] [--tile N] [--lammps-dir DIR]
                [--set key=value ...]
  bedload expand STUDY.json --out-dir DIR [--name NAME] [--set key=value ...]
  bedload plan STUDY.json [--set key=value ...] [--ns NS] [--error-model FILE]
  bedload fingerprints [--set key=value ...]
  bedload summary RUN.h5
  bedload frame RUN.h5 [--frame K | --bedrock]
  bedload --help | --version

run       simulate and write FILE.h5 (default: MANIFEST with .h5) and a summary
          (default: FILE with .summary.json); progress goes to stderr. Every S
          simulated seconds (default 1; 0: only on SIGINT/SIGTERM) the whole state
          goes to FILE.h5.checkpoint; --resume continues from it, bit for bit as
          if never stopped (a checkpoint of another manifest or engine is set
          aside with a message and the run starts afresh). An interrupted run
          writes FILE.partial.h5 and its summary, never the final names
validate  check the manifest only; exit 0, or 2 with a message naming the key
info      print the derived quantities (N, N_b, m, U*, Gamma, T_coll, e, dt/T_coll, steps)
keys      list every manifest key with its default, allowed range, unit and source;
          --markdown as a table, --fuzz-dict as the fuzzer's dictionary, --splice
          writes the table into FILE.md between <!-- keys:begin --> and <!-- keys:end -->
bench     settle the scene for S s, time N steps (median of 3), print JSON; with
          --tile N time an N x N periodic copy of the settled box instead (scaling
          in N); --lammps-dir also writes the settled state for LAMMPS (make bench)
plan      the compute a study costs: runs, simulated seconds, particle-steps and
          core-hours at NS ns per particle-step (default 20, about this engine
          on one core of a 2024 server; adaptive runs may stop sooner), then the
          expected error of each point's mean and the time step's bias from the
          measured error model (default reference_data/error_model.json where it is;
          doc/numerics.md, The error budget)
fingerprints  run the reference scenes and print their fingerprints, as
          reference_data/physics_fingerprints.txt holds them (the physics stamp is
          their hash with the key table's); --set changes every scene
summary   print the summary a run file holds (without its wall-clock fields)
frame     print snapshot K of a run file (default -1, the last) as columns
          x y z vx vy vz wx wy wz, one pebble a row; --bedrock: the roughness
          spheres' centres x y z (for plots of a scene)
expand    turn a study (base manifest + swept keys) into DIR/runs/pNNNN.json and
          DIR/points.mk for make (see pipeline/README.md)

exit codes: 0 ok, 1 runtime error, 2 bad usage or manifest, 3 numerical blow-up,
            4 interrupted (checkpoint and partial results written; rerun with --resume)
)";

struct Cli {
  std::string command, manifest, out, summary, out_dir, name;
  std::vector<std::string> sets;
  bool quiet = false, as_json = false, markdown = false, resume = false, splice = false,
       fuzz_dict = false;
  double checkpoint_every = 1.0;
  double ns_per_particle_step = 20.0;
  double settle = 1.0;
  long long steps = 20000;
  int tile = 1;
  long long frame = -1;
  bool bedrock = false;
  std::string lammps_dir;
  std::string error_model = "reference_data/error_model.json";
  bool error_model_given = false;
};

Cli parse(int argc, char** argv) {
  Cli c;
  std::vector<std::string> a(argv + 1, argv + argc);
  if (a.empty()) throw ManifestError("no command given (see bedload --help)");
  c.command = a[0];
  for (size_t i = 1; i < a.size(); ++i) {
    auto value = [&](const char* flag) {
      if (i + 1 >= a.size()) throw ManifestError(std::string(flag) + " needs a value");
      return a[++i];
    };
    if (a[i] == "--out")
      c.out = value("--out");
    else if (a[i] == "--summary")
      c.summary = value("--summary");
    else if (a[i] == "--set")
      c.sets.push_back(value("--set"));
    else if (a[i].rfind("--set=", 0) == 0)
      c.sets.push_back(a[i].substr(6));
    else if (a[i] == "--quiet")
      c.quiet = true;
    else if (a[i] == "--resume")
      c.resume = true;
    else if (a[i] == "--checkpoint-every") {
      const std::string v = value("--checkpoint-every");
      char* end = nullptr;
      c.checkpoint_every = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(c.checkpoint_every >= 0) ||
          c.checkpoint_every > 1e6)
        throw ManifestError(
            "--checkpoint-every must be a number of simulated seconds in [0, 1e6], got '" + v +
            "'");
    } else if (a[i] == "--out-dir")
      c.out_dir = value("--out-dir");
    else if (a[i] == "--name")
      c.name = value("--name");
    else if (a[i] == "--settle")
      c.settle = std::stod(value("--settle"));
    else if (a[i] == "--steps")
      c.steps = std::stoll(value("--steps"));
    else if (a[i] == "--lammps-dir")
      c.lammps_dir = value("--lammps-dir");
    else if (a[i] == "--error-model") {
      c.error_model = value("--error-model");
      c.error_model_given = true;
    }
    else if (a[i] == "--tile") {
      c.tile = std::stoi(value("--tile"));
      if (c.tile < 1 || c.tile > 100)
        throw ManifestError("--tile must be in [1, 100], got " + std::to_string(c.tile));
    } else if (a[i] == "--json")
      c.as_json = true;
    else if (a[i] == "--bedrock")
      c.bedrock = true;
    else if (a[i] == "--ns") {
      const std::string v = value("--ns");
      char* end = nullptr;
      c.ns_per_particle_step = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(c.ns_per_particle_step > 0) ||
          c.ns_per_particle_step > 1e6)
        throw ManifestError("--ns must be a positive number of ns per particle-step, got '" + v +
                            "'");
    } else if (a[i] == "--frame") {
      const std::string v = value("--frame");
      char* end = nullptr;
      c.frame = std::strtoll(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != '\0')
        throw ManifestError("--frame must be an integer, got '" + v + "'");
    } else if (a[i] == "--markdown")
      c.markdown = true;
    else if (a[i] == "--splice")
      c.splice = true;
    else if (a[i] == "--fuzz-dict")
      c.fuzz_dict = true;
    else if (!a[i].empty() && a[i][0] == '-')
      throw ManifestError("unknown option " + a[i]);
    else if (c.manifest.empty())
      c.manifest = a[i];
    else
      throw ManifestError("unexpected argument " + a[i]);
  }
  return c;
}

std::string replace_extension(const std::string& path, const std::string& ext) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash))
    return path.substr(0, dot) + ext;
  return path + ext;
}

struct Loaded {
  std::string text;
  json resolved;
  Params params;
  Derived derived;
};

Loaded load(const Cli& c) {
  if (c.manifest.empty()) throw ManifestError("no manifest given (see bedload --help)");
  Loaded l;
  json input = load_json_file(c.manifest);
  for (const auto& s : c.sets) apply_override(input, s);
  l.text = read_whole_file(c.manifest);
  l.resolved = resolve_manifest(input, c.manifest);
  l.params = params_from_resolved(l.resolved, c.manifest);
  l.derived = derive(l.params);
  check_consistency(l.params, l.derived, c.manifest);
  return l;
}

json provenance(const Cli& c, const Params& p) {
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  const char* user = std::getenv("USER");
  std::string sets;
  for (const auto& s : c.sets) sets += (sets.empty() ? "" : " ") + s;
  return {{"program", "bedload"},
          {"version", BEDLOAD_VERSION},
          {"git_describe", BEDLOAD_GIT_DESCRIBE},
          {"physics", physics_stamp()},
          {"compiler", __VERSION__},
          {"isa", compiled_isa()},
          {"host", host},
          {"user", user ? user : "unknown"},
          {"started_utc", utc_now_iso()},
          {"manifest_path", c.manifest},
          {"overrides", sets},
          {"seed", p.seed}};
}

void write_json_atomic(const std::string& path, const json& j) {
  write_file_atomic(path, j.dump(2) + "\n");
}

void print_info(const Loaded& l, bool as_json) {
  const json d = derived_json(l.params, l.derived);
  if (as_json) {
    std::cout << d.dump(2) << "\n";
    return;
  }
  const Params& p = l.params;
  const Derived& v = l.derived;
  std::printf("pebbles N            %d  (sigma = %.4f)\n", v.n_pebbles,
              d["sigma_actual"].get<double>());
  std::printf("roughness spheres    %d  (chi = %.4f, centres at z = %.4g m)\n", v.n_bedrock,
              d["chi_actual"].get<double>(), v.z_roughness);
  std::printf("pebble mass m        %.6g kg   inertia %.6g kg m^2\n", v.mass, v.inertia);
  std::printf("immersed weight      %.6g N\n", v.weight);
  std::printf("Shields Theta        %.6g  ->  U* = %.6g m/s  (z0 = %.4g m, slice %.4g m)\n",
              p.shields, v.u_star, v.z0, v.slice);
  if (p.stress_scale != 1)
    std::printf("flow.stress_scale    %.6g  (the flow acts at Theta = %.6g)\n", p.stress_scale,
                flow_shields(p));
  std::printf("damping mode         %s   (k = %.4g N/m)\n", damping_mode_name(p.damping_mode),
              p.stiffness);
  std::printf("%-22s %10s %12s %10s %12s %10s\n", "contact type", "m* (kg)", "Gamma (kg/s)", "e",
              "T_coll (s)", "dt/T_coll");
  auto row = [&](const char* name, const ContactType& c) {
    std::printf("%-22s %10.5g %12.6g %10.5f %12.5g %10.4g\n", name, c.mass_eff, c.gamma,
                c.restitution, c.duration, p.dt / c.duration);
  };
  row("pebble-pebble", v.pebble_pebble);
  row("pebble-sphere", v.pebble_sphere);
  row("pebble-plane", v.pebble_plane);
  std::printf(
      "time step dt         %.4g s  (stability bound %.4g s; %.1f steps per shortest contact)\n",
      p.dt, stable_dt_bound(p, v), v.steps_per_collision);
  std::printf("steps                %lld  (%.4g s simulated, transient %.4g s)\n", v.n_steps,
              p.duration, p.transient);
}

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
}

// Fails now, not after hours of simulation, when an output cannot be written:
// creates and removes a file beside each output, and compares the free space
// with the size the snapshots will take.
void check_outputs_writable(const std::vector<std::string>& paths, double bytes_needed) {
  for (const auto& path : paths) {
    const std::string dir = directory_of(path);
    struct stat st;
    if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
      throw std::runtime_error("cannot write " + path + ": directory " + dir + " does not exist");
    const std::string probe = path + ".probe." + std::to_string(getpid());
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    ::close(fd);
    std::remove(probe.c_str());
    struct statvfs fs;
    if (::statvfs(dir.c_str(), &fs) == 0) {
      const double free_bytes = static_cast<double>(fs.f_bavail) * fs.f_frsize;
      if (free_bytes < bytes_needed) {
        char msg[256];
        std::snprintf(
            msg, sizeof msg,
            "not enough disk space for %s: the run needs about %.3g MB, %s has %.3g MB free",
            path.c_str(), bytes_needed / 1e6, dir.c_str(), free_bytes / 1e6);
        throw std::runtime_error(msg);
      }
    }
  }
}

// FILE.h5 -> FILE.partial.h5 (an interrupted run's outputs)
std::string partial_name(const std::string& path, const std::string& ext) {
  return replace_extension(path, ".partial" + ext);
}

// FILE.summary.json -> FILE.partial.summary.json
std::string partial_summary_name(const std::string& path) {
  const std::string tail = ".summary.json";
  if (path.size() > tail.size() && path.compare(path.size() - tail.size(), tail.size(), tail) == 0)
    return path.substr(0, path.size() - tail.size()) + ".partial" + tail;
  return partial_name(path, ".json");
}

int run_command(const Cli& c) {
  Loaded l = load(c);
  const std::string out = c.out.empty() ? replace_extension(c.manifest, ".h5") : c.out;
  const std::string summary_path =
      c.summary.empty() ? replace_extension(out, ".summary.json") : c.summary;
  Params p = l.params;
  if (c.quiet) p.progress = false;
  const json prov = provenance(c, p);
  const std::string series_stem = replace_extension(out, "");
  {
    // snapshots (position, velocity, spin) plus the checkpoint, with room to spare
    const double frames = 2 + (p.snapshot_interval > 0 ? p.duration / p.snapshot_interval : 0);
    const double snapshot_bytes = frames * l.derived.n_pebbles * 9 * 8;
    check_outputs_writable({out, summary_path, series_stem + ".series.dat"},
                           2.5 * snapshot_bytes + 4e6);
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGXFSZ, SIG_IGN);  // a file-size limit: the write fails with EFBIG and we say so
  RunOptions opt;
  opt.stop = &g_stop;
  opt.checkpoint_path = out + ".checkpoint";
  opt.checkpoint_interval = c.checkpoint_every;
  opt.identity = {physics_stamp(), text_hash(l.resolved.dump())};
  opt.resume = c.resume;
  if (const char* k = std::getenv("BEDLOAD_FAULT_KILL_IN_CHECKPOINT"))
    opt.kill_in_checkpoint = std::atoi(k);

  if (p.progress)
    std::fprintf(stderr, "bedload: %d pebbles, %d roughness spheres, %lld steps -> %s\n",
                 l.derived.n_pebbles, l.derived.n_bedrock, l.derived.n_steps, out.c_str());
  RunResult r = run_simulation(p, opt);
  json prov_done = prov;
  prov_done["wall_s"] = r.wall_seconds;
  prov_done["finished_utc"] = utc_now_iso();
  prov_done["resumed_from_step"] = r.resumed_from_step;
  json summary = r.summary;
  summary["parameters"] = l.resolved;
  summary["derived"] = derived_json(p, l.derived);
  summary["provenance"] = prov_done;
  // an interrupted run never takes the final names: make would take it for done
  const bool interrupted = r.status == "interrupted";
  const std::string h5_path = interrupted ? partial_name(out, ".h5") : out;
  const std::string sum_path = interrupted ? partial_summary_name(summary_path) : summary_path;
  const std::string series_path = interrupted ? series_stem + ".partial" : series_stem;
  summary["output_h5"] = h5_path;
  r.summary = summary;
  // The summary is what make waits for: it is written last, so a run killed
  // between two outputs has no summary and make runs it again (it resumes
  // from its checkpoint, which is removed only after the summary).
  // BEDLOAD_FAULT_KILL_AFTER=h5|xmf|series: fault injection for that test.
  const char* kill_after = std::getenv("BEDLOAD_FAULT_KILL_AFTER");
  auto written = [&](const char* what) {
    if (kill_after && std::strcmp(kill_after, what) == 0) std::raise(SIGKILL);
  };
  write_run_h5(h5_path, r, {l.text, l.resolved, prov_done});
  written("h5");
  // ParaView: RUN.xmf beside RUN.h5, pointing at it by name
  write_run_xdmf(replace_extension(h5_path, ".xmf"), r,
                 h5_path.substr(h5_path.find_last_of('/') + 1));
  written("xmf");
  write_series_text(series_path, r,
                    "bedload " + std::string(BEDLOAD_VERSION) + " (" + BEDLOAD_GIT_DESCRIBE + ") " +
                        c.manifest + " seed " + std::to_string(p.seed));
  written("series");
  write_json_atomic(sum_path, summary);
  if (interrupted) {
    std::fprintf(
        stderr, "bedload: interrupted at t = %.3f s; partial results in %s; %s\n", r.state.time,
        h5_path.c_str(),
        r.checkpoints_written ? "rerun with --resume to continue" : "no checkpoint written");
  } else {
    // the run is whole: its checkpoint and any earlier partial results are stale
    remove_checkpoint(opt.checkpoint_path);
    for (const std::string& f :
         {partial_name(out, ".h5"), partial_name(out, ".xmf"), partial_summary_name(summary_path),
          series_stem + ".partial.series.dat", series_stem + ".partial.profiles.dat"})
      std::remove(f.c_str());
  }
  if (p.progress || r.status != "completed") {
    const json& s = r.summary;
    std::fprintf(stderr,
                 "bedload: %s in %.1f s (%.1f ns per particle-step); Q_s = %.4g +- %.2g kg/(m s), "
                 "Phi_E = %.4g +- %.2g W/m^2, C = %.3g +- %.2g\n",
                 r.status.c_str(), r.wall_seconds, r.ns_per_particle_step,
                 s["Q_s"]["mean"].get<double>(), s["Q_s"]["stderr"].get<double>(),
                 s["Phi_E"]["mean"].get<double>(), s["Phi_E"]["stderr"].get<double>(),
                 s["cover"]["mean"].get<double>(), s["cover"]["stderr"].get<double>());
  }
  if (r.status.rfind("failed", 0) == 0) return 3;
  if (r.status == "interrupted") return 4;
  return 0;
}

}  // namespace

namespace {
int run_main(int argc, char** argv) {
  try {
    if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ||
                      std::string(argv[1]) == "help")) {
      std::cout << kUsage;
      return 0;
    }
    if (argc >= 2 && std::string(argv[1]) == "--version") {
      std::cout << "bedload " << BEDLOAD_VERSION << " (" << BEDLOAD_GIT_DESCRIBE << ", physics "
                << physics_stamp() << ", kernel " << compiled_isa() << ")\n";
      return 0;
    }
    const Cli c = parse(argc, argv);
    if (c.command == "run") return run_command(c);
    if (c.command == "validate") {
      const Loaded l = load(c);
      std::cout << c.manifest << ": ok (" << l.derived.n_pebbles << " pebbles, "
                << l.derived.n_steps << " steps)\n";
      return 0;
    }
    if (c.command == "info") {
      print_info(load(c), c.as_json);
      return 0;
    }
    if (c.command == "summary" || c.command == "frame") {
      if (c.manifest.empty()) throw ManifestError(c.command + " needs a run file RUN.h5");
      if (c.command == "summary") {
        std::cout << read_h5_text(c.manifest, "/summary/json") << "\n";
      } else if (c.bedrock) {
        const auto b = read_h5_bedrock(c.manifest);
        std::printf("# %s: %zu roughness spheres\n# x y z (m)\n", c.manifest.c_str(), b.size() / 3);
        for (size_t i = 0; i + 2 < b.size(); i += 3)
          std::printf("%.9g %.9g %.9g\n", b[i], b[i + 1], b[i + 2]);
      } else {
        const Frame f = read_h5_frame(c.manifest, c.frame);
        const long long index = c.frame < 0 ? f.frames + c.frame : c.frame;  // -1: the last
        std::printf("# %s: frame %lld of %d (0-based), step %lld, t = %.9g s, %zu pebbles\n",
                    c.manifest.c_str(), index, f.frames, f.step, f.time, f.position.size() / 3);
        std::printf("# x y z (m)  vx vy vz (m/s)  wx wy wz (rad/s)\n");
        for (size_t i = 0; i + 2 < f.position.size(); i += 3)
          std::printf("%.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", f.position[i],
                      f.position[i + 1], f.position[i + 2], f.velocity[i], f.velocity[i + 1],
                      f.velocity[i + 2], f.angular_velocity[i], f.angular_velocity[i + 1],
                      f.angular_velocity[i + 2]);
      }
      return 0;
    }
    if (c.command == "plan") {
      if (c.manifest.empty()) throw ManifestError("plan needs STUDY.json");
      const auto points = expand_study(load_json_file(c.manifest), c.manifest, c.sets);
      double sim = 0, particle_steps = 0, longest = 0;
      for (const auto& pt : points) {
        const Params p =
            params_from_resolved(resolve_manifest(pt.manifest, c.manifest), c.manifest);
        const Derived d = derive(p);
        sim += p.duration;
        const double ps = double(d.n_steps) * d.n_pebbles;
        particle_steps += ps;
        longest = std::max(longest, ps);
      }
      const double core_h = particle_steps * c.ns_per_particle_step * 1e-9 / 3600;
      std::printf(
          "%s: %zu runs, %.0f s simulated, %.3g particle-steps; at %.3g ns per particle-step "
          "%.2f core-hours (longest run %.2f h)\n",
          c.manifest.c_str(), points.size(), sim, particle_steps, c.ns_per_particle_step, core_h,
          longest * c.ns_per_particle_step * 1e-9 / 3600);
      // the expected errors, from the measured model (a given model must be readable; the
      // default one is read where it is, from the repository's root)
      if (c.error_model_given || std::ifstream(c.error_model).good())
        std::cout << plan_errors(points, c.manifest, read_error_model(c.error_model),
                                 c.error_model);
      else
        std::cout << "  (no error model at " << c.error_model
                  << ": --error-model FILE gives the expected errors)\n";
      return 0;
    }
    if (c.command == "expand") {
      if (c.manifest.empty() || c.out_dir.empty())
        throw ManifestError("expand needs STUDY.json and --out-dir DIR");
      std::string name = c.name;
      if (name.empty()) {
        name = c.manifest.substr(c.manifest.find_last_of('/') + 1);
        name = name.substr(0, name.find('.'));
      }
      const auto points = expand_study(load_json_file(c.manifest), c.manifest, c.sets);
      write_study(points, name, c.out_dir);
      std::cout << c.manifest << ": " << points.size() << " runs -> " << c.out_dir
                << "/points.mk\n";
      return 0;
    }
    if (c.command == "bench") {
      const Loaded l = load(c);
      BenchOptions o;
      o.settle = c.settle;
      o.steps = c.steps;
      o.lammps_dir = c.lammps_dir;
      o.tile = c.tile;
      std::cout << bench_scene(l.params, o).dump() << "\n";
      return 0;
    }
    if (c.command == "fingerprints") {  // the reference scenes (run/reference_scenes.hpp)
      if (!c.manifest.empty()) throw ManifestError("fingerprints takes no manifest");
      std::cout << fingerprints_now(c.sets);
      return 0;
    }
    if (c.command == "keys") {
      if (!c.manifest.empty()) {  // --splice FILE: the key table written into FILE's block
        if (!c.splice) throw ManifestError("keys takes no file (only with --splice FILE)");
        write_file_atomic(c.manifest, splice_key_table(read_whole_file(c.manifest), c.manifest));
        std::cout << c.manifest << ": key table written\n";
      } else if (c.splice) {
        throw ManifestError("--splice needs a file: bedload keys --splice doc/manifest.md");
      } else if (c.fuzz_dict) {
        std::cout << fuzz_dictionary();
      } else {
        std::cout << (c.markdown ? keys_markdown() : keys_text());
      }
      return 0;
    }
    throw ManifestError("unknown command '" + c.command + "' (see bedload --help)");
  } catch (const ManifestError& e) {
    std::cerr << "bedload: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bedload: error: " << e.what() << "\n";
    return 1;
  }
}
}  // namespace

#ifdef BEDLOAD_KERNEL_LIBRARY
// The engine built for one instruction set, loaded by the bedload launcher (kernel_dispatch.hpp).
extern "C" int bedload_main(int argc, char** argv) { return run_main(argc, argv); }
#else
int main(int argc, char** argv) {
  require_compiled_isa();
  // the widest kernel this CPU runs, or BEDLOAD_KERNEL; this build's own code when that is it
  if (const std::optional<int> code = run_in_kernel(argc, argv)) return *code;
  return run_main(argc, argv);
}
#endif
