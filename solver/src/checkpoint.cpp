// Checkpoint files: a small tagged binary format ("WCBSMPM-CHECKPOINT 4").
#include "wcbsmpm/checkpoint.hpp"

#include "wcbsmpm/output.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wcbsmpm {
namespace {

// 2: particle ids (the particles are reordered); 3: half sizes (gate and wall contact); 4: wall pressure sensors
constexpr char magic[] = "WCBSMPM-CHECKPOINT 4\n";

class Writer {
 public:
  template <class T>
  void pod(const T& value) { bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T)); }
  void text(const std::string& s) {
    pod<std::uint64_t>(s.size());
    bytes_ += s;
  }
  template <class T>
  void array(const std::vector<T>& values) {
    pod<std::uint64_t>(values.size());
    bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  Reader(const std::filesystem::path& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(fmt::format("{}: cannot open the checkpoint", path.string()));
    std::ostringstream s;
    s << in.rdbuf();
    bytes_ = s.str();
    if (bytes_.compare(0, sizeof magic - 1, magic) != 0)
      throw std::runtime_error(fmt::format("{}: not a wcbsmpm checkpoint (or another version)", path.string()));
    at_ = sizeof magic - 1;
  }
  template <class T>
  T pod() {
    need(sizeof(T));
    T value;
    std::copy_n(bytes_.data() + at_, sizeof(T), reinterpret_cast<char*>(&value));
    at_ += sizeof(T);
    return value;
  }
  std::string text() {
    const auto n = pod<std::uint64_t>();
    need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  template <class T>
  std::vector<T> array() {
    const auto n = pod<std::uint64_t>();
    need(n * sizeof(T));
    std::vector<T> values(n);
    std::copy_n(bytes_.data() + at_, n * sizeof(T), reinterpret_cast<char*>(values.data()));
    at_ += n * sizeof(T);
    return values;
  }

 private:
  void need(std::size_t n) const {
    if (at_ + n > bytes_.size()) throw std::runtime_error(fmt::format("{}: truncated checkpoint", path_.string()));
  }
  std::filesystem::path path_;
  std::string bytes_;
  std::size_t at_ = 0;
};

void write_progress(Writer& w, const RunProgress& p) {
  w.text(p.case_source);
  w.text(p.case_toml);
  w.pod<std::int32_t>(p.dim);
  w.pod(p.time);
  w.pod(p.clock_error);
  w.pod(p.n_steps);
  w.pod(p.next_sample);
  w.pod(p.last_sampled_step);
  w.pod(p.next_listed_snapshot);
  w.pod(p.next_periodic_snapshot);
  w.pod(p.max_cfl_seen);
  w.text(p.probe_rows);
  w.array(p.snapshot_times);
  w.pod<std::uint64_t>(p.snapshot_files.size());
  for (const auto& f : p.snapshot_files) w.text(f);
  w.text(p.pressure_rows);
  w.array(p.pressure_latest);
  w.array(p.pressure_sums);
  w.pod(p.pressure_steps_in_sum);
  w.pod(p.pressure_next_row);
}

RunProgress read_progress(Reader& r) {
  RunProgress p;
  p.case_source = r.text();
  p.case_toml = r.text();
  p.dim = r.pod<std::int32_t>();
  p.time = r.pod<double>();
  p.clock_error = r.pod<double>();
  p.n_steps = r.pod<std::int64_t>();
  p.next_sample = r.pod<std::int64_t>();
  p.last_sampled_step = r.pod<std::int64_t>();
  p.next_listed_snapshot = r.pod<std::int64_t>();
  p.next_periodic_snapshot = r.pod<std::int64_t>();
  p.max_cfl_seen = r.pod<double>();
  p.probe_rows = r.text();
  p.snapshot_times = r.array<double>();
  const auto n = r.pod<std::uint64_t>();
  for (std::uint64_t i = 0; i < n; ++i) p.snapshot_files.push_back(r.text());
  p.pressure_rows = r.text();
  p.pressure_latest = r.array<double>();
  p.pressure_sums = r.array<double>();
  p.pressure_steps_in_sum = r.pod<std::int64_t>();
  p.pressure_next_row = r.pod<std::int64_t>();
  return p;
}

}  // namespace

template <int Dim>
void write_checkpoint(const std::filesystem::path& path, const RunProgress& progress, const Particles<Dim>& particles) {
  Writer w;
  w.bytes() = magic;
  write_progress(w, progress);
  w.array(particles.x_p);
  w.array(particles.X_p);
  w.array(particles.v_p);
  w.array(particles.m_p);
  w.array(particles.rho_p);
  w.array(particles.V_p);
  w.array(particles.pressure_p);
  w.array(particles.sigma_p);
  w.array(particles.half_size_p);
  w.array(particles.id_p);
  write_file_atomically(path, w.bytes());
}

RunProgress read_checkpoint_progress(const std::filesystem::path& path) {
  Reader r(path);
  return read_progress(r);
}

template <int Dim>
Particles<Dim> read_checkpoint_particles(const std::filesystem::path& path) {
  Reader r(path);
  const RunProgress progress = read_progress(r);
  if (progress.dim != Dim) throw std::runtime_error(fmt::format("{}: checkpoint of dimension {}", path.string(), progress.dim));
  Particles<Dim> p;
  p.x_p = r.array<Vec<Dim>>();
  p.X_p = r.array<Vec<Dim>>();
  p.v_p = r.array<Vec<Dim>>();
  p.m_p = r.array<double>();
  p.rho_p = r.array<double>();
  p.V_p = r.array<double>();
  p.pressure_p = r.array<double>();
  p.sigma_p = r.array<Mat<Dim>>();
  p.half_size_p = r.array<Vec<Dim>>();
  p.id_p = r.array<std::size_t>();
  const std::size_t n = p.x_p.size();
  if (p.X_p.size() != n || p.v_p.size() != n || p.m_p.size() != n || p.rho_p.size() != n || p.V_p.size() != n ||
      p.pressure_p.size() != n || p.sigma_p.size() != n || p.half_size_p.size() != n || p.id_p.size() != n)
    throw std::runtime_error(fmt::format("{}: inconsistent particle arrays in checkpoint", path.string()));
  std::vector<bool> seen(n, false);
  for (const std::size_t id : p.id_p) {
    if (id >= n || seen[id]) throw std::runtime_error(fmt::format("{}: particle ids in checkpoint are not 0..{}", path.string(), n - 1));
    seen[id] = true;
  }
  return p;
}

template void write_checkpoint<2>(const std::filesystem::path&, const RunProgress&, const Particles<2>&);
template void write_checkpoint<3>(const std::filesystem::path&, const RunProgress&, const Particles<3>&);
template Particles<2> read_checkpoint_particles<2>(const std::filesystem::path&);
template Particles<3> read_checkpoint_particles<3>(const std::filesystem::path&);

}  // namespace wcbsmpm
