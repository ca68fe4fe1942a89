add_executable(anthroplan_bench collision_bench.cpp)
target_link_libraries(anthroplan_bench PRIVATE anthroplan_scene benchmark::benchmark)
target_compile_definitions(anthroplan_bench PRIVATE ANTHROPLAN_DATA_DIR="${CMAKE_SOURCE_DIR}/data"
  ANTHROPLAN_MBM_DIR="${ANTHROPLAN_MBM_DIR}")
