# kinelab::render (libkinelab_render): the geometry the render.* plugins share, with no
# graphics toolkit: the paper's axonometric projection (Yamada et al. 1987, eqs 1-3), named
# views of the three fixed planes, Cohen-Sutherland clipping by 4-bit region codes, zoom
# (a centre and a width, or a landmark to follow) and the mapping to a pane's pixels.
# Tested without a display (tests/render). Links the SDK core PUBLIC for Points3D.
#
# Installed and exported with the SDK package (find_package(kinelab) gives kinelab::render).
include(GenerateExportHeader)

# The SDK's version rule (kinelab/abi.hpp): while the major is 0 every minor is breaking, so
# the SONAME carries major.minor; sdk/CMakeLists.txt sets KINELAB_SOVERSION where it has the
# rule, and this directory inherits it.
if(DEFINED KINELAB_SOVERSION)
  set(KINELAB_RENDER_SOVERSION ${KINELAB_SOVERSION})
elseif(PROJECT_VERSION_MAJOR EQUAL 0)
  set(KINELAB_RENDER_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(KINELAB_RENDER_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()

file(GLOB KINELAB_RENDER_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(kinelab_render SHARED ${KINELAB_RENDER_SOURCES})
add_library(kinelab::render ALIAS kinelab_render)
set_target_properties(kinelab_render PROPERTIES
  EXPORT_NAME render
  VERSION ${PROJECT_VERSION}
  SOVERSION ${KINELAB_RENDER_SOVERSION}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
generate_export_header(kinelab_render
  BASE_NAME KINELAB_RENDER
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/kinelab/render/render_export.hpp)
target_include_directories(kinelab_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(kinelab_render PUBLIC cxx_std_20)
target_link_libraries(kinelab_render PUBLIC kinelab::sdk Eigen3::Eigen)
if(TARGET kinelab_warnings)
  target_link_libraries(kinelab_render PRIVATE $<BUILD_INTERFACE:kinelab_warnings>)
endif()

install(TARGETS kinelab_render EXPORT kinelabTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
