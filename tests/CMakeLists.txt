# Unit tests (label unit, seconds) and physics validation (label validation, minutes).
function(impulse_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE impulse GTest::gtest_main impulse_warnings)
  target_compile_definitions(${name} PRIVATE
    IMPULSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" IMPULSE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${label})
endfunction()
