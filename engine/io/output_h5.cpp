// HDF5 through its C API, with small RAII handles.
#include "io/output_h5.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "core/window_series.hpp"
#include "io/h5_file.hpp"

namespace bedload {

using nlohmann::json;
using namespace h5;

namespace {

// a time series as an H5MD element: {step?, time, value} with a unit attribute
void series(hid_t parent, const std::string& name, const std::vector<double>& t,
            const std::vector<double>& v, const std::string& unit) {
  Handle g = group(parent, name);
  doubles(g, "time", t);
  doubles(g, "value", v);
  attr_string(g, "unit", unit);
}

void frames(hid_t parent, const std::string& name, const Snapshots& s, const std::vector<double>& v,
            hsize_t n, const std::string& unit) {
  Handle g = group(parent, name);
  int64s(g, "step", s.step);
  doubles(g, "time", s.time);
  doubles(g, "value", v, {s.step.size(), n, 3});
  attr_string(g, "unit", unit);
}

}  // namespace

// The wall-clock fields of a summary or a provenance record, which differ
// between two runs of the same manifest, seed and build.
const std::vector<std::string>& timing_keys() {
  static const std::vector<std::string> k = {"wall_s", "ns_per_particle_step", "started_utc",
                                             "finished_utc", "resumed_from_step"};
  return k;
}

nlohmann::json without_timing(nlohmann::json j) {
  for (const auto& k : timing_keys()) j.erase(k);
  if (j.contains("provenance") && j["provenance"].is_object())
    for (const auto& k : timing_keys()) j["provenance"].erase(k);
  return j;
}

namespace {

// /provenance/timing: the wall-clock fields, each in a dataset of fixed size,
// so that two files of the same run differ only in those datasets' bytes
void timing_group(hid_t prov, const json& provenance, const json& summary) {
  Handle g = group(prov, "timing");
  fixed_text(g, "started_utc", provenance.value("started_utc", ""), 24);
  fixed_text(g, "finished_utc", provenance.value("finished_utc", ""), 24);
  doubles(g, "wall_s", {summary.value("wall_s", 0.0)});
  doubles(g, "ns_per_particle_step", {summary.value("ns_per_particle_step", 0.0)});
  int64s(g, "resumed_from_step", {provenance.value("resumed_from_step", -1LL)});
  attr_string(g, "note",
              "wall-clock values: the only bytes that differ between two runs of one manifest, "
              "seed and build");
}

void write_contents(hid_t file, const RunResult& r, const OutputMeta& meta) {
  const Params& p = r.model.p;
  {
    Handle h5md = group(file, "h5md");
    attr_ints(h5md, "version", {1, 1});
    Handle creator = group(h5md, "creator");
    attr_string(creator, "name", "bedload");
    attr_string(creator, "version", meta.provenance.value("version", "?"));
    Handle author = group(h5md, "author");
    attr_string(author, "name", meta.provenance.value("user", "unknown"));
  }
  {
    Handle par = group(file, "parameters");
    text(par, "manifest", meta.manifest_text);
    text(par, "resolved", meta.resolved.dump(2));
    text(par, "derived", derived_json(p, r.model.d).dump(2));
    for (auto it = meta.resolved.begin(); it != meta.resolved.end(); ++it) {
      if (it.value().is_number())
        attr_doubles(par, it.key(), {it.value().get<double>()});
      else if (it.value().is_boolean())
        attr_doubles(par, it.key(), {it.value().get<bool>() ? 1.0 : 0.0});
      else if (it.value().is_string())
        attr_string(par, it.key(), it.value().get<std::string>());
    }
  }
  {
    Handle prov = group(file, "provenance");
    const json untimed_prov = without_timing(meta.provenance);
    text(prov, "json", untimed_prov.dump(2));
    timing_group(prov, meta.provenance, r.summary);
    for (auto it = untimed_prov.begin(); it != untimed_prov.end(); ++it)
      attr_string(prov, it.key(),
                  it.value().is_string() ? it.value().get<std::string>() : it.value().dump());
  }
  {
    Handle particles = group(file, "particles");
    Handle peb = group(particles, "pebbles");
    {
      Handle box = group(peb, "box");
      attr_ints(box, "dimension", {3});
      attr_string(box, "boundary", "periodic periodic none");
      attr_doubles(box, "edges", {p.box_x, p.box_y, p.box_z});
    }
    attr_doubles(peb, "radius", {p.radius});
    doubles(
        peb, "radius",
        std::vector<double>(static_cast<size_t>(r.state.peb.n), p.radius));  // per pebble (XDMF)
    const hsize_t n = static_cast<hsize_t>(r.state.peb.n);
    frames(peb, "position", r.snapshots, r.snapshots.position, n, "m");
    frames(peb, "velocity", r.snapshots, r.snapshots.velocity, n, "m/s");
    frames(peb, "angular_velocity", r.snapshots, r.snapshots.angular_velocity, n, "rad/s");
    Handle bed = group(particles, "bedrock");
    std::vector<double> pos;
    for (int k = 0; k < r.state.bed.n; ++k)
      pos.insert(pos.end(), {r.state.bed.x[k], r.state.bed.y[k], r.state.bed.z[k]});
    doubles(bed, "position", pos, {static_cast<hsize_t>(r.state.bed.n), 3});
    attr_doubles(bed, "radius", {p.radius});
    doubles(bed, "radius", std::vector<double>(static_cast<size_t>(r.state.bed.n), p.radius));
    attr_string(bed, "note", "fixed roughness spheres glued to the plane z = 0");
  }
  {
    Handle obs = group(file, "observables");
    const WindowSeries& w = r.recorder.series;
    const std::vector<SeriesEntry>& all = window_series();
    for (size_t k = 0; k < all.size(); ++k)
      series(obs, all[k].h5_name, w.t_end, w.values[k], all[k].unit);
    if (!w.fluid_u.empty() &&
        !w.t_end.empty()) {  // the momentum balance's column at each window's end
      Handle col = group(obs, "fluid_column");
      const hsize_t windows = w.t_end.size(), slices = w.fluid_u.size() / windows;
      doubles(col, "time", w.t_end);
      doubles(col, "u", w.fluid_u, {windows, slices});
      doubles(col, "stress", w.fluid_stress, {windows, slices + 1});
      attr_string(col, "note",
                  "u (m/s) at the slice centres (k + 0.5) slice, stress (Pa) at the faces k slice, "
                  "k = 0..slices, at the end of each window (rows: time)");
    }
    attr_doubles(obs, "window_s", {p.window});
    attr_string(obs, "note", "each value covers the window (time - window_s, time]");
    const Profiles& pr = r.recorder.profiles;
    Handle prof = group(obs, "profiles");
    const double ns = std::max(1L, pr.samples);
    const double slab = p.box_x * p.box_y * r.model.d.slice;
    std::vector<double> phi(pr.z.size()), vf(pr.z.size()), vp(pr.z.size());
    for (size_t k = 0; k < pr.z.size(); ++k) {
      phi[k] = pr.volume_sum[k] / (ns * slab);
      vf[k] = pr.v_fluid[k] / ns;
      vp[k] = pr.volume_sum[k] > 0 ? pr.vx_volume_sum[k] / pr.volume_sum[k] : std::nan("");
    }
    doubles(prof, "z", pr.z);
    doubles(prof, "phi_mobile", phi);
    doubles(prof, "phi_fixed", pr.phi_fixed);
    doubles(prof, "v_fluid", vf);
    doubles(prof, "v_pebble", vp);
    if (!pr.fluid_u.empty()) {  // the momentum balance's fluid column
      std::vector<double> u(pr.z.size()), drag(pr.z.size()), tau(pr.fluid_stress.size());
      for (size_t k = 0; k < pr.z.size(); ++k)
        u[k] = pr.fluid_u[k] / ns, drag[k] = pr.fluid_drag[k] / ns;
      for (size_t k = 0; k < tau.size(); ++k) tau[k] = pr.fluid_stress[k] / ns;
      doubles(prof, "u_fluid", u);
      doubles(prof, "fluid_stress_at_faces", tau);
      doubles(prof, "fluid_drag", drag);
      attr_string(prof, "fluid_note",
                  "u_fluid (m/s) at slice centres; fluid_stress_at_faces (Pa) at z = k slice, k = "
                  "0..slices; "
                  "fluid_drag (N/m^3): the momentum the pebbles took from each slice");
    }
    attr_doubles(prof, "samples", {static_cast<double>(pr.samples)});
    attr_string(prof, "note",
                "time means after the transient; v_pebble is volume-weighted, NaN where no pebble");
  }
  {
    Handle sum = group(file, "summary");
    json untimed = without_timing(r.summary);
    untimed.erase(
        "output_h5");  // the file's own name: a copy or a rename must not change its bytes
    text(sum, "json", untimed.dump(2));
    attr_string(sum, "note",
                "the run's summary without its wall-clock fields (those are in /provenance/timing) "
                "and its own file name");
  }
}

}  // namespace

void write_run_h5(const std::string& path, const RunResult& r, const OutputMeta& meta) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // we report errors ourselves
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  Handle fcpl = untimed(H5P_FILE_CREATE);
  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("cannot write " + path + ": HDF5 cannot create " + tmp);
  try {
    write_contents(file, r, meta);
    if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error("HDF5: cannot flush " + tmp);
  } catch (const std::exception& e) {
    H5Fclose(file);
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path +
                             " (disk full or file-size limit?): " + e.what());
  }
  // the close writes the last metadata: a failure here is a failed write too
  if (H5Fclose(file) < 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path + ": HDF5 could not close " + tmp +
                             " (disk full?)");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
  }
}

}  // namespace bedload
