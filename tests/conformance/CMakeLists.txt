# The conformance checks as a library (tests/conformance/*_conformance.h), so that a plugin's own
# test runs them with its own parameters: link optionher_conformance next to the libraries the
# plugin needs. It holds no plugin and no LibTorch code.
add_library(optionher_conformance OBJECT env_conformance.cc learner_conformance.cc gtest_names.cc)
target_include_directories(optionher_conformance PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(optionher_conformance PRIVATE ${OPTIONHER_WARNINGS})
target_link_libraries(optionher_conformance PUBLIC optionher_core GTest::gtest)

# The suites over the plugin registry. The env suite links every LibTorch-free library that can
# register envs, so each registered env is checked without being listed here; the toy env of the
# learner tests is checked with them.
set(env_libraries optionher_core optionher_conformance)
foreach(library optionher_envs optionher_plugins)
  if(TARGET ${library})
    list(APPEND env_libraries ${library})
  endif()
endforeach()
set(toy_env ${PROJECT_SOURCE_DIR}/plugins/option_critic/testing/toy_push_env.cc)
optionher_test(env_conformance_test SOURCES env_conformance_test.cc ${toy_env} LINK ${env_libraries})

# The learner suite: every algorithm × (no wrapper, each wrapper) × relabel strategy in the
# registry, on the toy env.
optionher_test(learner_conformance_test
  SOURCES learner_conformance_test.cc ${toy_env}
  LINK optionher_core optionher_conformance optionher_plugins optionher_learners)

# The checks' own test: a broken env fails them with messages that name the rule.
optionher_test(conformance_messages_test SOURCES conformance_messages_test.cc LINK optionher_core optionher_conformance)
