# docs/plugins.md is `kinelab describe --all --markdown` over the stock bundle; this test
# fails when the committed file differs from what the built plugins declare.
if(NOT KINELAB_BUILD_PLUGINS)
  message(STATUS "tests/docs: KINELAB_BUILD_PLUGINS is OFF, the plugin reference test is not built")
  return()
endif()

kinelab_add_test(docs_plugins_reference_test SOURCES plugins_reference_test.cpp TIMEOUT 60)

# The reference is generated from every stock plugin: build them all before the test.
function(_kinelab_docs_collect_targets dir out)
  get_property(_targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(_subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(_sub IN LISTS _subdirs)
    _kinelab_docs_collect_targets(${_sub} _sub_targets)
    list(APPEND _targets ${_sub_targets})
  endforeach()
  set(${out} ${_targets} PARENT_SCOPE)
endfunction()
_kinelab_docs_collect_targets(${PROJECT_SOURCE_DIR}/plugins _kinelab_stock_plugins)
if(_kinelab_stock_plugins)
  add_dependencies(docs_plugins_reference_test ${_kinelab_stock_plugins})
endif()

# The contract pages name every data kind, StageContext method and fixed plane.
kinelab_add_test(docs_contract_test SOURCES docs_contract_test.cpp LIBRARIES kinelab::render TIMEOUT 60)
