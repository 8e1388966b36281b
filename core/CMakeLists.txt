# The LibTorch-free core: registry, parameters, manifests, env and learner interfaces, the run
# loop, files and logging. Nothing here may include LibTorch.
optionher_object_library(optionher_core
  SOURCES
    suggest.cc
    params.cc
    registry.cc
    rng.cc
    goal_env.cc
    hindsight.cc
    hindsight_pipeline.cc
    episode_outcome.cc
    json_text.cc
    manifest.cc
    atomic_file.cc
    progress.cc
    provenance.cc
    blas_check.cc
    folder_lock.cc
    run_folder.cc
    checkpoints.cc
    runner.cc
    cli/command.cc
    cli/options.cc
    cli/manifest_args.cc
  LINK nlohmann_json::nlohmann_json fmt::fmt Boost::program_options Threads::Threads)

# Code version, regenerated on every build (the file only changes when `git describe` does).
set(OPTIONHER_VERSION_CC ${CMAKE_CURRENT_BINARY_DIR}/code_version.cc)
add_custom_target(optionher_code_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${OPTIONHER_VERSION_CC} -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${OPTIONHER_VERSION_CC})
target_sources(optionher_core PRIVATE ${OPTIONHER_VERSION_CC})
add_dependencies(optionher_core optionher_code_version)
set_source_files_properties(provenance.cc PROPERTIES COMPILE_DEFINITIONS
  "OPTIONHER_TORCH_VERSION=\"${Torch_VERSION}\";OPTIONHER_BULLET_VERSION=\"${BULLET_VERSION_STRING}\";OPTIONHER_EIGEN_VERSION=\"${Eigen3_VERSION}\";OPTIONHER_JSON_VERSION=\"${nlohmann_json_VERSION}\";OPTIONHER_FMT_VERSION=\"${fmt_VERSION}\";OPTIONHER_BOOST_VERSION=\"${Boost_VERSION}\"")
