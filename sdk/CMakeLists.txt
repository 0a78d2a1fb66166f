# The kinelab SDK: public headers and libkinelab_sdk, shared by the host and every plugin.
# It depends on Eigen and Boost (headers) only; nothing of the host.
include(GenerateExportHeader)
include(CMakePackageConfigHelpers)

configure_file(cmake/sdk_version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/kinelab/sdk_version.hpp @ONLY)

# Sources: the core (sdk/src/*.cpp) and the shared numerical and I/O code plugins use
# (sdk/src/math, sdk/src/io).
file(GLOB KINELAB_SDK_SOURCES CONFIGURE_DEPENDS src/*.cpp src/math/*.cpp src/io/*.cpp)
add_library(kinelab_sdk SHARED ${KINELAB_SDK_SOURCES})
add_library(kinelab::sdk ALIAS kinelab_sdk)
set_target_properties(kinelab_sdk PROPERTIES
  EXPORT_NAME sdk
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
generate_export_header(kinelab_sdk
  BASE_NAME KINELAB_SDK
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/kinelab/sdk_export.hpp)
target_include_directories(kinelab_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(kinelab_sdk PUBLIC cxx_std_20)
# Boost.DLL header-only with std::filesystem; -ldl for dlopen.
target_compile_definitions(kinelab_sdk PUBLIC BOOST_DLL_USE_STD_FS)
target_link_libraries(kinelab_sdk PUBLIC Eigen3::Eigen Boost::headers ${CMAKE_DL_LIBS} Threads::Threads
                                  PRIVATE $<BUILD_INTERFACE:kinelab_warnings>)
# The triangulation kernels promise the same bits for a point whichever kernel (general or
# dense, 4 or 8 lanes, baseline, AVX2 or AVX-512) computes it: no FMA contraction (AVX-512
# has FMA instructions, and GNU C++ contracts by default). Their square roots of non-negative
# or NaN means need no errno, which lets them stay inline instructions.
set_source_files_properties(src/math/dlt_triangulation.cpp src/math/dlt_triangulation_dense.cpp
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")

include(cmake/kinelabPlugin.cmake)

# ---- install: find_package(kinelab) gives kinelab::sdk and kinelab_add_plugin() ----
set(KINELAB_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/kinelab)
install(TARGETS kinelab_sdk EXPORT kinelabTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT kinelabTargets NAMESPACE kinelab:: DESTINATION ${KINELAB_CMAKE_DIR})
configure_package_config_file(cmake/kinelabConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/kinelabConfig.cmake INSTALL_DESTINATION ${KINELAB_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/kinelabConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/kinelabConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/kinelabConfigVersion.cmake
              cmake/kinelabPlugin.cmake
        DESTINATION ${KINELAB_CMAKE_DIR})

# ---- the kinelab-manifest tool (lazy loading): built here, installed with the SDK and
# exported as kinelab::manifest, so kinelab_add_plugin() can run it in this tree and from the
# installed package alike ----
add_subdirectory(tools)
install(TARGETS kinelab_manifest EXPORT kinelabTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_subdirectory(render)
