# Cross-cutting tests: core units (mirroring core/), conformance suites over the registry, and
# CLI integration. Plugin tests live next to their plugins.
add_subdirectory(core)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/conformance/CMakeLists.txt)
  add_subdirectory(conformance)
endif()
add_subdirectory(cli)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sweep/CMakeLists.txt)
  add_subdirectory(sweep)
endif()
