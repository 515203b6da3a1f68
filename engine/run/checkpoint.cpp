// Checkpoint files (see checkpoint.hpp).
#include "run/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "core/atomic_file.hpp"
#include "core/text_hash.hpp"

namespace bedload {

namespace {

constexpr char kMagic[8] = {'B', 'E', 'D', 'C', 'K', 'P', 'T', '\n'};
constexpr std::uint32_t kFormat = 2;  // 2: the momentum budget and the fluid column

// One list of fields serves both directions: Out appends bytes, In reads them.
struct Out {
  std::string bytes;
  template <class T>
  void operator()(T& v) {
    if constexpr (std::is_arithmetic_v<T>) {
      bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
    } else {
      std::uint64_t n = v.size();
      (*this)(n);
      if (n) bytes.append(reinterpret_cast<const char*>(v.data()), n * sizeof v[0]);
    }
  }
};

struct In {
  const std::string& bytes;
  size_t at = 0;
  void take(void* dst, size_t n) {
    if (n > bytes.size() - at) throw CheckpointError("checkpoint is truncated");
    std::memcpy(dst, bytes.data() + at, n);
    at += n;
  }
  template <class T>
  void operator()(T& v) {
    if constexpr (std::is_arithmetic_v<T>) {
      take(&v, sizeof v);
    } else {
      std::uint64_t n = 0;
      (*this)(n);
      if (n > (bytes.size() - at) / sizeof(typename T::value_type))
        throw CheckpointError("checkpoint is truncated");
      v.resize(n);
      if (n) take(v.data(), n * sizeof v[0]);
    }
  }
};

// Every member of the run's state. A member added to one of these structures
// changes its size and stops the build here: add it to the list below too.
static_assert(sizeof(Pebbles) == 8 + 29 * 24, "Pebbles changed: update the checkpoint fields");
static_assert(sizeof(Bedrock) == 8 + 3 * 24, "Bedrock changed: update the checkpoint fields");
static_assert(sizeof(NeighborList) == 18 * 24 + 4 * 8,
              "NeighborList changed: update the checkpoint fields");
static_assert(sizeof(Accumulators) == 8 * 8, "Accumulators changed: update the checkpoint fields");
static_assert(sizeof(NeighborGrid) == 4 * 8 + 2 * 4 + 2 * 8 + 5 * 24,
              "NeighborGrid changed: update the checkpoint fields");
static_assert(sizeof(FlowProfile) == 8 + 8 + 2 * 24 + 6 * 8,
              "FlowProfile changed: update the checkpoint fields");
static_assert(sizeof(WindowSeries) == 4 * 24, "WindowSeries changed: update the checkpoint fields");
static_assert(sizeof(Profiles) == 10 * 24 + 8, "Profiles changed: update the checkpoint fields");
static_assert(sizeof(Recorder) ==
                  sizeof(WindowSeries) + sizeof(Profiles) + 4 * 8 + 8 + 4 * 8 + 2 * 4 + 24,
              "Recorder changed: update the checkpoint fields");
static_assert(sizeof(Snapshots) == 5 * 24, "Snapshots changed: update the checkpoint fields");
static_assert(sizeof(Eddies) == 4 * 24 + 8, "Eddies changed: update the checkpoint fields");
static_assert(sizeof(FluidColumn) == 8 + 4 * 8 + 9 * 24 + 7 * 8 + 2 * 8,
              "FluidColumn changed: update the checkpoint fields");

template <class A>
void fields(A& a, State& s) {
  Pebbles& b = s.peb;
  a(b.n);
  for (auto* v : {&b.x,  &b.y,  &b.z,  &b.vx,  &b.vy,     &b.vz,     &b.px,        &b.py, &b.pz,
                  &b.wx, &b.wy, &b.wz, &b.pwx, &b.pwy,    &b.pwz,    &b.speed,     &b.fx, &b.fy,
                  &b.fz, &b.tx, &b.ty, &b.tz,  &b.drag_x, &b.drag_c, &b.bed_weight})
    a(*v);
  a(b.on_bed), a(b.was_on_bed), a(b.bed_since), a(b.bed_counts);
  a(s.bed.n), a(s.bed.x), a(s.bed.y), a(s.bed.z);
  NeighborList& l = s.nl;
  a(l.pi), a(l.pj), a(l.psx), a(l.psy), a(l.bi), a(l.bk), a(l.bsx), a(l.bsy), a(l.drift_bound),
      a(l.builds);
  a(l.near_pi), a(l.near_pj), a(l.near_psx), a(l.near_psy), a(l.near_bi), a(l.near_bk),
      a(l.near_bsx), a(l.near_bsy), a(l.near_plane), a(l.near_room), a(l.near_room_min),
      a(l.near_builds);
  Accumulators& c = s.acc;
  a(c.momentum_x_dt), a(c.bed_damping_work), a(c.bed_friction_work), a(c.pair_damping_work),
      a(c.pair_friction_work), a(c.bed_impacts), a(c.drag_impulse), a(c.max_overlap);
  NeighborGrid& g = s.grid;
  a(g.cutoff), a(g.skin), a(g.margin), a(g.near_skin), a(g.nx), a(g.ny), a(g.cell_x), a(g.cell_y);
  a(g.bed_start), a(g.bed_index), a(g.cell_start), a(g.cell_index), a(g.cell_of);
  FlowProfile& f = s.flow;
  a(f.inv_dz), a(f.nodes), a(f.log_speed), a(f.speed), a(f.s_limit), a(f.origin), a(f.u_star),
      a(f.kappa), a(f.z0), a(f.slice);
  a(s.phi), a(s.phi_fixed), a(s.flowing), a(s.phi_moments), a(s.mask_lo), a(s.mask_hi);
  a(s.phi_drift), a(s.phi_path), a(s.phi_valid_drift), a(s.phi_valid_path), a(s.phi_band_lo),
      a(s.phi_band_hi), a(s.phi_band_path), a(s.phi_valid_band_path), a(s.phi_updates),
      a(s.phi_reach_count);
  FluidColumn& col = s.column;
  a(col.slices), a(col.deposit_steps), a(col.solve_deposits), a(col.steps_since_deposit),
      a(col.deposits);
  a(col.u), a(col.impulse), a(col.volume), a(col.response), a(col.roughness_impulse),
      a(col.phi_max_sum), a(col.phi_max_count);
  a(col.stress), a(col.drag), a(col.phi), a(col.reynolds), a(col.mixing), a(col.phi_m),
      a(col.displacement), a(col.roughness_stress), a(col.wall_u_star), a(col.solves),
      a(col.newton_iterations);
  a(s.eddies.ux), a(s.eddies.uy), a(s.eddies.uz), a(s.eddies.until), a(s.eddies.rng);
  a(s.step), a(s.time);
}

template <class A>
void fields(A& a, Recorder& r) {
  WindowSeries& w = r.series;
  a(w.t_end);
  w.values.resize(window_series().size());  // the table's series, in its order
  for (std::vector<double>& v : w.values) a(v);
  a(w.fluid_u), a(w.fluid_stress);
  Profiles& p = r.profiles;
  for (auto* v : {&p.z, &p.phi_mobile, &p.phi_fixed, &p.v_fluid, &p.v_pebble, &p.volume_sum,
                  &p.vx_volume_sum, &p.fluid_u, &p.fluid_stress, &p.fluid_drag})
    a(*v);
  a(p.samples);
  a(r.cover_sum), a(r.kinetic_sum), a(r.max_speed), a(r.bed_stress_sum), a(r.samples_in_window),
      a(r.next_window_step), a(r.next_sample_step), a(r.window_steps), a(r.sample_steps),
      a(r.cover_nx), a(r.cover_ny), a(r.covered);
}

template <class A>
void fields(A& a, Snapshots& s) {
  a(s.step), a(s.time), a(s.position), a(s.velocity), a(s.angular_velocity);
}

template <class A>
void payload(A& a, CheckpointData& d) {
  fields(a, *d.state);
  fields(a, *d.recorder);
  fields(a, *d.snapshots);
  a(d.wall_seconds);
}

void put_text(Out& o, std::string s) { o(s); }

std::string get_text(In& in) {
  std::string s;
  in(s);
  return s;
}

// Decodes one file into d; throws CheckpointError saying what is wrong.
void decode(const std::string& path, const std::string& bytes, const RunIdentity& id,
            CheckpointData& d) {
  if (bytes.size() < sizeof kMagic + 8 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw CheckpointError(path + ": not a bedload checkpoint");
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (fnv1a64(bytes.data(), bytes.size() - 8) != stored)
    throw CheckpointError(path + ": checksum mismatch (damaged or half-written)");
  const std::string body = bytes.substr(sizeof kMagic, bytes.size() - 8 - sizeof kMagic);
  In in{body};
  std::uint32_t format = 0;
  in(format);
  if (format != kFormat)
    throw CheckpointError(path + ": checkpoint format " + std::to_string(format) + ", expected " +
                          std::to_string(kFormat));
  const std::string physics = get_text(in), manifest = get_text(in);
  if (physics != id.physics)
    throw CheckpointError(path + ": written by an engine with physics " + physics +
                          ", this one has " + id.physics);
  if (manifest != id.manifest)
    throw CheckpointError(path + ": belongs to another manifest, seed or override set");
  payload(in, d);
  if (in.at != body.size()) throw CheckpointError(path + ": trailing bytes after the payload");
}

void write_all(int fd, const char* p, size_t n, const std::string& path) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      std::remove(path.c_str());
      throw std::runtime_error("cannot write checkpoint " + path + ": " + why);
    }
    p += w;
    n -= static_cast<size_t>(w);
  }
}

}  // namespace

void write_checkpoint(const std::string& path, const RunIdentity& id, const CheckpointData& data,
                      bool die_halfway) {
  Out o;
  o.bytes.append(kMagic, sizeof kMagic);
  std::uint32_t format = kFormat;
  o(format);
  put_text(o, id.physics);
  put_text(o, id.manifest);
  CheckpointData d = data;
  payload(o, d);
  std::uint64_t sum = fnv1a64(o.bytes.data(), o.bytes.size());
  o(sum);

  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0)
    throw std::runtime_error("cannot create checkpoint " + tmp + ": " + std::strerror(errno));
  const size_t half = o.bytes.size() / 2;
  write_all(fd, o.bytes.data(), half, tmp);
  if (die_halfway) std::raise(SIGKILL);  // fault injection for the kill-and-resume test
  write_all(fd, o.bytes.data() + half, o.bytes.size() - half, tmp);
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot flush checkpoint " + tmp + ": " + std::strerror(errno));
  }
  // PATH -> PATH.prev, then PATH.tmp -> PATH: a kill between the two leaves PATH.prev
  if (::access(path.c_str(), F_OK) == 0 && std::rename(path.c_str(), (path + ".prev").c_str()) != 0)
    throw std::runtime_error("cannot keep the previous checkpoint " + path + ".prev");
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

bool read_checkpoint(const std::string& path, const RunIdentity& id, CheckpointData& d) {
  std::string first_problem;
  for (const std::string& p : {path, path + ".prev"}) {
    const std::string bytes = read_whole_file(p);
    if (bytes.empty()) continue;
    try {
      decode(p, bytes, id, d);
      return true;
    } catch (const CheckpointError& e) {
      if (first_problem.empty()) first_problem = e.what();
    }
  }
  if (!first_problem.empty()) throw CheckpointError(first_problem);
  return false;
}

void remove_checkpoint(const std::string& path) {
  for (const std::string& p : {path, path + ".prev", path + ".tmp"}) std::remove(p.c_str());
}

}  // namespace bedload
