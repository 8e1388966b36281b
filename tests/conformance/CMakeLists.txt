# Conformance suites over the plugin registry. The env suite links every LibTorch-free library
# that can register envs, so each registered env is checked without being listed here.
set(env_libraries optionher_core)
foreach(library optionher_envs optionher_plugins)
  if(TARGET ${library})
    list(APPEND env_libraries ${library})
  endif()
endforeach()
optionher_test(env_conformance_test SOURCES env_conformance_test.cc LINK ${env_libraries})

# The learner suite: every algorithm × (no wrapper, each wrapper) × relabel strategy in the
# registry, on a tiny goal env of the learner tests.
optionher_test(learner_conformance_test
  SOURCES learner_conformance_test.cc ${PROJECT_SOURCE_DIR}/plugins/option_critic/testing/toy_push_env.cc
  LINK optionher_core optionher_plugins optionher_learners)
