// Output files: probes.csv, VTU and CSV snapshots, the PVD index, atomic writes.
#include "wcbsmpm/output.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace wcbsmpm {

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
    out << content;
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("write failed: {}", tmp.string()));
  }
  std::filesystem::rename(tmp, path);
}

ProbeFile::ProbeFile(const std::filesystem::path& directory, const std::vector<std::string>& comments,
                     const std::vector<std::string>& columns, const std::string& stem)
    : directory_(directory), stem_(stem), n_columns_(columns.size()) {
  std::string head;
  for (const auto& c : comments) head += fmt::format("# {}\n", c);
  for (std::size_t i = 0; i < columns.size(); ++i) head += (i ? "," : "") + columns[i];
  head += '\n';
  open(head);
}

ProbeFile::ProbeFile(const std::filesystem::path& directory, const std::string& content, std::size_t n_columns,
                     const std::string& stem)
    : directory_(directory), stem_(stem), n_columns_(n_columns) {
  open(content);
}

void ProbeFile::open(const std::string& content) {
  const auto path = directory_ / (stem_ + ".csv.part");
  file_ = std::fopen(path.string().c_str(), "wb");
  if (!file_) throw std::runtime_error(fmt::format("cannot write {}", path.string()));
  std::fputs(content.c_str(), file_);
  std::fflush(file_);
}

std::string ProbeFile::content() const {
  std::ifstream in(directory_ / (stem_ + ".csv.part"), std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

ProbeFile::~ProbeFile() { close(); }

void ProbeFile::row(const std::vector<double>& values) {
  if (values.size() != n_columns_) throw std::logic_error("ProbeFile::row: wrong number of values");
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) line += fmt::format("{}{:.17g}", i ? "," : "", values[i]);
  line += '\n';
  std::fputs(line.c_str(), file_);
  std::fflush(file_);
}

void ProbeFile::close() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
}

void ProbeFile::complete() {
  close();
  std::filesystem::rename(directory_ / (stem_ + ".csv.part"), directory_ / (stem_ + ".csv"));
}

void ProbeFile::abandon() {
  close();
  std::error_code ec;
  std::filesystem::rename(directory_ / (stem_ + ".csv.part"), directory_ / (stem_ + ".partial.csv"), ec);
}

template <int Dim>
void write_snapshot_vtu(const std::filesystem::path& path, const Particles<Dim>& particles, double time) {
  const std::size_t n = particles.n_particles();
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out,
                 "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                 "<UnstructuredGrid>\n<FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">{:.9g}</DataArray></FieldData>\n"
                 "<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n",
                 time, n, n);
  for (std::size_t p = 0; p < n; ++p) {
    const auto& x = particles.x_p[p];
    fmt::format_to(out, "{:.9g} {:.9g} {:.9g}\n", x[0], x[1], Dim == 3 ? x[Dim - 1] : 0.0);
  }
  fmt::format_to(out, "</DataArray></Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (std::size_t p = 0; p < n; ++p) fmt::format_to(out, "{}\n", p);
  fmt::format_to(out, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (std::size_t p = 0; p < n; ++p) fmt::format_to(out, "{}\n", p + 1);
  fmt::format_to(out, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (std::size_t p = 0; p < n; ++p) fmt::format_to(out, "1\n");
  fmt::format_to(out, "</DataArray>\n</Cells>\n<PointData Scalars=\"pressure\" Vectors=\"velocity\">\n"
                      "<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (std::size_t p = 0; p < n; ++p) {
    const auto& v = particles.v_p[p];
    fmt::format_to(out, "{:.9g} {:.9g} {:.9g}\n", v[0], v[1], Dim == 3 ? v[Dim - 1] : 0.0);
  }
  fmt::format_to(out, "</DataArray>\n<DataArray type=\"Float64\" Name=\"speed\" format=\"ascii\">\n");
  for (std::size_t p = 0; p < n; ++p) fmt::format_to(out, "{:.9g}\n", particles.v_p[p].norm());
  fmt::format_to(out, "</DataArray>\n<DataArray type=\"Float64\" Name=\"pressure\" format=\"ascii\">\n");
  for (std::size_t p = 0; p < n; ++p) fmt::format_to(out, "{:.9g}\n", particles.pressure_p[p]);
  fmt::format_to(out, "</DataArray>\n<DataArray type=\"Float64\" Name=\"density\" format=\"ascii\">\n");
  for (std::size_t p = 0; p < n; ++p) fmt::format_to(out, "{:.9g}\n", particles.rho_p[p]);
  fmt::format_to(out, "</DataArray>\n<DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n");
  for (std::size_t p = 0; p < n; ++p) fmt::format_to(out, "{}\n", particles.id_p[p]);
  fmt::format_to(out, "</DataArray>\n</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
  write_file_atomically(path, fmt::to_string(b));
}

template <int Dim>
void write_snapshot_csv(const std::filesystem::path& path, const Particles<Dim>& particles, double time) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out, "# particle snapshot at t = {:.9g} s; SI units (m, m/s, Pa, kg/m^3)\n", time);
  const std::string header = Dim == 2 ? "x,y,vx,vy,speed,p,rho,id\n" : "x,y,z,vx,vy,vz,speed,p,rho,id\n";
  b.append(header.data(), header.data() + header.size());
  for (std::size_t p = 0; p < particles.n_particles(); ++p) {
    const auto& x = particles.x_p[p];
    const auto& v = particles.v_p[p];
    for (int a = 0; a < Dim; ++a) fmt::format_to(out, "{:.9g},", x[a]);
    for (int a = 0; a < Dim; ++a) fmt::format_to(out, "{:.9g},", v[a]);
    fmt::format_to(out, "{:.9g},{:.9g},{:.9g},{}\n", v.norm(), particles.pressure_p[p], particles.rho_p[p], particles.id_p[p]);
  }
  write_file_atomically(path, fmt::to_string(b));
}

void SnapshotIndex::write(const std::filesystem::path& path) const {
  std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& e : entries_) text += fmt::format("<DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}\"/>\n", e.time, e.file);
  text += "</Collection>\n</VTKFile>\n";
  write_file_atomically(path, text);
}

template void write_snapshot_vtu<2>(const std::filesystem::path&, const Particles<2>&, double);
template void write_snapshot_vtu<3>(const std::filesystem::path&, const Particles<3>&, double);
template void write_snapshot_csv<2>(const std::filesystem::path&, const Particles<2>&, double);
template void write_snapshot_csv<3>(const std::filesystem::path&, const Particles<3>&, double);

}  // namespace wcbsmpm
