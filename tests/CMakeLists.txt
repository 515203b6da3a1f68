find_package(GTest REQUIRED)
include(GoogleTest)

function(bedload_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE bedload_engine GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE BEDLOAD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 30)
endfunction()

bedload_test(test_manifest unit test_manifest.cpp)
bedload_test(test_contact physics test_contact.cpp)
bedload_test(test_fluid physics test_fluid.cpp)
bedload_test(test_friction_periodic physics test_friction_periodic.cpp)
bedload_test(test_scene_run physics test_scene_run.cpp)

add_executable(test_fits test_fits.cpp)
target_link_libraries(test_fits PRIVATE bedload_analysis bedload_engine GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_fits PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
