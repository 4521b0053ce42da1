// VTK XML PolyData (.vtp) and ParaView collection (.pvd) writers.
#include "io/vtk.hpp"

#include "io/files.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>

namespace rptdem::io {

namespace fs = std::filesystem;

static_assert(std::endian::native == std::endian::little,
              "the .vtp writer declares byte_order=LittleEndian and writes native bytes");

namespace {

void check_dim(int dim) {
  if (dim != 2 && dim != 3) throw std::invalid_argument("rptdem vtk: dim must be 2 or 3");
}

// 2D -> 3D with z = 0, so every point and vector has 3 components.
std::vector<double> to3(std::span<const double> v, int dim, std::string_view what) {
  check_dim(dim);
  if (v.size() % static_cast<std::size_t>(dim) != 0)
    throw std::invalid_argument("rptdem vtk: " + std::string(what) + " has " +
                                std::to_string(v.size()) + " values, not a multiple of dim " +
                                std::to_string(dim));
  if (dim == 3) return {v.begin(), v.end()};
  std::vector<double> out;
  out.reserve(v.size() / 2 * 3);
  for (std::size_t i = 0; i < v.size(); i += 2) {
    out.push_back(v[i]);
    out.push_back(v[i + 1]);
    out.push_back(0.0);
  }
  return out;
}

std::string xml_escape(std::string_view s) {
  return escape_chars(s, {{'&', "&amp;"}, {'<', "&lt;"}, {'>', "&gt;"}, {'"', "&quot;"}, {'\'', "&apos;"}});
}

std::string xml_unescape(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    static constexpr std::pair<std::string_view, char> entities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    bool matched = false;
    for (const auto& [e, c] : entities) {
      if (s.substr(i, e.size()) == e) {
        out += c;
        i += e.size() - 1;
        matched = true;
        break;
      }
    }
    if (!matched) out += '&';
  }
  return out;
}

void base64_append(std::string& out, const unsigned char* p, std::size_t n) {
  static constexpr char table[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::size_t i = 0;
  for (; i + 3 <= n; i += 3) {
    const unsigned v = (unsigned(p[i]) << 16) | (unsigned(p[i + 1]) << 8) | p[i + 2];
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += table[v & 63];
  }
  if (const std::size_t rest = n - i; rest != 0) {
    const unsigned v = (unsigned(p[i]) << 16) | (rest == 2 ? unsigned(p[i + 1]) << 8 : 0u);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += rest == 2 ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
}

template <class T>
void append_values(std::string& out, const std::vector<T>& v, vtk_encoding enc) {
  if (enc == vtk_encoding::binary) {
    // VTK inline binary: base64( UInt64 byte count | raw data ), one block.
    const std::uint64_t bytes = v.size() * sizeof(T);
    std::vector<unsigned char> buf(sizeof bytes + bytes);
    std::memcpy(buf.data(), &bytes, sizeof bytes);
    if (bytes) std::memcpy(buf.data() + sizeof bytes, v.data(), bytes);
    base64_append(out, buf.data(), buf.size());
    return;
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += (i % 9 == 0) ? '\n' : ' ';
    if constexpr (std::is_same_v<T, double>) out += format_double(v[i]);
    else out += std::to_string(v[i]);
  }
}

template <class T>
void data_array(std::string& out, std::string_view type, std::string_view name, int components,
                const std::vector<T>& v, vtk_encoding enc, std::string_view indent) {
  out += indent;
  out += "<DataArray type=\"";
  out += type;
  out += "\" Name=\"" + xml_escape(name) + "\"";
  if (components != 1) out += " NumberOfComponents=\"" + std::to_string(components) + "\"";
  out += enc == vtk_encoding::binary ? " format=\"binary\">\n" : " format=\"ascii\">\n";
  out += indent;
  out += "  ";
  append_values(out, v, enc);
  out += "\n";
  out += indent;
  out += "</DataArray>\n";
}

void arrays(std::string& out, const std::vector<vtk_array>& list, vtk_encoding enc) {
  for (const auto& a : list) {
    if (a.is_int) data_array(out, "Int64", a.name, a.components, a.i64, enc, "        ");
    else data_array(out, "Float64", a.name, a.components, a.f64, enc, "        ");
  }
}

// Attributes marking the first scalar/vector as active, so ParaView colours by them.
std::string active_attributes(const std::vector<vtk_array>& list) {
  std::string s;
  const auto scalar = std::find_if(list.begin(), list.end(), [](const vtk_array& a) { return a.components == 1; });
  const auto vector = std::find_if(list.begin(), list.end(), [](const vtk_array& a) { return a.components == 3; });
  if (scalar != list.end()) s += " Scalars=\"" + xml_escape(scalar->name) + "\"";
  if (vector != list.end()) s += " Vectors=\"" + xml_escape(vector->name) + "\"";
  return s;
}

void cells(std::string& out, std::string_view tag, const std::vector<std::int64_t>& connectivity,
           std::int64_t per_cell, vtk_encoding enc) {
  std::vector<std::int64_t> offsets(connectivity.size() / static_cast<std::size_t>(per_cell));
  for (std::size_t i = 0; i < offsets.size(); ++i)
    offsets[i] = static_cast<std::int64_t>(i + 1) * per_cell;
  out += "      <" + std::string(tag) + ">\n";
  data_array(out, "Int64", "connectivity", 1, connectivity, enc, "        ");
  data_array(out, "Int64", "offsets", 1, offsets, enc, "        ");
  out += "      </" + std::string(tag) + ">\n";
}

}  // namespace

polydata::polydata(std::span<const double> points, int dim) : points_(to3(points, dim, "points")) {}

void polydata::set_lines(std::span<const std::int64_t> pairs) {
  if (pairs.size() % 2 != 0)
    throw std::invalid_argument("rptdem vtk: line index list has an odd length");
  if (!cell_data_.empty())
    throw std::invalid_argument("rptdem vtk: set_lines() after cell fields were added");
  const auto n = static_cast<std::int64_t>(n_points());
  for (std::int64_t i : pairs)
    if (i < 0 || i >= n)
      throw std::invalid_argument("rptdem vtk: line refers to point " + std::to_string(i) +
                                  " of " + std::to_string(n));
  lines_.assign(pairs.begin(), pairs.end());
}

void polydata::add(std::vector<vtk_array>& to, std::size_t count, vtk_array a) {
  const std::size_t have = a.is_int ? a.i64.size() : a.f64.size();
  if (have != count * static_cast<std::size_t>(a.components))
    throw std::invalid_argument("rptdem vtk: field '" + a.name + "' has " + std::to_string(have) +
                                " values for " + std::to_string(count) + " x " +
                                std::to_string(a.components));
  if (a.name.empty()) throw std::invalid_argument("rptdem vtk: field without a name");
  for (const auto& b : to)
    if (b.name == a.name) throw std::invalid_argument("rptdem vtk: duplicate field '" + a.name + "'");
  to.push_back(std::move(a));
}

namespace {
vtk_array scalar(std::string name, std::span<const double> v) {
  return {std::move(name), 1, false, {v.begin(), v.end()}, {}};
}
vtk_array scalar(std::string name, std::span<const std::int64_t> v) {
  return {std::move(name), 1, true, {}, {v.begin(), v.end()}};
}
vtk_array vector3(const std::string& name, std::span<const double> v, int dim) {
  return {name, 3, false, to3(v, dim, name), {}};
}
}  // namespace

void polydata::add_point_scalar(std::string name, std::span<const double> v) {
  add(point_data_, n_points(), scalar(std::move(name), v));
}
void polydata::add_cell_scalar(std::string name, std::span<const double> v) {
  add(cell_data_, n_cells(), scalar(std::move(name), v));
}
void polydata::add_point_scalar(std::string name, std::span<const std::int64_t> v) {
  add(point_data_, n_points(), scalar(std::move(name), v));
}
void polydata::add_cell_scalar(std::string name, std::span<const std::int64_t> v) {
  add(cell_data_, n_cells(), scalar(std::move(name), v));
}
void polydata::add_point_vector(std::string name, std::span<const double> v, int dim) {
  add(point_data_, n_points(), vector3(name, v, dim));
}
void polydata::add_cell_vector(std::string name, std::span<const double> v, int dim) {
  add(cell_data_, n_cells(), vector3(name, v, dim));
}

void write_vtp(const fs::path& file, const polydata& p, vtk_encoding enc) {
  std::string out;
  out.reserve(64 * (p.points().size() + 16));
  out += "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n"
         "  <PolyData>\n";
  out += "    <Piece NumberOfPoints=\"" + std::to_string(p.n_points()) + "\" NumberOfVerts=\"" +
         std::to_string(p.n_verts()) + "\" NumberOfLines=\"" + std::to_string(p.n_lines()) +
         "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  out += "      <PointData" + active_attributes(p.point_data()) + ">\n";
  arrays(out, p.point_data(), enc);
  out += "      </PointData>\n";
  out += "      <CellData" + active_attributes(p.cell_data()) + ">\n";
  arrays(out, p.cell_data(), enc);
  out += "      </CellData>\n";
  out += "      <Points>\n";
  data_array(out, "Float64", "Points", 3, p.points(), enc, "        ");
  out += "      </Points>\n";
  if (p.n_verts() != 0) {
    std::vector<std::int64_t> ids(p.n_verts());
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<std::int64_t>(i);
    cells(out, "Verts", ids, 1, enc);
  }
  if (p.n_lines() != 0) cells(out, "Lines", p.lines(), 2, enc);
  out += "    </Piece>\n"
         "  </PolyData>\n"
         "</VTKFile>\n";
  try {
    write_text_file(file, out);
  } catch (const io_error& e) {
    throw io_error(std::string("rptdem vtk: ") + e.what());
  }
}

// ---------------------------------------------------------------- .pvd

pvd_series::pvd_series(fs::path pvd_file) : pvd_(std::move(pvd_file)) {}

pvd_series pvd_series::resume(fs::path pvd_file, double keep_until) {
  pvd_series s(pvd_file);
  for (auto& e : read_pvd(pvd_file))
    if (e.time <= keep_until) s.entries_.push_back(std::move(e));
  s.write();
  return s;
}

void pvd_series::add(double time, const fs::path& vtp_file, int part) {
  const fs::path dir = fs::absolute(pvd_.parent_path().empty() ? fs::path(".") : pvd_.parent_path()).lexically_normal();
  const fs::path abs = fs::absolute(vtp_file).lexically_normal();
  fs::path rel = abs.lexically_relative(dir);
  if (rel.empty()) rel = abs;
  entries_.push_back({time, rel, part});
  write();
}

void pvd_series::write() const {
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& e : entries_) {
    out += "    <DataSet timestep=\"" + format_double(e.time) + "\" group=\"\" part=\"" +
           std::to_string(e.part) + "\" file=\"" + xml_escape(e.file.generic_string()) + "\"/>\n";
  }
  out += "  </Collection>\n</VTKFile>\n";
  try {
    write_text_file(pvd_, out);
  } catch (const io_error& e) {
    throw io_error(std::string("rptdem vtk: ") + e.what());
  }
}

namespace {
// The value of attribute `name` inside one tag's text, or nullopt.
bool attribute(std::string_view tag, std::string_view name, std::string& out) {
  std::size_t pos = 0;
  while ((pos = tag.find(name, pos)) != std::string_view::npos) {
    const bool starts = pos > 0 && (tag[pos - 1] == ' ' || tag[pos - 1] == '\t' || tag[pos - 1] == '\n');
    std::size_t q = pos + name.size();
    while (q < tag.size() && tag[q] == ' ') ++q;
    if (starts && q < tag.size() && tag[q] == '=') {
      ++q;
      while (q < tag.size() && tag[q] == ' ') ++q;
      if (q >= tag.size() || (tag[q] != '"' && tag[q] != '\'')) return false;
      const char quote = tag[q];
      const auto end = tag.find(quote, q + 1);
      if (end == std::string_view::npos) return false;
      out = xml_unescape(tag.substr(q + 1, end - q - 1));
      return true;
    }
    pos += name.size();
  }
  return false;
}
}  // namespace

std::vector<pvd_series::entry> read_pvd(const fs::path& pvd_file) {
  std::string text;
  try {
    text = read_text_file(pvd_file);
  } catch (const io_error& e) {
    throw io_error(std::string("rptdem vtk: ") + e.what());
  }
  auto bad = [&](const std::string& why) {
    return io_error("rptdem vtk: '" + pvd_file.string() + "' is not a valid .pvd: " + why);
  };
  if (text.find("<Collection") == std::string::npos) throw bad("no <Collection>");
  if (text.find("</VTKFile>") == std::string::npos) throw bad("no closing </VTKFile>");
  std::vector<pvd_series::entry> out;
  std::size_t pos = 0;
  while ((pos = text.find("<DataSet", pos)) != std::string::npos) {
    const auto end = text.find('>', pos);
    if (end == std::string::npos) throw bad("unterminated <DataSet");
    const std::string_view tag(text.data() + pos, end - pos);
    std::string ts, file, part = "0";
    double t = 0;
    if (!attribute(tag, "timestep", ts) || !parse_double(ts, t)) throw bad("DataSet without a numeric timestep");
    if (!attribute(tag, "file", file)) throw bad("DataSet without a file");
    attribute(tag, "part", part);
    double part_d = 0;
    if (!parse_double(part, part_d)) throw bad("DataSet with a non-numeric part");
    out.push_back({t, fs::path(file), static_cast<int>(part_d)});
    pos = end;
  }
  return out;
}

}  // namespace rptdem::io
