#include "flexfly/io/vtk.hpp"

#include <fmt/format.h>

#include <cmath>

#include "flexfly/core/error.hpp"
#include "flexfly/io/output_file.hpp"

namespace flexfly::io {
namespace {

// Finite values only: ParaView rejects "nan" in ASCII arrays.
void write_values(OutputFile& out, const std::vector<double>& v, int per_line) {
  std::string line;
  for (std::size_t i = 0; i < v.size(); ++i) {
    line += fmt::format("{:.9g}", std::isfinite(v[i]) ? v[i] : 0.0);
    line += ((i + 1) % per_line == 0 || i + 1 == v.size()) ? '\n' : ' ';
    if (line.size() > 4096) {
      out << line;
      line.clear();
    }
  }
  out << line;
}

void write_arrays(OutputFile& out, const char* tag, const std::vector<DataArray>& arrays,
                  std::size_t count, const std::string& path) {
  out << "<" << tag << ">\n";
  for (const auto& a : arrays) {
    if (a.components < 1 || a.values.size() != count * static_cast<std::size_t>(a.components))
      throw InputError(fmt::format("{}: field '{}' has {} values, expected {} x {}", path,
                                   a.name, a.values.size(), count, a.components));
    out << fmt::format(
        "<DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n",
        a.name, a.components);
    write_values(out, a.values, a.components);
    out << "</DataArray>\n";
  }
  out << "</" << tag << ">\n";
}

void write_points(OutputFile& out, const std::vector<Vec3>& points) {
  out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  std::vector<double> flat;
  flat.reserve(3 * points.size());
  for (const auto& p : points) flat.insert(flat.end(), {p.x(), p.y(), p.z()});
  write_values(out, flat, 3);
  out << "</DataArray>\n</Points>\n";
}

template <std::size_t N>
void write_cells(OutputFile& out, const char* tag, const std::vector<std::array<int, N>>& c,
                 std::size_t npoints, const std::string& path) {
  out << "<" << tag << ">\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& cell : c) {
    for (std::size_t k = 0; k < N; ++k) {
      if (cell[k] < 0 || static_cast<std::size_t>(cell[k]) >= npoints)
        throw InputError(fmt::format("{}: cell refers to point {} of {}", path, cell[k], npoints));
      out << cell[k] << (k + 1 < N ? ' ' : '\n');
    }
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < c.size(); ++i) out << (i + 1) * N << '\n';
  out << "</DataArray>\n</" << tag << ">\n";
}

}  // namespace

void write_vtp(const std::string& path, const SurfaceMesh& m) {
  OutputFile out(path);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n<PolyData>\n";
  out << fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" "
                     "NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
                     m.points.size(), m.lines.size(), m.triangles.size());
  write_arrays(out, "PointData", m.point_data, m.points.size(), path);
  write_arrays(out, "CellData", m.cell_data, m.lines.size() + m.triangles.size(), path);
  write_points(out, m.points);
  if (!m.lines.empty()) write_cells(out, "Lines", m.lines, m.points.size(), path);
  if (!m.triangles.empty()) write_cells(out, "Polys", m.triangles, m.points.size(), path);
  out << "</Piece>\n</PolyData>\n</VTKFile>\n";
  out.commit();
}

void write_vts(const std::string& path, const StructuredGrid& g) {
  const std::size_t np = static_cast<std::size_t>(g.ni) * g.nj * g.nk;
  if (g.ni < 1 || g.nj < 1 || g.nk < 1 || g.points.size() != np)
    throw InputError(fmt::format("{}: structured grid {}x{}x{} with {} points", path, g.ni, g.nj,
                                 g.nk, g.points.size()));
  const std::size_t nc = static_cast<std::size_t>(std::max(g.ni - 1, 1)) *
                         std::max(g.nj - 1, 1) * std::max(g.nk - 1, 1);
  OutputFile out(path);
  const std::string extent = fmt::format("0 {} 0 {} 0 {}", g.ni - 1, g.nj - 1, g.nk - 1);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"StructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n";
  out << "<StructuredGrid WholeExtent=\"" << extent << "\">\n<Piece Extent=\"" << extent
      << "\">\n";
  write_arrays(out, "PointData", g.point_data, np, path);
  write_arrays(out, "CellData", g.cell_data, nc, path);
  write_points(out, g.points);
  out << "</Piece>\n</StructuredGrid>\n</VTKFile>\n";
  out.commit();
}

void write_vtm(const std::string& path,
               const std::vector<std::pair<std::string, std::string>>& blocks) {
  OutputFile out(path);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\">\n<vtkMultiBlockDataSet>\n";
  for (std::size_t i = 0; i < blocks.size(); ++i)
    out << fmt::format("<DataSet index=\"{}\" name=\"{}\" file=\"{}\"/>\n", i, blocks[i].first,
                       blocks[i].second);
  out << "</vtkMultiBlockDataSet>\n</VTKFile>\n";
  out.commit();
}

PvdWriter::PvdWriter(std::string path) : path_(std::move(path)) {}

void PvdWriter::add(double time, const std::string& file) { entries_.emplace_back(time, file); }

void PvdWriter::write() const {
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n<Collection>\n";
  for (const auto& [t, f] : entries_)
    out += fmt::format("<DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}\"/>\n", t, f);
  out += "</Collection>\n</VTKFile>\n";
  write_file_atomically(path_, out);
}

}  // namespace flexfly::io
