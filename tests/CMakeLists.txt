# Cross-cutting tests: core units (mirroring core/), conformance suites over the registry, and
# CLI integration. Plugin tests live next to their plugins.

# The binary with test-only plugins added (a learner that diverges on demand): end-to-end tests of
# `run` and `sweep` use it where no real plugin shows the behaviour at a chosen moment. Every
# other plugin and command is the same as in `optionher`.
add_executable(optionher_test_binary ${PROJECT_SOURCE_DIR}/core/cli/main.cc support/diverging_learner.cc)
target_include_directories(optionher_test_binary PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(optionher_test_binary PRIVATE ${OPTIONHER_WARNINGS})
target_link_libraries(optionher_test_binary PRIVATE ${OPTIONHER_ALL_OBJECTS})

# Tests that run it: OPTIONHER_TEST_BINARY names it.
function(optionher_uses_test_binary test)
  add_dependencies(${test} optionher_test_binary)
  target_compile_definitions(${test} PRIVATE OPTIONHER_TEST_BINARY="$<TARGET_FILE:optionher_test_binary>")
endfunction()

add_subdirectory(core)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/conformance/CMakeLists.txt)
  add_subdirectory(conformance)
endif()
add_subdirectory(cli)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sweep/CMakeLists.txt)
  add_subdirectory(sweep)
endif()
