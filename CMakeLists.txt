cmake_minimum_required(VERSION 3.25)
project(impulse VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
option(IMPULSE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (for the unit tests)" OFF)
if(IMPULSE_SANITIZE)
  # -O1 with line tables only (-g1), as AddressSanitizer's documentation advises: at -O2 -g each
  # instrumented vector pass takes several minutes to compile.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1 -g1)
  add_compile_definitions(IMPULSE_VECTOR_AVX2_ONLY)  # src/fluid/vector_targets.hpp
  add_link_options(-fsanitize=address,undefined)
endif()
option(IMPULSE_NATIVE "Optimise for the build machine's CPU (-march=native); binaries are then not portable" OFF)

# Every dependency comes from a Debian 12 package (tools/install-deps.sh).
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(HWY REQUIRED IMPORTED_TARGET libhwy)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel IOXML IOGeometry FiltersCore)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(muparser REQUIRED)
find_package(GTest REQUIRED)

add_library(impulse_warnings INTERFACE)
target_compile_options(impulse_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(IMPULSE_NATIVE)
  target_compile_options(impulse_warnings INTERFACE -march=native)
endif()

add_library(impulse
  src/errors.cpp
  src/thread_governor.cpp
  src/simulation.cpp
  src/checkpoint.cpp
  src/checkpoint_file.cpp
  src/step/stage.cpp
  src/step/methods.cpp
  src/step/neighbour_passes.cpp
  src/step/rate_evaluation.cpp
  src/fluid/vector_rates.cpp
  src/fluid/vector_rates_stress.cpp
  src/fluid/vector_rates_single.cpp
  src/fluid/vector_gradients.cpp
  src/fluid/vector_lo_shao_corrected.cpp
  src/fluid/vector_instruction_sets.cpp
  src/neighbours/vector_search.cpp
  src/step/particle_passes.cpp
  src/step/body_motion.cpp
  src/integrators/sequences.cpp
  src/setup/initial_state.cpp
  src/boundaries/wall_condition.cpp
  src/boundaries/extrapolated_pressure.cpp
  src/bodies/bullet_setup.cpp
  src/scene/json_reader.cpp
  src/scene/load_scene.cpp
  src/scene/load_numerics.cpp
  src/scene/load_viscosity.cpp
  src/scene/load_output.cpp
  src/scene/geometry.cpp
  src/geometry/closed_surface.cpp
  src/geometry/prism.cpp
  src/scene/lattice.cpp
  src/scene/expression.cpp
  src/output/vtk_writer.cpp
  src/output/progress.cpp
  src/output/diagnostics_csv.cpp
  src/output/body_csv.cpp
  src/output/body_pressure_csv.cpp
  src/output/csv_file.cpp
  src/output/surface_csv.cpp
  src/output/output_series.cpp
  src/diagnostics/fluid_sampler.cpp
  src/run.cpp
  src/diagnostics/conservation.cpp
  src/bodies/shape.cpp
  src/bodies/solid.cpp
  src/bodies/body.cpp
  src/bodies/bullet_world.cpp
  src/scene/load_bodies.cpp
  src/scene/scene_readers.cpp
)
target_include_directories(impulse PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Highway's per-instruction-set compilation includes src/fluid/vector_rates*.cpp again by that path.
# The vector neighbour search tests distances with the scalar search's arithmetic: no fused
# multiply-adds, so both build the same lists (neighbours/vector_search.hpp).
set_source_files_properties(src/neighbours/vector_search.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_include_directories(impulse PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impulse
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML VTK::IOGeometry VTK::FiltersCore muparser::muparser PkgConfig::BULLET PkgConfig::HWY impulse_warnings)

add_executable(impulse_cli src/cli/main.cpp)
set_target_properties(impulse_cli PROPERTIES OUTPUT_NAME impulse)
target_link_libraries(impulse_cli PRIVATE impulse CLI11::CLI11 impulse_warnings)

# Micro-benchmarks of the hot passes (tools/bench/): measured, never part of the tests.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(impulse_microbench tools/bench/microbench.cpp)
  target_link_libraries(impulse_microbench PRIVATE impulse benchmark::benchmark impulse_warnings)
  # The same benchmarks with the passes in single precision, to measure what that would gain.
  add_executable(impulse_float_probe tools/bench/single_precision_probe.cpp)
  target_include_directories(impulse_float_probe PRIVATE include)
  target_compile_options(impulse_float_probe PRIVATE -fsingle-precision-constant)
  target_link_libraries(impulse_float_probe PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX benchmark::benchmark)
else()
  message(STATUS "Google Benchmark not found: impulse_microbench is not built (apt-get install libbenchmark-dev)")
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
