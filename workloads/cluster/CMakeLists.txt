# Cluster programs: the 8-core cluster through the runtime's gap8_cluster.h.
include("${CMAKE_CURRENT_SOURCE_DIR}/cluster_tests.cmake")
