# Profiler programs: regions with known cycle counts (gap8_profile.h markers).
include("${CMAKE_CURRENT_SOURCE_DIR}/profile_tests.cmake")
