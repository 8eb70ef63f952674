find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test helpers (generated meshes, paths to ../shared/data, running tools).
file(GLOB support_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(lq_test_support STATIC ${support_srcs})
target_include_directories(lq_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(lq_test_support PUBLIC lq_mesh GTest::gtest nlohmann_json::nlohmann_json)
get_filename_component(LQ_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
target_compile_definitions(lq_test_support PUBLIC
  LQ_SHARED_DATA="${LQ_SHARED_DATA}" LQ_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LQ_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
# A sanitizer build cannot run its tools under an address-space limit: the tests that use one
# see LQ_SANITIZED (lq::test::sanitized_build()) and say what they check instead.
if(LQ_SANITIZE)
  target_compile_definitions(lq_test_support PUBLIC LQ_SANITIZED=1)
endif()

# lq-testmesh: the generated test surfaces as OBJ files, to rerun a validity test by hand.
add_executable(lq-testmesh tools/testmesh.cpp)
target_link_libraries(lq-testmesh PRIVATE lq_test_support)

# One GoogleTest runner per module: tests/unit/<module>/*_test.cpp -> test_<module>.
set(module_deps_util lq_util)
set(module_deps_mesh lq_mesh)
set(module_deps_solver lq_solver)
set(module_deps_normals lq_normals)
set(module_deps_field lq_field)
set(module_deps_param lq_param)
set(module_deps_extract lq_extract)
set(module_deps_metrics lq_metrics)
set(module_deps_smooth lq_smooth)
set(module_deps_relax lq_relax)
set(module_deps_formats lq_formats)
set(module_deps_pipeline lq_core)
file(GLOB module_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${module_dirs})
  get_filename_component(module ${dir} NAME)
  file(GLOB test_srcs CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  if(test_srcs)
    add_executable(test_${module} ${test_srcs})
    target_link_libraries(test_${module} PRIVATE ${module_deps_${module}} lq_test_support GTest::gtest_main)
    gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
  endif()
endforeach()

# The extraction's unit tests also test its internal steps (copy merging) directly.
if(TARGET test_extract)
  target_include_directories(test_extract PRIVATE ${CMAKE_SOURCE_DIR}/libcommon/src/extract)
endif()

# End-to-end tests run the real executables: tests/e2e/*_test.cpp -> test_e2e.
file(GLOB e2e_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*_test.cpp)
if(e2e_srcs)
  add_executable(test_e2e ${e2e_srcs})
  target_link_libraries(test_e2e PRIVATE lq_formats lq_test_support GTest::gtest_main)
  file(GLOB tool_dirs LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/tools/lq-*)
  foreach(d ${tool_dirs})
    get_filename_component(t ${d} NAME)
    if(TARGET ${t})
      add_dependencies(test_e2e ${t})
    endif()
  endforeach()
  gtest_discover_tests(test_e2e DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endif()

# Mutation fuzzing of every tool (scripts/fuzz): a fixed seed, the bundled mesh, a few hundred
# cases; fails on any crash, hang, wrong exit code, uncaught exception or leftover file.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME fuzz COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/fuzz --cases 240 --seed 12 --no-shared
                             --bin ${CMAKE_BINARY_DIR}/bin)
  set_tests_properties(fuzz PROPERTIES LABELS fuzz TIMEOUT 600)
endif()

# The build graph is the include graph (tests/layout/include_graph_test.py): every module declares
# exactly the modules and libraries it includes.
if(Python3_Interpreter_FOUND)
  add_test(NAME include_graph COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layout/include_graph_test.py
                                      ${CMAKE_SOURCE_DIR})
  set_tests_properties(include_graph PROPERTIES LABELS unit)
endif()

# Batches (tests/batch/*_test.py, real executables): the HTML report in headless Chromium, the
# Snakemake workflow run locally, and the workflow through a one-node SLURM cluster started for
# the test (label cluster; it fails, with the reason, where the daemons cannot start).
if(Python3_Interpreter_FOUND)
  foreach(t report workflow cluster)
    add_test(NAME batch_${t} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/batch/${t}_test.py
                                     --bin ${CMAKE_BINARY_DIR}/bin)
    set_tests_properties(batch_${t} PROPERTIES LABELS ${t} TIMEOUT 1800 ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
  endforeach()
  # Each runs up to 2 jobs at once: run one at a time, so that neither waits for the other's cores.
  set_tests_properties(batch_cluster batch_workflow PROPERTIES RESOURCE_LOCK batch_cores)
endif()

# Benchmarks (not tests: never registered with ctest): tests/bench/<name>_bench.cpp -> bench_<name>.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "_bench$" "" name ${name})
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE lq_core lq_formats lq_test_support)
endforeach()
