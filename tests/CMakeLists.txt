# One test executable per module; ctest runs each test case (gtest_discover_tests).
include(GoogleTest)
set(ANTHROPLAN_DATA_DIR ${CMAKE_SOURCE_DIR}/data)
set(ANTHROPLAN_TEST_DATA_DIR ${CMAKE_SOURCE_DIR}/tests/data)

function(anthroplan_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE ANTHROPLAN_DATA_DIR="${ANTHROPLAN_DATA_DIR}"
    ANTHROPLAN_TEST_DATA_DIR="${ANTHROPLAN_TEST_DATA_DIR}" ANTHROPLAN_BINARY="$<TARGET_FILE:anthroplan>"
    ANTHROPLAN_MBM_DIR="${ANTHROPLAN_MBM_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

anthroplan_test(test_core SOURCES core/test_parallel.cpp core/test_zeroed_array.cpp core/test_trig.cpp core/test_pose.cpp core/test_once.cpp LIBS anthroplan_core Threads::Threads)
anthroplan_test(test_geometry SOURCES geometry/test_shape.cpp geometry/test_mesh_io.cpp geometry/test_exact_geometry.cpp
  LIBS anthroplan_geometry)
anthroplan_test(test_model SOURCES model/test_figure.cpp model/test_kinematics.cpp LIBS anthroplan_model)
anthroplan_test(test_collision SOURCES collision/test_collision_world.cpp collision/test_fast_vs_exact.cpp
  collision/test_motion_bound.cpp collision/test_ray_caster.cpp collision/test_hull_separation.cpp collision/test_distance_field.cpp
  collision/test_exact_replay.cpp
  LIBS anthroplan_scene)
anthroplan_test(test_scene SOURCES scene/test_scene.cpp LIBS anthroplan_scene)
anthroplan_test(test_cspace SOURCES cspace/test_group_search.cpp LIBS anthroplan_cspace)
anthroplan_test(test_planner SOURCES planner/test_planner.cpp LIBS anthroplan_io)
anthroplan_test(test_cli SOURCES cli/test_check.cpp LIBS anthroplan_core)
add_dependencies(test_cli anthroplan)
anthroplan_test(test_smoothing SOURCES smoothing/test_smoothing.cpp LIBS anthroplan_smoothing)
anthroplan_test(test_metrics SOURCES metrics/test_path_metrics.cpp LIBS anthroplan_metrics anthroplan_scene)
anthroplan_test(test_io SOURCES io/test_render.cpp LIBS anthroplan_io)
# export and render end to end; the .glb read back by an independent reader (Python, the glTF spec).
add_test(NAME IO.ExportAndRenderEndToEnd
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/io/test_motion_outputs.py $<TARGET_FILE:anthroplan>)
# plan --dump-cspace and the Cspace pictures (Debian's python3-matplotlib).
add_test(NAME IO.CspaceDumpDescribesTheSearchAndDraws
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/io/test_cspace_dump.py $<TARGET_FILE:anthroplan>)
# The web viewer in headless Chromium (make viewer builds the page; Debian's chromium, puppeteer-core from npm).
add_test(NAME Viewer.HeadlessChromiumPlaysAnExportedPlan
  COMMAND node ${CMAKE_SOURCE_DIR}/viewer/test/viewer_test.mjs ${CMAKE_BINARY_DIR}/viewer/index.html $<TARGET_FILE:anthroplan>)
anthroplan_test(test_baselines SOURCES baselines/test_ompl_planner.cpp LIBS anthroplan_baselines)
# The experiment runner end to end (Debian's python3 with python3-yaml).
add_test(NAME Experiments.SweepRecordsResumesAndTabulates
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/experiments/test_sweep.py $<TARGET_FILE:anthroplan>)
# The shipped sweeps (experiments/*.yaml) load and expand; the comparison sweeps run every OMPL planner, ten seeds.
add_test(NAME Experiments.ShippedSweepsLoadAndCompareEveryPlanner
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/experiments/test_sweep_files.py ${CMAKE_BINARY_DIR} $<TARGET_FILE:anthroplan>)
# The sweep's exports and workflow (python3-matplotlib, snakemake): OMPL benchmark logs read back as OMPL's
# ompl_benchmark_statistics.py reads them, the success plot, and the Snakemake workflow (dry runs of both profiles,
# then a tiny sweep under each).
add_test(NAME Experiments.OmplBenchmarkLogsReadBack
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/experiments/test_ompl_logs.py)
add_test(NAME Experiments.SuccessPlotCountsCertifiedRunsWithinBudget
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/experiments/test_success_plot.py)
add_test(NAME Experiments.WorkflowPlansShardsAndRunsUnderBothProfiles
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/experiments/test_workflow.py $<TARGET_FILE:anthroplan>)
# Every solved record of a sweep replayed by `anthroplan verify` (experiments/verify_records.py).
add_test(NAME Experiments.VerifyRecordsReplaysSolvedRecordsExactly
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/experiments/test_verify_records.py $<TARGET_FILE:anthroplan>)
# The problem generator: deterministic, checked, and the shipped sets in data/generated/ up to date.
add_test(NAME Experiments.GeneratedProblemsAreDeterministicCheckedAndShipped
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/experiments/test_generate_problems.py $<TARGET_FILE:anthroplan>)
# The paper profile's records as kept in results/ablations/ (experiments/archive_records.py): archive and restore.
add_test(NAME Experiments.ArchivedRecordsRestore
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/experiments/test_archive_records.py)
# The paper's tables reproduce from their records (numpy as the independent computation; python3-matplotlib
# brings it): medians and IQRs of synthetic records, and --check failing on a table that no longer matches.
add_test(NAME Experiments.PaperTablesMatchTheirRecords
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/experiments/test_paper_tables.py)
