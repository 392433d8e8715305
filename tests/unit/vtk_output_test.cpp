// The .vtp files read back with VTK's own XML reader: points, one vertex cell per point,
// and the point data arrays with their values; the .pvd collection lists the frames.
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "impulse/output/vtk_writer.hpp"

using namespace impulse;

TEST(VtkOutput, FluidFrameReadsBackWithVtk) {
  ParticleSet<2> p;
  p.add(Vec<2>(0.1, 0.2), Vec<2>(1.0, -2.0), 1001.0, 0.4, Kind::fluid);
  p.add(Vec<2>(0.0, -0.01), Vec<2>(0.0, 0.0), 1000.0, 0.4, Kind::wall);
  p.add(Vec<2>(0.3, 0.4), Vec<2>(-0.5, 0.25), 999.0, 0.4, Kind::fluid);
  p.pressure = {12.5, 0.0, -3.0};
  const std::string dir = testing::TempDir() + "impulse_vtk";
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/fluid_000000.vtp";
  output::write_particles_vtp(file, p, Kind::fluid, OutputSettings<2>{});

  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_EQ(poly->GetNumberOfPoints(), 2);
  EXPECT_EQ(poly->GetNumberOfVerts(), 2);  // ParaView shows vertices on Apply
  double x[3];
  poly->GetPoint(1, x);
  EXPECT_DOUBLE_EQ(x[0], 0.3);
  EXPECT_DOUBLE_EQ(x[1], 0.4);
  auto* velocity = poly->GetPointData()->GetArray("velocity");
  ASSERT_NE(velocity, nullptr);
  EXPECT_EQ(velocity->GetNumberOfComponents(), 3);
  EXPECT_DOUBLE_EQ(velocity->GetComponent(0, 1), -2.0);
  EXPECT_DOUBLE_EQ(poly->GetPointData()->GetArray("pressure")->GetComponent(1, 0), -3.0);
  EXPECT_DOUBLE_EQ(poly->GetPointData()->GetArray("density")->GetComponent(0, 0), 1001.0);
  EXPECT_DOUBLE_EQ(poly->GetPointData()->GetArray("id")->GetComponent(1, 0), 2.0);

  std::ifstream raw(file, std::ios::binary);
  std::stringstream text;
  text << raw.rdbuf();
  EXPECT_NE(text.str().find("format=\"appended\""), std::string::npos);
  EXPECT_NE(text.str().find("compressor=\"vtkLZ4DataCompressor\""), std::string::npos);  // the default

  output::PvdCollection pvd(dir + "/fluid.pvd");
  pvd.add(0.0, "fluid_000000.vtp");
  pvd.add(0.01, "fluid_000001.vtp");
  std::ifstream collection(dir + "/fluid.pvd");
  std::stringstream pvd_text;
  pvd_text << collection.rdbuf();
  EXPECT_NE(pvd_text.str().find("timestep=\"0.01\" group=\"\" part=\"0\" file=\"fluid_000001.vtp\""),
            std::string::npos);
}

// Every compression the scene offers writes its own compressor into the file and reads back
// the values bit for bit.
TEST(VtkOutput, EveryCompressionReadsBackTheSameValues) {
  ParticleSet<2> p;
  for (int i = 0; i < 500; ++i)
    p.add(Vec<2>(0.01 * i, std::sin(0.1 * i)), Vec<2>(std::cos(0.3 * i), 0.0), 1000.0 + 0.01 * i, 0.4, Kind::fluid);
  const std::string dir = testing::TempDir() + "impulse_vtk_compression";
  std::filesystem::create_directories(dir);
  const std::pair<Compression, const char*> cases[] = {{Compression::lz4, "vtkLZ4DataCompressor"},
                                                       {Compression::zlib, "vtkZLibDataCompressor"},
                                                       {Compression::none, nullptr}};
  for (const auto& [compression, compressor] : cases) {
    OutputSettings<2> fields;
    fields.compression = compression;
    const std::string file = dir + "/fluid_" + std::to_string(static_cast<int>(compression)) + ".vtp";
    output::write_particles_vtp(file, p, Kind::fluid, fields);
    std::ifstream raw(file, std::ios::binary);
    std::stringstream text;
    text << raw.rdbuf();
    if (compressor)
      EXPECT_NE(text.str().find(std::string("compressor=\"") + compressor + "\""), std::string::npos) << compressor;
    else
      EXPECT_EQ(text.str().find("compressor="), std::string::npos);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    ASSERT_EQ(poly->GetNumberOfPoints(), 500);
    for (vtkIdType k = 0; k < 500; ++k) {
      double x[3];
      poly->GetPoint(k, x);
      EXPECT_EQ(x[1], p.position[k].y());
      EXPECT_EQ(poly->GetPointData()->GetArray("velocity")->GetComponent(k, 0), p.velocity[k].x());
      EXPECT_EQ(poly->GetPointData()->GetArray("density")->GetComponent(k, 0), p.density[k]);
    }
  }
}

// The point data are the registry's written fields that the settings select, in the registry's
// order and typed by their values, then the vorticity; nothing the scene did not ask for.
TEST(VtkOutput, WritesTheSelectedRegistryFieldsInOrder) {
  ParticleSet<2> p;
  p.add(Vec<2>(0.1, 0.2), Vec<2>(1.0, -2.0), 1001.0, 0.4, Kind::fluid);
  p.add(Vec<2>(0.3, 0.4), Vec<2>(-0.5, 0.25), 999.0, 0.4, Kind::fluid);
  const std::vector<double> vorticity{0.5, -1.5};
  const std::string dir = testing::TempDir() + "impulse_vtk_fields";
  std::filesystem::create_directories(dir);
  auto read = [&](const OutputSettings<2>& fields) {
    const std::string file = dir + "/fluid.vtp";
    output::write_particles_vtp(file, p, Kind::fluid, fields, vorticity);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    std::vector<std::string> names;
    vtkPointData* data = reader->GetOutput()->GetPointData();
    for (int a = 0; a < data->GetNumberOfArrays(); ++a) {
      names.push_back(data->GetArrayName(a));
      if (names.back() == "id") {
        EXPECT_EQ(data->GetArray(a)->GetDataType(), VTK_TYPE_INT64);
      }
      if (names.back() == "vorticity") {
        EXPECT_DOUBLE_EQ(data->GetArray(a)->GetComponent(1, 0), -1.5);
      }
    }
    return names;
  };
  OutputSettings<2> all;
  all.vorticity = true;
  EXPECT_EQ(read(all), (std::vector<std::string>{"velocity", "pressure", "density", "id", "vorticity"}));
  OutputSettings<2> some;
  some.velocity = some.pressure = false;
  EXPECT_EQ(read(some), (std::vector<std::string>{"density", "id"}));
  EXPECT_FALSE(some.selected("position"));  // a field the frames never write
}

// A frame written in pieces reads back as one data set: every particle once, in order.
TEST(VtkOutput, FrameInPiecesReadsBackWhole) {
  ParticleSet<2> p;
  for (int i = 0; i < 1000; ++i)
    p.add(Vec<2>(0.01 * i, 0.5), Vec<2>(i, 0.0), 1000.0, 0.4, i % 10 == 3 ? Kind::wall : Kind::fluid);
  const std::string dir = testing::TempDir() + "impulse_vtk_pieces";
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/fluid_000000.vtp";
  output::write_particles_vtp(file, p, Kind::fluid, OutputSettings<2>{}, {}, {}, 300);
  std::ifstream raw(file, std::ios::binary);
  std::stringstream text;
  text << raw.rdbuf();
  std::size_t pieces = 0;
  for (auto at = text.str().find("<Piece "); at != std::string::npos; at = text.str().find("<Piece ", at + 1)) ++pieces;
  EXPECT_EQ(pieces, 4u);  // 1000 entries, 300 a piece

  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_EQ(poly->GetNumberOfPoints(), 900);
  EXPECT_EQ(poly->GetNumberOfVerts(), 900);
  auto* id = poly->GetPointData()->GetArray("id");
  auto* velocity = poly->GetPointData()->GetArray("velocity");
  vtkIdType k = 0;
  for (int i = 0; i < 1000; ++i) {
    if (i % 10 == 3) continue;
    EXPECT_EQ(id->GetComponent(k, 0), i);
    EXPECT_EQ(velocity->GetComponent(k, 0), i);
    double x[3];
    poly->GetPoint(k, x);
    EXPECT_DOUBLE_EQ(x[0], 0.01 * i);
    ++k;
  }
  // Each vertex cell refers to its own point (the pieces' point ids are offset when joined).
  vtkNew<vtkIdList> cell;
  poly->GetVerts()->GetCellAtId(899, cell);
  EXPECT_EQ(cell->GetId(0), 899);
}

// A body's frame: only its particles (by id range), and its outline as one closed polyline.
TEST(VtkOutput, BodyParticlesAndOutlineReadBackWithVtk) {
  ParticleSet<2> p;
  for (int i = 0; i < 5; ++i) p.add(Vec<2>(0.1 * i, 0.0), Vec<2>::Zero(), 1000.0, 0.4, Kind::body);
  const std::string dir = testing::TempDir() + "impulse_vtk_body";
  std::filesystem::create_directories(dir);
  output::write_particles_vtp(dir + "/box_000000.vtp", p, Kind::body, OutputSettings<2>{}, {}, {1, 4});
  const std::vector<Vec<2>> square{Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(1, 1), Vec<2>(0, 1)};
  output::write_outline_vtp(dir + "/box_outline_000000.vtp", square);

  vtkNew<vtkXMLPolyDataReader> particles;
  particles->SetFileName((dir + "/box_000000.vtp").c_str());
  particles->Update();
  ASSERT_EQ(particles->GetOutput()->GetNumberOfPoints(), 3);  // ids 1, 2, 3
  EXPECT_DOUBLE_EQ(particles->GetOutput()->GetPointData()->GetArray("id")->GetComponent(0, 0), 1.0);

  vtkNew<vtkXMLPolyDataReader> outline;
  outline->SetFileName((dir + "/box_outline_000000.vtp").c_str());
  outline->Update();
  vtkPolyData* poly = outline->GetOutput();
  ASSERT_EQ(poly->GetNumberOfPoints(), 4);
  ASSERT_EQ(poly->GetNumberOfLines(), 1);
  vtkNew<vtkIdList> ids;
  poly->GetLines()->InitTraversal();
  poly->GetLines()->GetNextCell(ids);
  ASSERT_EQ(ids->GetNumberOfIds(), 5);
  EXPECT_EQ(ids->GetId(0), ids->GetId(4));  // closed
}

// The image data of a .vti file, read by `reader` (which owns it).
vtkImageData* read_image(vtkXMLImageDataReader* reader, const std::string& path) {
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

void expect_dimensions(vtkImageData* image, const std::array<int, 3>& expected) {
  int dims[3];
  image->GetDimensions(dims);
  for (int d = 0; d < 3; ++d) EXPECT_EQ(dims[d], expected[static_cast<std::size_t>(d)]) << "axis " << d;
}

TEST(VtkOutput, GridReadsBackWithVtk) {
  const std::string path = testing::TempDir() + "impulse_grid.vti";
  const int nx = 4, ny = 3;
  std::vector<double> omega(nx * ny), fraction(nx * ny, 1.0);
  for (int k = 0; k < nx * ny; ++k) omega[k] = 0.5 * k;
  const impulse::output::GridField fields[] = {{"vorticity", omega}, {"fluid_fraction", fraction}};
  impulse::output::write_grid_vti<2>(path, impulse::Vec<2>(0.1, -0.2), 0.05, {nx, ny}, fields);
  vtkNew<vtkXMLImageDataReader> reader;
  vtkImageData* image = read_image(reader, path);
  expect_dimensions(image, {nx, ny, 1});
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  EXPECT_DOUBLE_EQ(origin[0], 0.1);
  EXPECT_DOUBLE_EQ(origin[1], -0.2);
  EXPECT_DOUBLE_EQ(spacing[0], 0.05);
  vtkDataArray* read = image->GetPointData()->GetArray("vorticity");
  ASSERT_NE(read, nullptr);
  ASSERT_EQ(read->GetNumberOfTuples(), nx * ny);
  // Node (i, j) at index i + nx j: node (2, 1) holds value 0.5 * 6.
  EXPECT_DOUBLE_EQ(read->GetTuple1(2 + nx * 1), 3.0);
  ASSERT_NE(image->GetPointData()->GetArray("fluid_fraction"), nullptr);
}

// 3D: node (i, j, k) at index i + nx (j + ny k), origin and spacing as given.
TEST(VtkOutput, GridReadsBackWithVtkIn3d) {
  const std::string path = testing::TempDir() + "impulse_grid_3d.vti";
  const int nx = 4, ny = 3, nz = 2;
  std::vector<double> omega(nx * ny * nz);
  for (int k = 0; k < nx * ny * nz; ++k) omega[k] = 0.5 * k;
  const impulse::output::GridField fields[] = {{"vorticity", omega}};
  impulse::output::write_grid_vti<3>(path, impulse::Vec<3>(0.1, -0.2, 0.3), 0.05, {nx, ny, nz}, fields);
  vtkNew<vtkXMLImageDataReader> reader;
  vtkImageData* image = read_image(reader, path);
  expect_dimensions(image, {nx, ny, nz});
  double origin[3];
  image->GetOrigin(origin);
  EXPECT_DOUBLE_EQ(origin[2], 0.3);
  vtkDataArray* read = image->GetPointData()->GetArray("vorticity");
  ASSERT_NE(read, nullptr);
  // The value at the node nearest (0.1 + 2 dx, -0.2 + dy, 0.3 + dz): index 2 + 4 (1 + 3) = 18.
  double x[3] = {0.2, -0.15, 0.35};
  EXPECT_DOUBLE_EQ(read->GetTuple1(image->FindPoint(x)), 9.0);
}
