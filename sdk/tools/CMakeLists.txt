# Build tools that ship with the SDK (not part of kinelab::sdk):
#   kinelab_sha256      SHA-256, shared by kinelab-manifest and the host (static, not installed)
#   kinelab-manifest    writes a plugin's manifest; kinelab_add_plugin() runs it (kinelab::manifest)
add_library(kinelab_sha256 STATIC common/sha256.cpp)
target_include_directories(kinelab_sha256 PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/common>)
target_compile_features(kinelab_sha256 PUBLIC cxx_std_20)
target_link_libraries(kinelab_sha256 PRIVATE $<BUILD_INTERFACE:kinelab_warnings>)
set_target_properties(kinelab_sha256 PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(kinelab_manifest manifest/main.cpp manifest/manifest_json.cpp)
add_executable(kinelab::manifest ALIAS kinelab_manifest)
# Boost.DLL is used directly (not only through the SDK's usage requirements).
target_compile_definitions(kinelab_manifest PRIVATE BOOST_DLL_USE_STD_FS)
target_link_libraries(kinelab_manifest PRIVATE kinelab::sdk kinelab_sha256 Boost::headers ${CMAKE_DL_LIBS}
                                       $<BUILD_INTERFACE:kinelab_warnings>)
set_target_properties(kinelab_manifest PROPERTIES
  OUTPUT_NAME kinelab-manifest
  EXPORT_NAME manifest
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
