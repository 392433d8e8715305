# Unit tests (label unit, seconds) and physics validation (label validation, minutes).
#
# Validation runs of a minute or more on 2 cores are left out of the default ctest run: LONG names
# them (a gtest filter, or * for the whole executable); they are registered with the labels
# validation and long, as <name>_long where the executable also has short tests, and they run only in
# a build configured with -DIMPULSE_LONG_TESTS=ON (`ctest --test-dir build -L long`). Otherwise
# ctest lists them as disabled.
option(IMPULSE_LONG_TESTS "Run the long validation tests (label long) with ctest" OFF)
function(impulse_test name label)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "LONG" "")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE impulse GTest::gtest_main impulse_warnings)
  target_compile_definitions(${name} PRIVATE
    IMPULSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" IMPULSE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_property(GLOBAL APPEND PROPERTY impulse_${label}_tests ${name})
  if(NOT arg_LONG STREQUAL "*")  # the short tests: all of them, or all but LONG's
    set(short_filter "")
    if(arg_LONG)
      set(short_filter --gtest_filter=-${arg_LONG})
    endif()
    add_test(NAME ${name} COMMAND ${name} ${short_filter})
    set_tests_properties(${name} PROPERTIES LABELS ${label})
  endif()
  if(arg_LONG)
    set(long_name ${name}_long)
    if(arg_LONG STREQUAL "*")
      set(long_name ${name})
    endif()
    add_test(NAME ${long_name} COMMAND ${name} --gtest_filter=${arg_LONG})
    set_tests_properties(${long_name} PROPERTIES LABELS "${label};long")
    if(NOT IMPULSE_LONG_TESTS)
      set_tests_properties(${long_name} PROPERTIES DISABLED TRUE)
    endif()
  endif()
endfunction()

impulse_test(kernels_test unit unit/kernels_test.cpp)
impulse_test(neighbours_test unit unit/neighbours_test.cpp)
impulse_test(parallel_test unit unit/parallel_test.cpp)
impulse_test(thread_governor_test unit unit/thread_governor_test.cpp)
impulse_test(eos_test unit unit/eos_test.cpp)
impulse_test(scene_test unit unit/scene_test.cpp)
impulse_test(options_test unit unit/options_test.cpp)
impulse_test(vtk_output_test unit unit/vtk_output_test.cpp)
target_link_libraries(vtk_output_test PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
impulse_test(run_failures_test unit unit/run_failures_test.cpp)
impulse_test(scene_fuzz_test unit unit/scene_fuzz_test.cpp)
impulse_test(viscous_operators_test unit unit/viscous_operators_test.cpp)
impulse_test(vector_rates_test unit unit/vector_rates_test.cpp)
impulse_test(momentum_test unit invariants/momentum_test.cpp)
impulse_test(momentum_3d_test unit invariants/momentum_3d_test.cpp)
impulse_test(threads_test unit invariants/threads_test.cpp)
impulse_test(checkpoint_test unit unit/checkpoint_test.cpp)
impulse_test(wall_leaks_test unit unit/wall_leaks_test.cpp)
impulse_test(boundary_pressure_test unit unit/boundary_pressure_test.cpp)
impulse_test(scenes_test unit smoke/scenes_test.cpp)
impulse_test(body_loads_test unit output/body_loads_test.cpp)
impulse_test(vorticity_grid_3d_test unit output/vorticity_grid_3d_test.cpp)
target_link_libraries(vorticity_grid_3d_test PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)

# The command-line program: bad input is one clear message and a non-zero exit code.
add_test(NAME cli_missing_scene COMMAND impulse_cli run ${PROJECT_SOURCE_DIR}/tests/data/does-not-exist.json)
set_tests_properties(cli_missing_scene PROPERTIES LABELS unit WILL_FAIL TRUE)
add_test(NAME cli_missing_scene_message COMMAND impulse_cli check ${PROJECT_SOURCE_DIR}/tests/data/does-not-exist.json)
set_tests_properties(cli_missing_scene_message PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "impulse: error: .*does-not-exist.json: cannot open the scene file")
add_test(NAME cli_bad_override_message COMMAND impulse_cli check ${PROJECT_SOURCE_DIR}/scenes/dam_break_2d.json
  --set /particle_spacing=0)
set_tests_properties(cli_bad_override_message PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "dam_break_2d.json: /particle_spacing: expected a number > 0, found the number 0")
add_test(NAME cli_check COMMAND impulse_cli check ${PROJECT_SOURCE_DIR}/scenes/dam_break_2d.json)
set_tests_properties(cli_check PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "particles +3200 fluid, 1908 wall, 5108 total")
# --print-pipeline: the artificial-viscosity dam break compiles one pair pass and no correction,
# stress, Bullet or vorticity pass; the corrected laminar + SPS variant of a coupled scene has them.
add_test(NAME cli_pipeline_artificial COMMAND impulse_cli run ${PROJECT_SOURCE_DIR}/scenes/dam_break_2d.json
  --print-pipeline --max-steps 0 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/cli_pipeline)
set_tests_properties(cli_pipeline_artificial PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "density rate \\+ forces +wendland_c2, artificial, uncorrected, open space, delta-SPH \\(Fourtakas\\)"
  FAIL_REGULAR_EXPRESSION "Bonet-Lok|stress|Bullet|vorticity  ")
# The kick-drift-kick scheme and extrapolated boundaries: the continuity sweep before the momentum
# sweep, the boundary-pressure pass after the equation of state, the last kick after the rates.
add_test(NAME cli_pipeline_kick_drift_kick COMMAND impulse_cli check ${PROJECT_SOURCE_DIR}/scenes/cylinder_entry_2d.json
  --set "/time={\"integrator\": \"kick_drift_kick\", \"cfl\": 0.8, \"end\": 0.1}")
set_tests_properties(cli_pipeline_kick_drift_kick PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "density rate +wendland_c2, no density diffusion, (SIMD [^,]+, [0-9]+ pairs a time|scalar), at the half step.*equation of state.*boundary pressure +extrapolated from the fluid \\(Adami et al. 2012\\), with the bodies' accelerations.*density rate \\+ forces.*loads on bodies.*kick +v\\^\\{n\\+1\\} = v\\^\\{n\\+1/2\\} \\+ dt/2 a\\^\\{n\\+1\\}")
add_test(NAME cli_pipeline_corrected COMMAND impulse_cli check ${PROJECT_SOURCE_DIR}/scenes/scott_russell_coupled_2d.json
  --set "/viscosity={\"model\": \"laminar_sps\", \"correction\": \"bonet_lok\"}")
set_tests_properties(cli_pipeline_corrected PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "Bonet-Lok \\+ viscous stress .*laminar \\(Lo & Shao\\) \\+ SPS, Bonet-Lok in the viscous term.*1 coupled \\(coupled ones by one Bullet step.*vorticity ")

impulse_test(dam_break_test validation validation/dam_break_test.cpp)
impulse_test(still_water_test validation validation/still_water_test.cpp)
impulse_test(elliptic_drop_test validation validation/elliptic_drop_test.cpp)
impulse_test(spinning_disc_test validation validation/spinning_disc_test.cpp)
impulse_test(taylor_green_test validation validation/taylor_green_test.cpp)
impulse_test(poiseuille_test validation validation/poiseuille_test.cpp)

impulse_test(bullet_world_test unit bodies/bullet_world_test.cpp)
impulse_test(shape_test unit bodies/shape_test.cpp)
impulse_test(solid_test unit bodies/solid_test.cpp)
impulse_test(closed_surface_test unit geometry/closed_surface_test.cpp)
impulse_test(coupling_test unit bodies/coupling_test.cpp)
impulse_test(motion_test unit bodies/motion_test.cpp)
impulse_test(floating_bodies_test validation validation/floating_bodies_test.cpp
  LONG FloatingBodies.BoxesSettleToTheArchimedesDraft:FloatingBodies.BoxesSettleToTheArchimedesDraftWithExtrapolatedPressure)
impulse_test(floating_bodies_3d_test validation validation/floating_bodies_3d_test.cpp LONG *)
impulse_test(sliding_wedge_3d_test validation validation/sliding_wedge_3d_test.cpp LONG *)
impulse_test(body_slabs_test validation validation/body_slabs_test.cpp LONG BodySlabs.FloatingBoxesGiveTheTwoDimensionalDrafts)
impulse_test(hinged_flap_test validation validation/hinged_flap_test.cpp)
impulse_test(fluid_sampler_test unit diagnostics/fluid_sampler_test.cpp)
impulse_test(impulsive_waves_test validation validation/impulsive_waves_test.cpp)
impulse_test(slamming_test validation validation/slamming_test.cpp
  LONG WedgeSlamming.ForceAndPressureConvergeTowardTheSimilaritySolution)

# The tests step their simulations themselves, without the program's thread governor
# (thread_governor.hpp), so their threads wait with a bounded spin (about 20 us here) instead of
# libgomp's milliseconds: tests that share the machine with other work then do not spin away its
# cores (docs/performance.md, "A shared machine").
get_property(impulse_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${impulse_tests} PROPERTIES ENVIRONMENT "GOMP_SPINCOUNT=1000")

# `cmake --build <dir> --target unit_tests` builds only what `ctest -L unit` runs (the sanitizer
# build in .ci/run needs no more).
get_property(impulse_unit_tests GLOBAL PROPERTY impulse_unit_tests)
add_custom_target(unit_tests DEPENDS ${impulse_unit_tests} impulse_cli)
