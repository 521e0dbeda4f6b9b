# gap8sim: a cycle-approximate simulator of the GreenWaves GAP8 SoC.
#
# Builds the simulator library (gap8sim::gap8sim, with installed headers and a CMake package), the
# gap8sim command-line tool, the unit and program tests, the benchmark, and - with the GAP8 cross
# toolchain - the GAP8 programs under workloads/.
cmake_minimum_required(VERSION 3.25)
project(gap8sim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(GAP8SIM_WERROR "Treat warnings as errors (CI)" OFF)
option(GAP8SIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GAP8SIM_BUILD_TESTS "Build the tests" ON)
option(GAP8SIM_BUILD_WORKLOADS "Build the GAP8 programs in workloads/ (needs the cross toolchain)" ON)
option(GAP8SIM_FUZZ "Build the fuzz targets with libFuzzer (clang; the fuzz preset)" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBELF REQUIRED IMPORTED_TARGET libelf)

# Warnings and sanitizers for everything built for the host.
add_library(gap8sim_warnings INTERFACE)
target_compile_options(gap8sim_warnings INTERFACE -Wall -Wextra $<$<BOOL:${GAP8SIM_WERROR}>:-Werror>)
if(GAP8SIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GAP8SIM_FUZZ)
  # Everything is instrumented for libFuzzer's coverage but building a SoC (the same for every
  # input: tests/fuzz/coverage_ignorelist.txt); only the fuzz targets link its main.
  add_compile_options(-fsanitize=fuzzer-no-link
                      -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/coverage_ignorelist.txt)
endif()

configure_file(sim/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/sim/version.hpp @ONLY)

# The HTML pages' style sheets and scripts (sim/profile/html/), compiled into the library as text
# (--report-html, --power-html) and installed for tools/gap8sim-compare's page.
set(GAP8SIM_HTML_ASSETS palette.css page.css plot.js report.js compare.js)
set(html_asset_names kPaletteCss kPageCss kPlotJs kReportJs)
set(html_asset_files)
set(html_asset_pairs)
foreach(name file IN ZIP_LISTS html_asset_names GAP8SIM_HTML_ASSETS)
  if(name)
    list(APPEND html_asset_pairs "${name}=${CMAKE_CURRENT_SOURCE_DIR}/sim/profile/html/${file}")
  endif()
  list(APPEND html_asset_files ${CMAKE_CURRENT_SOURCE_DIR}/sim/profile/html/${file})
endforeach()
string(REPLACE ";" "|" html_asset_arg "${html_asset_pairs}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/sim/profile/html_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/sim/profile/html_assets.cpp
          -DNAMESPACE=gap8::profile::html "-DFILES=${html_asset_arg}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${html_asset_files} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the HTML pages' style sheets and scripts"
  VERBATIM)
install(FILES ${html_asset_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/gap8sim/html)
install(PROGRAMS tools/gap8sim-compare DESTINATION ${CMAKE_INSTALL_BINDIR})

# The simulator library. Each folder is one part of the chip: isa/ the instruction set, memory/ the
# memory system, sim/core the RI5CY core, sim/soc the SoC around it, sim/run one run from its
# specification to its reports (what the command line and the Python binding call).
add_library(libgap8sim STATIC
  cluster/cluster.cpp
  cluster/cluster_ctrl.cpp
  cluster/event_unit.cpp
  cluster/functional.cpp
  cluster/tcdm_interconnect.cpp
  cluster/tcdm_port.cpp
  dma/mchan.cpp
  dma/hyperbus_memories.cpp
  dma/udma.cpp
  dma/udma_streams.cpp
  isa/decoder.cpp
  isa/formats.cpp
  isa/hart.cpp
  isa/rv32i.cpp
  isa/rv32m.cpp
  isa/rvc.cpp
  isa/xpulpv2.cpp
  isa/xpulpv2_alu.cpp
  isa/xpulpv2_hwloop.cpp
  isa/xpulpv2_mem.cpp
  isa/xpulpv2_simd.cpp
  memory/address_space.cpp
  memory/icache.cpp
  memory/zeroed_array.cpp
  sim/core/core.cpp
  sim/core/perf_counters.cpp
  sim/core/superblock.cpp
  sim/core/timing.cpp
  sim/debug/gdb_server.cpp
  sim/debug/rsp.cpp
  sim/debug/target_description.cpp
  sim/elf_loader.cpp
  sim/file_io.cpp
  sim/power/decimal.cpp
  sim/power/operating_point.cpp
  sim/power/power_meter.cpp
  sim/power/power_model.cpp
  sim/power/power_params.cpp
  sim/power/power_report.cpp
  sim/profile/activity.cpp
  sim/profile/budget.cpp
  sim/profile/html_report.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/sim/profile/html_assets.cpp
  sim/profile/frames.cpp
  sim/profile/json.cpp
  sim/profile/profiler.cpp
  sim/profile/region_device.cpp
  sim/profile/functional_report.cpp
  sim/profile/report.cpp
  sim/run/power_setup.cpp
  sim/run/run_spec.cpp
  sim/run/runner.cpp
  sim/run/summary.cpp
  sim/symbols.cpp
  sim/trace.cpp
  sim/soc/apb_soc_ctrl.cpp
  sim/soc/gap8_soc.cpp
  sim/soc/stdout_device.cpp
  # the SoC around the cores (GAP8 SDK programs)
  sim/soc/fc_timer.cpp
  sim/soc/domain_clock.cpp
  sim/soc/fll.cpp
  sim/soc/peripheral_report.cpp
  sim/soc/pmu.cpp
  sim/soc/soc_event_generator.cpp
)
add_library(gap8sim::gap8sim ALIAS libgap8sim)
# Position-independent, so that the installed library links into shared objects too. The hot path
# is laid out for this build: without it, and with link-time optimisation, gap8sim runs more host
# instructions per simulated instruction (docs/performance.md, "Compiler options").
set_target_properties(libgap8sim PROPERTIES OUTPUT_NAME gap8sim EXPORT_NAME gap8sim POSITION_INDEPENDENT_CODE ON)
target_include_directories(libgap8sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/gap8sim>)
# nlohmann_json is public: sim/profile/json.hpp (the reports' JSON type) includes it.
target_link_libraries(libgap8sim PUBLIC fmt::fmt nlohmann_json::nlohmann_json PRIVATE PkgConfig::LIBELF $<BUILD_INTERFACE:gap8sim_warnings>)

add_executable(gap8sim tools/gap8sim/main.cpp tools/gap8sim/options.cpp)
target_link_libraries(gap8sim PRIVATE libgap8sim spdlog::spdlog Boost::program_options gap8sim_warnings)

# The core's execute loop: GCC's SLP vectoriser packs the per-instruction cycle and instret adds into
# SSE loads, a constant load and a store (6 instructions for 2 adds); without it the loop runs about
# 4 host instructions shorter per simulated instruction (callgrind, tools/bench/host_instructions.sh).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(sim/core/core.cpp PROPERTIES COMPILE_OPTIONS -fno-tree-slp-vectorize)
endif()

# The power model's parameters (sim/power/): found beside the gap8sim binary in the build tree, in
# share/gap8sim when installed, and in the source tree as the last resort.
configure_file(sim/power/gap8_power.json ${CMAKE_CURRENT_BINARY_DIR}/gap8_power.json COPYONLY)
set_source_files_properties(sim/power/power_params.cpp PROPERTIES COMPILE_DEFINITIONS
  GAP8SIM_POWER_SOURCE_PARAMS="${CMAKE_CURRENT_SOURCE_DIR}/sim/power/gap8_power.json")
install(FILES sim/power/gap8_power.json DESTINATION ${CMAKE_INSTALL_DATADIR}/gap8sim)

# Installation: the library, its headers and a CMake package (find_package(gap8sim)).
install(TARGETS libgap8sim EXPORT gap8simTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS gap8sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir isa memory sim sim/core sim/debug sim/power sim/profile sim/run sim/soc cluster dma)
  file(GLOB headers ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.hpp)
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gap8sim/${dir})
endforeach()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/sim/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gap8sim/sim)
install(EXPORT gap8simTargets NAMESPACE gap8sim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gap8sim)
configure_package_config_file(cmake/gap8simConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/gap8simConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gap8sim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gap8simConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gap8simConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/gap8simConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gap8sim)

# GAP8 programs, built with the cross toolchain as a separate CMake project.
set(GAP8SIM_WORKLOADS_DIR ${CMAKE_CURRENT_BINARY_DIR}/workloads)
set(GAP8SIM_HAVE_WORKLOADS OFF)
if(GAP8SIM_BUILD_WORKLOADS)
  find_program(GAP8_CROSS_GCC riscv64-unknown-elf-gcc)
  if(GAP8_CROSS_GCC)
    include(ExternalProject)
    ExternalProject_Add(workloads
      SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/workloads
      BINARY_DIR ${GAP8SIM_WORKLOADS_DIR}
      # No CMAKE_BUILD_TYPE: the toolchain file's -O2 is what the expected outputs and cycle
      # counts were made with.
      CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/workloads/cmake/riscv-gap8.cmake
      INSTALL_COMMAND ""
      BUILD_ALWAYS ON
      USES_TERMINAL_BUILD ON)
    set(GAP8SIM_HAVE_WORKLOADS ON)
  else()
    message(WARNING "riscv64-unknown-elf-gcc not found: the GAP8 programs in workloads/ and the tests "
                    "that run them are skipped. Install the cross toolchain with tools/setup.sh "
                    "(Debian packages gcc-riscv64-unknown-elf and picolibc-riscv64-unknown-elf).")
  endif()
endif()

add_subdirectory(tools/bench)
add_subdirectory(tools/python)
if(GAP8SIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GAP8SIM_BUILD_TESTS OR GAP8SIM_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(tools/gap8-objdump)
add_subdirectory(tools/dronet)
add_subdirectory(tools/deploy)
