// io/vtk.hpp: VTK XML PolyData snapshots (.vtp) and their time series (.pvd) for ParaView.
//
// Two kinds of snapshot, one file each:
//  * particles: one point per particle (2D written with z = 0) and one vertex cell per point,
//    with point fields (radius, velocity, force, damage, ...). In ParaView: Glyph, type
//    Sphere, scale array "radius", scale factor 2 (the glyph sphere has radius 0.5).
//  * contacts / bonds: lines between points (usually the two particle centres), with cell
//    fields (force, state, damage, ...), one value (or vector) per line.
// Vectors are always written with 3 components (2D padded with z = 0) so ParaView treats them
// as vectors; 2D spins and moments are scalars (docs/theory.md convention 0).
//
//     auto p = rptdem::io::particles_polydata(rptdem::io::flatten(pos, 2), 2);
//     p.add_point_scalar("radius", radius);
//     p.add_point_vector("velocity", rptdem::io::flatten(vel, 2), 2);
//     rptdem::io::write_vtp(out.vtk_dir / "particles_000100.vtp", p);
//     series.add(t_dem, out.vtk_dir / "particles_000100.vtp");
#pragma once

#include "io/errors.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace rptdem::io {

/// One named data array: `components` values per point (or cell), Float64 or Int64.
struct vtk_array {
  std::string name{};
  int components = 1;              ///< 1 (scalar) or 3 (vector)
  bool is_int = false;             ///< which of the two vectors holds the data
  std::vector<double> f64{};       ///< size = count * components when !is_int
  std::vector<std::int64_t> i64{}; ///< size = count * components when is_int
};

/// A PolyData piece: points, and either one vertex per point (particle snapshots, no lines)
/// or line cells (contact snapshots). Fields are checked against the counts when added
/// (std::invalid_argument on a size mismatch, a duplicate name or a line index out of range).
class polydata {
 public:
  /// `points`: flat coordinates, `dim` (2 or 3) per point; 2D gets z = 0.
  polydata(std::span<const double> points, int dim);

  /// Adds line cells: `pairs` holds two point indices per line. A polydata with lines has
  /// no vertex cells; its cell fields are per line.
  void set_lines(std::span<const std::int64_t> pairs);

  void add_point_scalar(std::string name, std::span<const double> values);
  void add_point_scalar(std::string name, std::span<const std::int64_t> values);
  /// `values`: `dim` (2 or 3) per point, stored as 3 components.
  void add_point_vector(std::string name, std::span<const double> values, int dim);
  void add_cell_scalar(std::string name, std::span<const double> values);
  void add_cell_scalar(std::string name, std::span<const std::int64_t> values);
  void add_cell_vector(std::string name, std::span<const double> values, int dim);

  std::size_t n_points() const noexcept { return points_.size() / 3; }
  std::size_t n_lines() const noexcept { return lines_.size() / 2; }
  /// Vertex cells: one per point when there are no lines, else none.
  std::size_t n_verts() const noexcept { return lines_.empty() ? n_points() : 0; }
  /// Cells carrying cell data (the lines; with no lines, the vertices).
  std::size_t n_cells() const noexcept { return n_verts() + n_lines(); }

  const std::vector<double>& points() const noexcept { return points_; }  ///< 3 per point
  const std::vector<std::int64_t>& lines() const noexcept { return lines_; }
  const std::vector<vtk_array>& point_data() const noexcept { return point_data_; }
  const std::vector<vtk_array>& cell_data() const noexcept { return cell_data_; }

 private:
  void add(std::vector<vtk_array>& to, std::size_t count, vtk_array a);
  std::vector<double> points_;
  std::vector<std::int64_t> lines_;
  std::vector<vtk_array> point_data_;
  std::vector<vtk_array> cell_data_;
};

/// A particle snapshot's geometry: one point (and vertex) per particle.
inline polydata particles_polydata(std::span<const double> centres, int dim) {
  return polydata(centres, dim);
}
/// A contact snapshot's geometry: points (e.g. all particle centres) and lines given by index
/// pairs (e.g. the contact's two particles).
inline polydata lines_polydata(std::span<const double> points, int dim,
                               std::span<const std::int64_t> pairs) {
  polydata p(points, dim);
  p.set_lines(pairs);
  return p;
}

/// Copies a range of small vectors (anything with r[i][k]: Eigen vectors, std::array) into a
/// flat array of `dim` doubles per element, for the span-taking functions above.
template <class Range>
std::vector<double> flatten(const Range& r, int dim) {
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(std::size(r)) * static_cast<std::size_t>(dim));
  for (const auto& v : r)
    for (int k = 0; k < dim; ++k) out.push_back(static_cast<double>(v[k]));
  return out;
}

/// How data arrays are encoded. Both are standard VTK XML that ParaView reads.
///  * binary (default): inline base64 of the raw little-endian bytes with a UInt64 byte-count
///    header; exact, about 2x smaller than ascii, and NaN/inf survive.
///  * ascii: readable, full precision (shortest round trip); non-finite values are written as
///    nan / inf / -inf, which VTK's ascii parser may reject: use binary if fields can be
///    non-finite.
enum class vtk_encoding { ascii, binary };

/// Writes `p` as a VTK XML PolyData file (version 1.0, little endian, header_type UInt64),
/// atomically, creating parent directories. Throws io_error.
void write_vtp(const std::filesystem::path& file, const polydata& p,
               vtk_encoding encoding = vtk_encoding::binary);

/// A time series of snapshots: a ParaView Data (.pvd) collection file listing
/// (time, file) pairs. The .pvd is rewritten (atomically) at every add(), so it is always
/// valid, even after a killed run. Files are stored relative to the .pvd's directory.
class pvd_series {
 public:
  struct entry {
    double time = 0;              ///< [s] t_DEM of the snapshot (or a step count; host's choice)
    std::filesystem::path file{}; ///< relative to the .pvd's directory
    int part = 0;                 ///< ParaView "part" (several files per time step)
  };

  /// A new, empty series written at `pvd_file` (the file is created at the first add()).
  explicit pvd_series(std::filesystem::path pvd_file);
  /// Reloads an existing series (after a restart), keeping only entries with time <=
  /// `keep_until` (snapshots after the checkpoint will be written again). io_error if the
  /// file is missing or malformed.
  static pvd_series resume(std::filesystem::path pvd_file, double keep_until);

  /// Adds a snapshot (`vtp_file` absolute, or relative to the current directory) and
  /// rewrites the .pvd.
  void add(double time, const std::filesystem::path& vtp_file, int part = 0);
  /// Writes the .pvd now (also done by add()).
  void write() const;

  const std::vector<entry>& entries() const noexcept { return entries_; }
  const std::filesystem::path& path() const noexcept { return pvd_; }

 private:
  std::filesystem::path pvd_;
  std::vector<entry> entries_;
};

/// Reads the (time, file, part) entries of a .pvd (written by pvd_series or ParaView).
std::vector<pvd_series::entry> read_pvd(const std::filesystem::path& pvd_file);

}  // namespace rptdem::io
