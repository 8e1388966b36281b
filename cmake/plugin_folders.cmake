# Plugin folders are discovered, not listed. optionher_add_plugin_folders(envs) adds every child
# folder of envs/ that has a CMakeLists.txt, in name order. The glob is CONFIGURE_DEPENDS: every
# build checks it again and re-runs the configure step when such a folder appears or goes away, so
# `scripts/test` and `scripts/run` build (and test) a new plugin folder on an existing build
# directory. A new source file in a folder is listed in that folder's CMakeLists.txt, and editing a
# CMakeLists.txt re-runs the configure step anyway.
function(optionher_add_plugin_folders parent)
  file(GLOB lists CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/${parent}
       ${PROJECT_SOURCE_DIR}/${parent}/*/CMakeLists.txt)
  list(SORT lists)
  foreach(list_file ${lists})
    get_filename_component(child ${list_file} DIRECTORY)
    add_subdirectory(${parent}/${child})
  endforeach()
endfunction()
