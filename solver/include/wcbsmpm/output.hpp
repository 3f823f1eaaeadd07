// Output files of a run: probes.csv, VTU/PVD particle snapshots, and atomic file writes.
#pragma once

#include "wcbsmpm/particles.hpp"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace wcbsmpm {

/// Write `content` to `path` through a temporary file and a rename, so that
/// `path` is either absent, the old file, or complete.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

/// probes.csv (or STEM.csv, e.g. pressure.csv): a '#' header block (case, git
/// hash, units), one header row, then one row per sample. Written as
/// STEM.csv.part while the run goes on (flushed at every row, so it stays
/// readable); complete() renames it to STEM.csv, abandon() to STEM.partial.csv.
class ProbeFile {
 public:
  ProbeFile(const std::filesystem::path& directory, const std::vector<std::string>& comments,
            const std::vector<std::string>& columns, const std::string& stem = "probes");
  /// Continue a file from its earlier content (header and rows), on restart.
  ProbeFile(const std::filesystem::path& directory, const std::string& content, std::size_t n_columns,
            const std::string& stem = "probes");
  ~ProbeFile();
  ProbeFile(const ProbeFile&) = delete;
  ProbeFile& operator=(const ProbeFile&) = delete;

  /// One row; values in the order of the columns, printed with 17
  /// significant digits (round-trip exact).
  void row(const std::vector<double>& values);
  /// Everything written so far (for a checkpoint).
  std::string content() const;
  void complete();
  void abandon();

 private:
  void open(const std::string& content);
  void close();
  std::filesystem::path directory_;
  std::string stem_;
  std::FILE* file_ = nullptr;
  std::size_t n_columns_;
};

/// One particle snapshot as VTK XML UnstructuredGrid (vertex cells) with
/// point data velocity, speed, pressure and density; optionally the same as
/// CSV. Each file is written atomically.
template <int Dim>
void write_snapshot_vtu(const std::filesystem::path& path, const Particles<Dim>& particles, double time);
template <int Dim>
void write_snapshot_csv(const std::filesystem::path& path, const Particles<Dim>& particles, double time);

/// The ParaView collection (.pvd) that indexes the snapshots by time.
class SnapshotIndex {
 public:
  void add(double time, const std::string& relative_path) { entries_.push_back({time, relative_path}); }
  void write(const std::filesystem::path& path) const;
  std::size_t size() const { return entries_.size(); }

  struct Entry {
    double time;
    std::string file;
  };
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

}  // namespace wcbsmpm
