# Goal environments. The Fetch tasks (fetch/: their shared core and its Bullet and MuJoCo engines; fetch_*/: one task each)
# and the env commands form the LibTorch-free object library optionher_envs. Every child folder
# with a CMakeLists.txt adds itself: to optionher_envs, or with optionher_plugin(...) to the
# plugin library like any other plugin.
optionher_object_library(optionher_envs SOURCES LINK optionher_core optionher_bullet optionher_mujoco)

file(GLOB env_folders LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT env_folders)
foreach(folder ${env_folders})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()
