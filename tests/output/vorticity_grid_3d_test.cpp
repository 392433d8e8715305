// The vorticity grid in 3D: a block of fluid turning rigidly at Omega about an axis along y has
// |omega| = 2 Omega everywhere. With the Bonet-Lok corrected velocity gradient (exact for a
// linear field) and Shepard interpolation (exact for a constant), every node a kernel support
// inside the block reads 2 Omega to round-off; the file has the grid's nodes, origin and spacing.
#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "impulse/run.hpp"
#include "impulse/scene/load_scene.hpp"

using namespace impulse;

TEST(VorticityGrid3d, RigidRotationReadsTwiceTheRate) {
  const double omega = 2.0;
  const auto settings = parse_scene<3>(nlohmann::json::parse(R"J({
    "dimension": 3,
    "domain": { "min": [0, 0, 0], "max": [0.4, 0.4, 0.4] },
    "particle_spacing": 0.02,
    "gravity": [0, 0, 0],
    "fluid_properties": { "sound_speed": 10 },
    "viscosity": { "model": "laminar", "kinematic_viscosity": 1e-6, "correction": "bonet_lok" },
    "time": { "end": 0.01 },
    "fluid": [ { "box": { "min": [0, 0, 0], "max": [0.4, 0.4, 0.4] },
                 "velocity": ["2*(z - 0.2)", 0, "-2*(x - 0.2)"] } ],
    "output": { "directory": "unused", "interval": 1,
                "vorticity_grid": { "times": [0], "box": { "min": [0.1, 0.1, 0.1], "max": [0.3, 0.3, 0.3] },
                                    "spacing": 0.05 } }
  })J"),
                                       "vorticity_grid_3d.json");
  Simulation<3> sim(settings);
  RunOptions options;
  options.output_directory = testing::TempDir() + "impulse_vorticity_grid_3d";
  options.quiet = true;
  options.max_steps = 1;
  std::ostringstream log;
  run(sim, options, log);
  const std::string file = options.output_directory + "/vorticity_grid_000000.vti";
  ASSERT_TRUE(std::filesystem::exists(file)) << log.str();
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0] * dims[1] * dims[2], 125);
  vtkDataArray* values = image->GetPointData()->GetArray("vorticity");
  vtkDataArray* fraction = image->GetPointData()->GetArray("fluid_fraction");
  ASSERT_NE(values, nullptr);
  ASSERT_NE(fraction, nullptr);
  double largest_error = 0.0;
  for (vtkIdType k = 0; k < values->GetNumberOfTuples(); ++k) {
    largest_error = std::max(largest_error, std::abs(values->GetTuple1(k) - 2.0 * omega));
    EXPECT_NEAR(fraction->GetTuple1(k), 1.0, 0.05);  // inside the fluid
  }
  std::printf("|omega| on 125 nodes: largest error %.2e 1/s against 2 Omega = %.1f 1/s\n", largest_error, 2.0 * omega);
  EXPECT_LT(largest_error, 1e-9 * omega);
}
