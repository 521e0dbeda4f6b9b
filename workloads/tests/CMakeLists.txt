include("${CMAKE_CURRENT_SOURCE_DIR}/tests.cmake")
