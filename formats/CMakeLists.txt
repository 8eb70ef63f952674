# Everything that touches bytes: input meshes, stage files (PLY + JSON sidecar), hashing, atomic writes.
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lq_formats STATIC ${srcs})
target_include_directories(lq_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lq_formats PUBLIC lq_util lq_mesh lq_metrics lq_normals lq_field lq_param lq_extract nlohmann_json::nlohmann_json OpenMeshCore OpenSSL::Crypto)
target_compile_definitions(lq_formats PRIVATE LQ_VERSION="${LQ_VERSION}" LQ_GIT="${LQ_GIT}")
