# The `optionher` binary: the core commands plus every command and plugin the project libraries
# register. It links each library directly so no registration is dropped.
optionher_object_library(optionher_cli
  SOURCES cmd_list.cc cmd_validate.cc cmd_run.cc
  LINK optionher_core)
add_executable(optionher main.cc)
target_compile_options(optionher PRIVATE ${OPTIONHER_WARNINGS})
target_link_libraries(optionher PRIVATE ${OPTIONHER_ALL_OBJECTS})
set_target_properties(optionher PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
