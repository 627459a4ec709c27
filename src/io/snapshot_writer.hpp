// Particle snapshots: one HDF5 file per output time plus an Xdmf 2 index
// (<basename>.xdmf) that ParaView's XDMFReader opens as a time series.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace gs::io {

// Field names become HDF5 dataset names and XDMF attribute names: they must be
// non-empty, use only [A-Za-z0-9_.-] and differ from "position", "id" and "case".
struct ScalarField {
  std::string name;
  std::string unit;
  std::span<const double> values;  // one value per particle
};

// 2D vector (x, z), stored as N x 3 with y = 0 so ParaView sees a vector.
struct VectorField {
  std::string name;
  std::string unit;
  std::span<const double> x, z;
};

struct IntField {
  std::string name;  // e.g. particle kind; stored with unit ""
  std::span<const std::int32_t> values;
};

struct Snapshot {
  double time = 0.0;  // s, finite
  std::uint64_t step = 0;
  std::span<const double> x, z;  // positions (m) in the x-z plane, written as XYZ with Y = 0
  std::vector<ScalarField> scalars;
  std::vector<VectorField> vectors;
  std::vector<IntField> ints;
  // Persistent particle ids (ParticleSet::id), written as dataset "id" when given.
  std::span<const std::uint32_t> id;
};

class SnapshotWriter {
 public:
  // dir must exist; basename may use only [A-Za-z0-9_.-]. case_text (the resolved case) is
  // stored in every snapshot file as dataset "/case" so each file is self-describing.
  SnapshotWriter(std::filesystem::path dir, std::string case_text, std::string basename = "particles");

  // Writes dir/<basename>_NNNNNN.h5 (NNNNNN = count() before the call), then replaces
  // dir/<basename>.xdmf; each file is built in memory and put in place whole (temporary
  // file + rename), so that a failure (a full disk) leaves neither a broken snapshot nor
  // an index that lists one.
  // Datasets: /case, /position (N x 3, "m"), one per field and /id (uint32) if given, each with a
  // "unit" attribute, the N x 3 ones also with "components" (y = 0: the flow is in the x-z plane);
  // root attributes "time", "time_unit" ("s"), "step", "gravelsph_version", "gravelsph_commit" (when
  // the build knows it) and, if set, "kind_legend".
  // Throws std::invalid_argument for inconsistent input (sizes, names, time) and
  // std::runtime_error naming the path and the reason when a file operation fails.
  std::filesystem::path write(const Snapshot& s);

  // Continues the series that an interrupted run wrote to dir: keeps the first `count` snapshots of
  // its XDMF index, deletes the files of any later ones (written after the checkpoint the run resumes
  // from) and numbers the next snapshot `count`. Throws std::runtime_error if the index lists fewer.
  void resume(std::size_t count);

  // Root attribute of all later snapshots, e.g. "0=fluid 1=wall 2=inflow 3=outflow".
  void set_kind_legend(std::string legend);

  std::size_t count() const;

  std::filesystem::path xdmf_path() const;

 private:
  void write_xdmf() const;

  std::filesystem::path dir_;
  std::string case_text_;
  std::string basename_;
  std::string kind_legend_;
  std::vector<std::string> grids_;  // rendered XDMF <Grid> element of each snapshot
};

// (time, .h5 path) of every snapshot listed in an XDMF file written by
// SnapshotWriter, in file order. Given a directory, it must hold exactly one .xdmf.
std::vector<std::pair<double, std::filesystem::path>> list_snapshots(const std::filesystem::path& xdmf_or_dir);

}  // namespace gs::io
