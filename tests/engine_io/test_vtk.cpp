// VTK PolyData and PVD writers: well-formed XML, counts, values, both encodings.
#include "io/vtk.hpp"

#include "test_support.hpp"

#include <bit>
#include <cmath>
#include <cstring>

using namespace rptdem::io;
using io_test::scratch_dir;
using io_test::xml_node;

namespace {

const xml_node& piece(const xml_node& root) {
  REQUIRE(root.name == "VTKFile");
  CHECK(root.attrs.at("type") == "PolyData");
  CHECK(root.attrs.at("byte_order") == "LittleEndian");
  return root.child("PolyData").child("Piece");
}

const xml_node& array_named(const xml_node& parent, const std::string& name) {
  for (const auto* a : parent.all("DataArray"))
    if (a->attrs.at("Name") == name) return *a;
  throw std::runtime_error("no DataArray " + name);
}

std::vector<unsigned char> base64_decode(const std::string& in) {
  auto val = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::vector<unsigned char> out;
  unsigned buf = 0;
  int bits = 0;
  for (char c : in) {
    if (c == '=') break;
    const int v = val(c);
    if (v < 0) continue;  // whitespace
    buf = (buf << 6) | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((buf >> bits) & 0xff));
    }
  }
  return out;
}

// Decodes a format="binary" array: UInt64 byte count, then the values.
template <class T>
std::vector<T> binary_values(const xml_node& a) {
  const auto raw = base64_decode(a.text);
  REQUIRE(raw.size() >= 8);
  std::uint64_t n = 0;
  std::memcpy(&n, raw.data(), 8);
  REQUIRE(raw.size() == 8 + n);
  std::vector<T> v(n / sizeof(T));
  if (n) std::memcpy(v.data(), raw.data() + 8, n);
  return v;
}

}  // namespace

TEST_CASE("vtk: 2D particle snapshot, ascii, parses back with the right counts and z = 0") {
  scratch_dir d;
  const std::vector<double> pos{0.0, 0.0, 1.5, -2.0, 0.1 + 0.2, 4.0};  // 3 particles, 2D
  const std::vector<double> radius{0.25, 0.3, 0.415};
  const std::vector<double> vel{1, 2, 3, 4, 5, 6};
  const std::vector<double> damage{0, 0.5, 1};
  const std::vector<std::int64_t> ids{10, 11, 1ll << 40};
  auto p = particles_polydata(pos, 2);
  p.add_point_scalar("radius", radius);
  p.add_point_vector("velocity", vel, 2);
  p.add_point_scalar("damage", damage);
  p.add_point_scalar("id", ids);
  write_vtp(d / "vtk" / "particles_0.vtp", p, vtk_encoding::ascii);

  const xml_node root = io_test::parse_xml_file(d / "vtk" / "particles_0.vtp");
  const xml_node& pc = piece(root);
  CHECK(pc.attrs.at("NumberOfPoints") == "3");
  CHECK(pc.attrs.at("NumberOfVerts") == "3");
  CHECK(pc.attrs.at("NumberOfLines") == "0");
  const auto pts = io_test::numbers(pc.child("Points").child("DataArray").text);
  CHECK(pts == std::vector<double>{0, 0, 0, 1.5, -2, 0, 0.1 + 0.2, 4, 0});
  CHECK(pc.child("Points").child("DataArray").attrs.at("NumberOfComponents") == "3");
  const xml_node& pd = pc.child("PointData");
  CHECK(io_test::numbers(array_named(pd, "radius").text) == radius);
  CHECK(io_test::numbers(array_named(pd, "velocity").text) == std::vector<double>{1, 2, 0, 3, 4, 0, 5, 6, 0});
  CHECK(array_named(pd, "velocity").attrs.at("NumberOfComponents") == "3");
  CHECK(array_named(pd, "id").attrs.at("type") == "Int64");
  CHECK(io_test::numbers(array_named(pd, "id").text) == std::vector<double>{10, 11, double(1ll << 40)});
  const xml_node& verts = pc.child("Verts");
  CHECK(io_test::numbers(array_named(verts, "connectivity").text) == std::vector<double>{0, 1, 2});
  CHECK(io_test::numbers(array_named(verts, "offsets").text) == std::vector<double>{1, 2, 3});
  CHECK(pc.all("Lines").empty());
}

TEST_CASE("vtk: 3D contact lines carry cell fields, one per line") {
  scratch_dir d;
  const std::vector<double> centres{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};  // 4 particles
  const std::vector<std::int64_t> pairs{0, 1, 0, 2, 2, 3};              // 3 contacts
  const std::vector<double> force{1, 2, 3, 4, 5, 6, 7, 8, 9};
  const std::vector<double> fn{1e3, 2e3, 3e3};
  const std::vector<std::int64_t> state{0, 1, 2};
  auto c = lines_polydata(centres, 3, pairs);
  c.add_cell_vector("force", force, 3);
  c.add_cell_scalar("normal_force_N", fn);
  c.add_cell_scalar("state", state);
  CHECK(c.n_cells() == 3);
  CHECK(c.n_verts() == 0);
  write_vtp(d / "contacts.vtp", c, vtk_encoding::ascii);

  const xml_node root = io_test::parse_xml_file(d / "contacts.vtp");
    const xml_node& pc = piece(root);
  CHECK(pc.attrs.at("NumberOfPoints") == "4");
  CHECK(pc.attrs.at("NumberOfLines") == "3");
  CHECK(pc.attrs.at("NumberOfVerts") == "0");
  const xml_node& lines = pc.child("Lines");
  CHECK(io_test::numbers(array_named(lines, "connectivity").text) == std::vector<double>{0, 1, 0, 2, 2, 3});
  CHECK(io_test::numbers(array_named(lines, "offsets").text) == std::vector<double>{2, 4, 6});
  const xml_node& cd = pc.child("CellData");
  CHECK(io_test::numbers(array_named(cd, "force").text) == force);
  CHECK(io_test::numbers(array_named(cd, "normal_force_N").text) == fn);
  CHECK(io_test::numbers(array_named(cd, "state").text) == std::vector<double>{0, 1, 2});
  CHECK(pc.all("Verts").empty());
}

TEST_CASE("vtk: binary encoding holds the exact bytes, NaN included") {
  scratch_dir d;
  const std::vector<double> pos{0.1, 0.2, 0.3, 0.4};
  const std::vector<double> f{std::nan(""), -0.0};
  auto p = particles_polydata(pos, 2);
  p.add_point_scalar("f", f);
  write_vtp(d / "b.vtp", p);  // binary is the default
  const xml_node root = io_test::parse_xml_file(d / "b.vtp");
    const xml_node& pc = piece(root);
  const xml_node& pts = pc.child("Points").child("DataArray");
  CHECK(pts.attrs.at("format") == "binary");
  CHECK(binary_values<double>(pts) == std::vector<double>{0.1, 0.2, 0, 0.3, 0.4, 0});
  const auto fv = binary_values<double>(array_named(pc.child("PointData"), "f"));
  REQUIRE(fv.size() == 2);
  CHECK(std::isnan(fv[0]));
  CHECK(std::bit_cast<std::uint64_t>(fv[1]) == std::bit_cast<std::uint64_t>(-0.0));
  CHECK(binary_values<std::int64_t>(array_named(pc.child("Verts"), "offsets")) ==
        std::vector<std::int64_t>{1, 2});
}

TEST_CASE("vtk: an empty snapshot is still valid") {
  scratch_dir d;
  auto p = particles_polydata({}, 3);
  p.add_point_scalar("radius", std::vector<double>{});
  for (auto enc : {vtk_encoding::ascii, vtk_encoding::binary}) {
    write_vtp(d / "e.vtp", p, enc);
    const xml_node root = io_test::parse_xml_file(d / "e.vtp");
    const xml_node& pc = piece(root);
    CHECK(pc.attrs.at("NumberOfPoints") == "0");
  }
}

TEST_CASE("vtk: size mismatches and bad indices are refused") {
  const std::vector<double> pos{0, 0, 1, 1};
  auto p = particles_polydata(pos, 2);
  CHECK_THROWS_AS(p.add_point_scalar("r", std::vector<double>{1.0}), std::invalid_argument);
  CHECK_THROWS_AS(p.add_point_vector("v", std::vector<double>{1, 2, 3}, 2), std::invalid_argument);
  p.add_point_scalar("r", std::vector<double>{1, 2});
  CHECK_THROWS_AS(p.add_point_scalar("r", std::vector<double>{1, 2}), std::invalid_argument);
  CHECK_THROWS_AS(particles_polydata(std::vector<double>{1, 2, 3}, 2), std::invalid_argument);
  CHECK_THROWS_AS(particles_polydata(pos, 4), std::invalid_argument);
  CHECK_THROWS_AS(lines_polydata(pos, 2, std::vector<std::int64_t>{0, 2}), std::invalid_argument);
  CHECK_THROWS_AS(lines_polydata(pos, 2, std::vector<std::int64_t>{0}), std::invalid_argument);
  auto l = lines_polydata(pos, 2, std::vector<std::int64_t>{0, 1});
  CHECK_THROWS_AS(l.add_cell_scalar("f", std::vector<double>{1, 2}), std::invalid_argument);
}

TEST_CASE("pvd: lists every snapshot with its time, relative to the .pvd, and resumes") {
  scratch_dir d;
  pvd_series s(d / "vtk" / "particles.pvd");
  const double times[] = {0.0, 0.5, 1.0 / 3.0};
  for (int i = 0; i < 3; ++i) {
    const auto f = d / "vtk" / ("particles_" + std::to_string(i) + ".vtp");
    write_vtp(f, particles_polydata(std::vector<double>{0, 0}, 2));
    s.add(times[i], f);
    // Valid after every add(): a killed run leaves a readable series.
    CHECK(read_pvd(d / "vtk" / "particles.pvd").size() == static_cast<std::size_t>(i + 1));
  }
  const xml_node root = io_test::parse_xml_file(d / "vtk" / "particles.pvd");
  CHECK(root.attrs.at("type") == "Collection");
  const auto sets = root.child("Collection").all("DataSet");
  REQUIRE(sets.size() == 3);
  CHECK(sets[1]->attrs.at("file") == "particles_1.vtp");
  CHECK(std::stod(sets[2]->attrs.at("timestep")) == 1.0 / 3.0);
  for (const auto* ds : sets) CHECK(std::filesystem::exists(d / "vtk" / ds->attrs.at("file")));

  const auto entries = read_pvd(d / "vtk" / "particles.pvd");
  CHECK(entries[2].time == 1.0 / 3.0);  // exact: shortest round-trip text
  CHECK(entries[0].file == "particles_0.vtp");

  auto r = pvd_series::resume(d / "vtk" / "particles.pvd", 0.4);
  CHECK(r.entries().size() == 2);  // 0 and 1/3 kept, 0.5 dropped
  CHECK(read_pvd(d / "vtk" / "particles.pvd").size() == 2);
  io_test::spit(d / "bad.pvd", "<VTKFile><Collection><DataSet file=\"a.vtp\"/></Collection></VTKFile>");
  CHECK_THROWS_AS(read_pvd(d / "bad.pvd"), io_error);
  CHECK_THROWS_AS(read_pvd(d / "none.pvd"), io_error);
}
