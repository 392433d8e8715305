#include "impulse/output/vtk_writer.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "impulse/errors.hpp"

namespace impulse::output {

namespace {

// Every file: appended raw binary, compressed as the output settings ask. `connect` gives the
// writer its input.
template <class Writer, class Connect>
void write_xml_with(const std::string& path, Compression compression, Connect&& connect) {
  vtkNew<Writer> writer;
  writer->SetFileName(path.c_str());
  connect(*writer);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  switch (compression) {
    case Compression::lz4:
      writer->SetCompressorTypeToLZ4();
      break;
    case Compression::zlib:
      writer->SetCompressorTypeToZLib();
      break;
    case Compression::none:
      writer->SetCompressorTypeToNone();
      break;
  }
  if (writer->Write() != 1) throw SimulationError("cannot write " + path);
}

template <class Writer, class Data>
void write_xml(const std::string& path, Data* data, Compression compression) {
  write_xml_with<Writer>(path, compression, [&](Writer& writer) { writer.SetInputData(data); });
}

// The z coordinate of a point or vector in a file: 0 in 2D.
template <int Dim>
double z_of(const Vec<Dim>& v) {
  if constexpr (Dim == 3) return v[2];
  return 0.0;
}

// The point data array of one field at the particles `rows`, typed by the field's values:
// vectors as three components (z = 0 in 2D), doubles, 64-bit integers.
template <int Dim, class T>
vtkSmartPointer<vtkDataArray> point_array(const char* name, std::span<const T> values,
                                          std::span<const std::size_t> rows) {
  const auto count = static_cast<vtkIdType>(rows.size());
  if constexpr (std::is_same_v<T, Vec<Dim>>) {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(count);
    for (vtkIdType k = 0; k < count; ++k) {
      const Vec<Dim>& v = values[rows[k]];
      array->SetTuple3(k, v[0], v[1], z_of<Dim>(v));
    }
    return array;
  } else if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::int64_t>) {
    using Array = std::conditional_t<std::is_same_v<T, double>, vtkDoubleArray, vtkTypeInt64Array>;
    vtkNew<Array> array;
    array->SetName(name);
    array->SetNumberOfValues(count);
    for (vtkIdType k = 0; k < count; ++k) array->SetValue(k, values[rows[k]]);
    return array;
  } else {
    throw std::logic_error(std::string("the particle field ") + name + " is marked written but has no VTK array type");
  }
}

// The particles of one .vtp file, handed to the writer one block of the particle arrays at a
// time: the file holds one <Piece> per block (ParaView and VTK's reader join them), and a frame
// never holds a second copy of every particle.
template <int Dim>
class ParticlePieces : public vtkPolyDataAlgorithm {
 public:
  static ParticlePieces* New() { VTK_STANDARD_NEW_BODY(ParticlePieces); }
  vtkTypeMacro(ParticlePieces, vtkPolyDataAlgorithm)

  const ParticleSet<Dim>* particles = nullptr;
  Kind kind = Kind::fluid;
  const OutputSettings<Dim>* fields = nullptr;
  std::span<const double> vorticity;  // empty: not written
  IdRange ids;

 protected:
  ParticlePieces() { SetNumberOfInputPorts(0); }

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override {
    out->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
    return 1;
  }

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override {
    vtkInformation* info = out->GetInformationObject(0);
    const auto piece = static_cast<std::size_t>(info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()));
    const auto pieces =
        static_cast<std::size_t>(info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()));
    const std::size_t n = particles->size();
    fill(*vtkPolyData::GetData(info), n * piece / pieces, n * (piece + 1) / pieces);
    return 1;
  }

 private:
  // The selected particles among indices [begin, end), in arrays of the exact size: every field
  // of the registry marked written that the settings select, in the registry's order, then the
  // vorticity.
  void fill(vtkPolyData& poly, std::size_t begin, std::size_t end) const {
    const ParticleSet<Dim>& p = *particles;
    std::vector<std::size_t> rows;
    for (std::size_t i = begin; i < end; ++i)
      if (p.kind[i] == kind && p.id[i] >= ids.first && p.id[i] < ids.end) rows.push_back(i);
    const auto count = static_cast<vtkIdType>(rows.size());
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(count);
    vtkNew<vtkCellArray> vertices;
    vertices->AllocateExact(count, count);
    for (vtkIdType k = 0; k < count; ++k) {
      const Vec<Dim>& x = p.position[rows[k]];
      points->SetPoint(k, x[0], x[1], z_of<Dim>(x));
      vertices->InsertNextCell(1, &k);
    }
    poly.SetPoints(points);
    poly.SetVerts(vertices);
    p.for_each_field([&](const FieldInfo& info, const auto& values) {
      using T = typename std::decay_t<decltype(values)>::value_type;
      if (info.has(field::written) && fields->selected(info.name))
        poly.GetPointData()->AddArray(point_array<Dim, T>(info.name, values, rows));
    });
    if (!vorticity.empty()) poly.GetPointData()->AddArray(point_array<Dim, double>("vorticity", vorticity, rows));
    if (fields->selected("velocity")) poly.GetPointData()->SetActiveVectors("velocity");
  }
};

}  // namespace

template <int Dim>
void write_particles_vtp(const std::string& path, const ParticleSet<Dim>& p, Kind kind,
                         const OutputSettings<Dim>& fields, std::span<const double> vorticity, IdRange ids,
                         std::size_t particles_per_piece) {
  vtkNew<ParticlePieces<Dim>> source;
  source->particles = &p;
  source->kind = kind;
  source->fields = &fields;
  if (fields.vorticity && vorticity.size() == p.size()) source->vorticity = vorticity;
  source->ids = ids;
  const auto pieces = std::max<std::size_t>(1, (p.size() + particles_per_piece - 1) / particles_per_piece);
  write_xml_with<vtkXMLPolyDataWriter>(path, fields.compression, [&](vtkXMLPolyDataWriter& writer) {
    writer.SetInputConnection(source->GetOutputPort());
    writer.SetNumberOfPieces(static_cast<int>(pieces));
  });
}

template void write_particles_vtp<2>(const std::string&, const ParticleSet<2>&, Kind, const OutputSettings<2>&,
                                     std::span<const double>, IdRange, std::size_t);
template void write_particles_vtp<3>(const std::string&, const ParticleSet<3>&, Kind, const OutputSettings<3>&,
                                     std::span<const double>, IdRange, std::size_t);

void write_outline_vtp(const std::string& path, std::span<const Vec<2>> outline, Compression compression) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<vtkIdType>(outline.size() + 1));
  for (const auto& x : outline) lines->InsertCellPoint(points->InsertNextPoint(x.x(), x.y(), 0.0));
  lines->InsertCellPoint(0);  // closed
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetLines(lines);
  write_xml<vtkXMLPolyDataWriter>(path, poly.GetPointer(), compression);
}

void write_surface_vtp(const std::string& path, std::span<const Vec<3>> vertices,
                       std::span<const std::array<int, 3>> triangles, Compression compression) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& x : vertices) points->InsertNextPoint(x.x(), x.y(), x.z());
  vtkNew<vtkCellArray> polygons;
  for (const auto& t : triangles) {
    const vtkIdType ids[] = {t[0], t[1], t[2]};
    polygons->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetPolys(polygons);
  write_xml<vtkXMLPolyDataWriter>(path, poly.GetPointer(), compression);
}

template <int Dim>
void write_grid_vti(const std::string& path, const Vec<Dim>& origin, double spacing, const std::array<int, Dim>& nodes,
                    std::span<const GridField> fields, Compression compression) {
  vtkNew<vtkImageData> image;
  image->SetOrigin(origin.x(), origin.y(), Dim == 3 ? origin[Dim - 1] : 0.0);
  image->SetSpacing(spacing, spacing, spacing);
  image->SetDimensions(nodes[0], nodes[1], Dim == 3 ? nodes[Dim - 1] : 1);
  for (const auto& field : fields) {
    vtkNew<vtkDoubleArray> array;
    array->SetName(field.name.c_str());
    array->SetNumberOfValues(static_cast<vtkIdType>(field.values.size()));
    for (std::size_t k = 0; k < field.values.size(); ++k) array->SetValue(static_cast<vtkIdType>(k), field.values[k]);
    image->GetPointData()->AddArray(array);
  }
  write_xml<vtkXMLImageDataWriter>(path, image.GetPointer(), compression);
}

template void write_grid_vti<2>(const std::string&, const Vec<2>&, double, const std::array<int, 2>&,
                                std::span<const GridField>, Compression);
template void write_grid_vti<3>(const std::string&, const Vec<3>&, double, const std::array<int, 3>&,
                                std::span<const GridField>, Compression);

PvdCollection::PvdCollection(std::string path, std::optional<double> resume_at) : path_(std::move(path)) {
  if (!resume_at) return;
  // Our own format: one <DataSet timestep="t" ... file="f"/> per line.
  std::ifstream in(path_);
  const double last = *resume_at + 1e-12 * std::max(1.0, std::abs(*resume_at));
  for (std::string line; std::getline(in, line);) {
    const auto t = line.find("timestep=\""), f = line.find("file=\"");
    if (t == std::string::npos || f == std::string::npos) continue;
    const double time = std::strtod(line.c_str() + t + 10, nullptr);
    const auto end = line.find('"', f + 6);
    if (time <= last && end != std::string::npos) frames_.emplace_back(time, line.substr(f + 6, end - f - 6));
  }
}

void PvdCollection::add(double time, const std::string& file) {
  frames_.emplace_back(time, file);
  const std::string temporary = path_ + ".tmp";
  {
    std::ofstream out(temporary);
    out << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
    out << std::setprecision(10);
    for (const auto& [t, f] : frames_)
      out << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << f << "\"/>\n";
    out << "  </Collection>\n</VTKFile>\n";
    if (!out) throw SimulationError("cannot write " + temporary);
  }
  std::filesystem::rename(temporary, path_);  // atomic: readers never see half a file
}

}  // namespace impulse::output
