# Unit tests (GoogleTest, every tests/unit/*.cpp) and program tests (GAP8 ELFs run on gap8sim).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB GAP8SIM_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(gap8sim_unit_tests ${GAP8SIM_UNIT_SOURCES})
target_include_directories(gap8sim_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gap8sim_unit_tests PRIVATE libgap8sim GTest::gtest_main gap8sim_warnings)
target_compile_definitions(gap8sim_unit_tests PRIVATE
  GAP8SIM_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
  GAP8SIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(gap8sim_unit_tests DISCOVERY_TIMEOUT 60)
