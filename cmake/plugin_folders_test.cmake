# A plugin folder added to an already configured build is built by the next plain build, and one
# removed stops being built: a tiny project (no compiler) discovers its folders with
# optionher_add_plugin_folders, as the real one does, and is built, changed and built again.
#   cmake -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch dir> -DGENERATOR=<generator> -P plugin_folders_test.cmake
foreach(var SOURCE_DIR WORK_DIR GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "plugin_folders_test: pass -D${var}=...")
  endif()
endforeach()

set(project ${WORK_DIR}/project)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})

function(add_plugin name)
  # Each plugin "builds" by writing a marker file into the build directory.
  file(WRITE ${project}/plugins/${name}/CMakeLists.txt
       "add_custom_target(${name} ALL COMMAND \${CMAKE_COMMAND} -E touch \${CMAKE_BINARY_DIR}/built_${name})\n")
endfunction()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "plugin_folders_test: '${ARGN}' failed (${rc}):\n${out}")
  endif()
endfunction()

function(expect_built name expected)
  if(EXISTS ${build}/built_${name})
    set(built TRUE)
  else()
    set(built FALSE)
  endif()
  if(NOT built STREQUAL expected)
    message(FATAL_ERROR "plugin_folders_test: plugin folder '${name}' built: ${built}, expected ${expected}")
  endif()
endfunction()

# A plain build, as scripts/test runs it (no explicit configure step), from no markers.
function(build)
  file(GLOB markers ${build}/built_*)
  if(markers)
    file(REMOVE ${markers})
  endif()
  run(${CMAKE_COMMAND} --build ${build})
endfunction()

file(WRITE ${project}/CMakeLists.txt
     "cmake_minimum_required(VERSION 3.22)\nproject(plugin_folders_probe NONE)\n"
     "include(${SOURCE_DIR}/cmake/plugin_folders.cmake)\noptionher_add_plugin_folders(plugins)\n")
add_plugin(first)
file(MAKE_DIRECTORY ${project}/plugins/not_a_plugin)  # no CMakeLists.txt: skipped
run(${CMAKE_COMMAND} -S ${project} -B ${build} -G ${GENERATOR})
build()
expect_built(first TRUE)

# A new folder, then a CMakeLists.txt appearing in a folder that had none: plain builds only.
add_plugin(second)
build()
expect_built(second TRUE)
expect_built(first TRUE)
add_plugin(not_a_plugin)
build()
expect_built(not_a_plugin TRUE)
expect_built(first TRUE)

# A removed folder is no longer built (and does not break the build).
file(REMOVE_RECURSE ${project}/plugins/first)
build()
expect_built(first FALSE)
expect_built(second TRUE)

file(REMOVE_RECURSE ${WORK_DIR})
