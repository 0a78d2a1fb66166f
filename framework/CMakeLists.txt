# The host: kinelab_host (plugin loading, config checking, pipeline running) and the CLI.
file(GLOB KINELAB_HOST_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(REMOVE_ITEM KINELAB_HOST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
add_library(kinelab_host STATIC ${KINELAB_HOST_SOURCES})
target_include_directories(kinelab_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kinelab_host
  PUBLIC kinelab::sdk kinelab_sha256 yaml-cpp spdlog::spdlog
  PRIVATE ${CMAKE_DL_LIBS} Threads::Threads kinelab_warnings)
# Boost.DLL (plugin_registry) with std::filesystem paths and std::error_code.
target_compile_definitions(kinelab_host PRIVATE KINELAB_VERSION="${PROJECT_VERSION}" BOOST_DLL_USE_STD_FS)
set_target_properties(kinelab_host PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(kinelab src/main.cpp)
target_link_libraries(kinelab PRIVATE kinelab_host kinelab_warnings)
set_target_properties(kinelab PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS kinelab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
