# The numerical core, split into one static library per module so that a module
# builds (and is tested) without the others: lq_<name> from src/<name>/*.cpp.
function(lq_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  if(srcs)
    add_library(lq_${name} STATIC ${srcs})
    target_include_directories(lq_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(lq_${name} PUBLIC ${M_DEPS})
  else()
    add_library(lq_${name} INTERFACE)
    target_include_directories(lq_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(lq_${name} INTERFACE ${M_DEPS})
  endif()
  add_library(lq::${name} ALIAS lq_${name})
endfunction()

# DEPS are exactly the modules (and external libraries) a module's sources and headers include,
# so that the build graph is the include graph (tests/layout/include_graph_test.py checks it).
lq_module(util    DEPS Eigen3::Eigen Threads::Threads)
lq_module(mesh    DEPS lq_util OpenMeshCore)
lq_module(solver  DEPS lq_util lq_cholmod)
lq_module(normals DEPS lq_util lq_mesh lq_cholmod)
lq_module(field   DEPS lq_util lq_mesh lq_normals lq_solver)
lq_module(param   DEPS lq_util lq_mesh lq_field lq_solver)
lq_module(extract DEPS lq_util lq_mesh)
lq_module(metrics DEPS lq_util lq_mesh CGAL::CGAL)
lq_module(smooth  DEPS lq_util lq_mesh)
lq_module(relax   DEPS lq_util lq_mesh lq_field lq_metrics CGAL::CGAL)

add_library(lq_core INTERFACE)
target_link_libraries(lq_core INTERFACE lq_util lq_mesh lq_solver lq_normals lq_field lq_param lq_extract lq_metrics lq_smooth lq_relax)
