# Programs for the debugger and trace tests (tests/debug.cmake).
include("${CMAKE_CURRENT_SOURCE_DIR}/debug_tests.cmake")
