add_executable(anthroplan_bench collision_bench.cpp)
target_link_libraries(anthroplan_bench PRIVATE anthroplan_scene benchmark::benchmark)
target_compile_definitions(anthroplan_bench PRIVATE ANTHROPLAN_DATA_DIR="${CMAKE_SOURCE_DIR}/data"
  ANTHROPLAN_MBM_DIR="${ANTHROPLAN_MBM_DIR}")

add_executable(anthroplan_planner_bench planner_bench.cpp)
target_link_libraries(anthroplan_planner_bench PRIVATE anthroplan_baselines benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(anthroplan_planner_bench PRIVATE ANTHROPLAN_DATA_DIR="${CMAKE_SOURCE_DIR}/data")

add_executable(anthroplan_cspace_bench cspace_bench.cpp)
target_link_libraries(anthroplan_cspace_bench PRIVATE anthroplan_scene anthroplan_cspace benchmark::benchmark)
target_compile_definitions(anthroplan_cspace_bench PRIVATE ANTHROPLAN_DATA_DIR="${CMAKE_SOURCE_DIR}/data"
  ANTHROPLAN_MBM_DIR="${ANTHROPLAN_MBM_DIR}")
