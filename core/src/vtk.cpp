#include "gouge/vtk.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "gouge/error.hpp"

namespace gouge::vtk {
namespace {

// A data array of a .vtp file: its XML header, and its bytes in the
// appended block (a UInt64 byte count, then the values, little-endian as
// the machine; the XML says so).
struct Array {
  std::string name, type;  // type: Float64, Int32, Int64
  int components = 1;
  std::string bytes;
};

template <class T>
Array make(std::string name, const char* type, int components, const std::vector<T>& v) {
  Array a{std::move(name), type, components, {}};
  a.bytes.assign(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  return a;
}

// Writes a PolyData file of points (3 per point), optional lines (2 point
// indices each), point and cell arrays, under `path`.tmp, then renames it.
void write_vtp(const std::string& path, const std::vector<double>& points, const std::vector<std::int64_t>& lines,
               const std::vector<Array>& point_data, const std::vector<Array>& cell_data,
               const std::vector<std::string>& group_names) {
  std::vector<Array> blocks;
  std::ostringstream xml;
  std::uint64_t offset = 0;
  auto header = [&](const Array& a) {
    xml << "        <DataArray type=\"" << a.type << "\" Name=\"" << a.name << "\" NumberOfComponents=\"" << a.components
        << "\" format=\"appended\" offset=\"" << offset << "\"/>\n";
    offset += sizeof(std::uint64_t) + a.bytes.size();
    blocks.push_back(a);
  };
  const std::size_t n_points = points.size() / 3, n_lines = lines.size() / 2;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <PolyData>\n";
  if (!group_names.empty()) {
    xml << "    <FieldData>\n      <Array type=\"String\" Name=\"group_names\" NumberOfTuples=\"" << group_names.size()
        << "\" format=\"ascii\">\n       ";
    for (const auto& g : group_names) {
      for (unsigned char c : g) xml << ' ' << static_cast<int>(c);
      xml << " 0";
    }
    xml << "\n      </Array>\n    </FieldData>\n";
  }
  xml << "    <Piece NumberOfPoints=\"" << n_points << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << n_lines
      << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  xml << "      <PointData>\n";
  for (const auto& a : point_data) header(a);
  xml << "      </PointData>\n      <CellData>\n";
  for (const auto& a : cell_data) header(a);
  xml << "      </CellData>\n      <Points>\n";
  header(make("Points", "Float64", 3, points));
  xml << "      </Points>\n      <Lines>\n";
  std::vector<std::int64_t> offsets(n_lines);
  for (std::size_t i = 0; i < n_lines; ++i) offsets[i] = static_cast<std::int64_t>(2 * (i + 1));
  header(make("connectivity", "Int64", 1, lines));
  header(make("offsets", "Int64", 1, offsets));
  xml << "      </Lines>\n    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error("cannot write '" + tmp + "': " + std::strerror(errno));
    out << xml.str();
    for (const auto& b : blocks) {
      const std::uint64_t size = b.bytes.size();
      out.write(reinterpret_cast<const char*>(&size), sizeof size);
      out.write(b.bytes.data(), static_cast<std::streamsize>(b.bytes.size()));
    }
    out << "\n  </AppendedData>\n</VTKFile>\n";
    out.flush();
    if (!out) throw Error("cannot write '" + tmp + "': " + std::strerror(errno));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw Error("cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(errno));
}

// x wrapped into [0, L) (L = 0: as it is).
double wrapped(double x, double L) { return L > 0 ? x - L * std::floor(x / L) : x; }

}  // namespace

std::string file_name(const std::string& kind, std::int64_t index) {
  char b[32];
  std::snprintf(b, sizeof b, "_%06lld.vtp", static_cast<long long>(index));
  return kind + b;
}

void write_snapshot(const std::string& dir, std::int64_t index, const Snapshot& s) {
  const std::size_t n = s.x.size();
  const double Lx = s.period[0], Ly = s.period[1];
  std::vector<double> pts, radius, vel, omega, disp;
  std::vector<std::int32_t> group, uid, ghost;
  auto add = [&](std::size_t i, double px, double py, int is_ghost) {
    pts.insert(pts.end(), {px, py, 0.0});
    radius.push_back(s.radius[i]);
    vel.insert(vel.end(), {s.vx[i], s.vy[i], 0.0});
    omega.push_back(s.omega[i]);
    disp.insert(disp.end(), {s.x[i] - s.ref_x[i], s.y[i] - s.ref_y[i], 0.0});
    group.push_back(s.group[i]);
    uid.push_back(s.uid[i]);
    ghost.push_back(is_ghost);
  };
  std::vector<double> wx(n), wy(n);
  for (std::size_t i = 0; i < n; ++i) {
    wx[i] = wrapped(s.x[i], Lx);
    wy[i] = wrapped(s.y[i], Ly);
    add(i, wx[i], wy[i], 0);
  }
  // Ghosts: the image across each periodic boundary a disk crosses (and
  // across the corner when it crosses two).
  for (std::size_t i = 0; i < n; ++i) {
    const double r = s.radius[i];
    const int gx = Lx > 0 ? (wx[i] < r ? 1 : (wx[i] > Lx - r ? -1 : 0)) : 0;
    const int gy = Ly > 0 ? (wy[i] < r ? 1 : (wy[i] > Ly - r ? -1 : 0)) : 0;
    if (gx) add(i, wx[i] + gx * Lx, wy[i], 1);
    if (gy) add(i, wx[i], wy[i] + gy * Ly, 1);
    if (gx && gy) add(i, wx[i] + gx * Lx, wy[i] + gy * Ly, 1);
  }
  write_vtp(dir + "/" + file_name("particles", index), pts, {},
            {make("radius", "Float64", 1, radius), make("velocity", "Float64", 3, vel), make("omega", "Float64", 1, omega),
             make("group", "Int32", 1, group), make("uid", "Int32", 1, uid), make("displacement", "Float64", 3, disp),
             make("ghost", "Int32", 1, ghost)},
            {}, s.group_names);

  // Contacts: particle 1 at its wrapped position, particle 2 at the image
  // that touches it (the same offset as the pair's in the unwrapped frame).
  std::vector<double> cpts, fn, fs;
  std::vector<std::int64_t> lines;
  std::vector<std::int32_t> sliding;
  for (std::size_t k = 0; k < s.id1.size(); ++k) {
    const auto i = static_cast<std::size_t>(s.id1[k]), j = static_cast<std::size_t>(s.id2[k]);
    if (s.id2[k] < 0 || i >= n || j >= n) continue;
    const double dx = s.x[j] + s.shift_x[k] * Lx - s.x[i], dy = s.y[j] + s.shift_y[k] * Ly - s.y[i];
    const auto first = static_cast<std::int64_t>(cpts.size() / 3);
    cpts.insert(cpts.end(), {wx[i], wy[i], 0.0, wx[i] + dx, wy[i] + dy, 0.0});
    lines.insert(lines.end(), {first, first + 1});
    fn.push_back(s.fn[k]);
    fs.push_back(s.fs[k]);
    sliding.push_back(s.sliding[k]);
  }
  write_vtp(dir + "/" + file_name("contacts", index), cpts, lines, {},
            {make("fn", "Float64", 1, fn), make("fs", "Float64", 1, fs), make("sliding", "Int32", 1, sliding)}, {});
}

void write_collections(const std::string& dir, const std::vector<Entry>& entries) {
  for (const char* kind : {"particles", "contacts"}) {
    const std::string path = dir + "/" + kind + ".pvd", tmp = path + ".tmp";
    {
      std::ofstream out(tmp, std::ios::trunc);
      if (!out) throw Error("cannot write '" + tmp + "': " + std::strerror(errno));
      out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n  <Collection>\n";
      char t[64];
      for (const auto& e : entries) {
        std::snprintf(t, sizeof t, "%.17g", e.time);
        out << "    <DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << file_name(kind, e.index) << "\"/>\n";
      }
      out << "  </Collection>\n</VTKFile>\n";
      out.flush();
      if (!out) throw Error("cannot write '" + tmp + "': " + std::strerror(errno));
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw Error("cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(errno));
  }
}

std::vector<Entry> read_collection(const std::string& dir) {
  std::vector<Entry> out;
  std::ifstream in(dir + "/particles.pvd");
  for (std::string line; std::getline(in, line);) {
    const auto t = line.find("timestep=\""), f = line.find("file=\"particles_");
    if (t == std::string::npos || f == std::string::npos) continue;
    out.push_back({std::stoll(line.substr(f + 16)), std::stod(line.substr(t + 10))});
  }
  return out;
}

}  // namespace gouge::vtk
