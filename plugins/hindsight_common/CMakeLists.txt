# Code the `her` and `2her` wrappers and the relabel strategies share.
optionher_plugin(SOURCES k_schedule.cc trajectory_filter.cc hindsight_wrapper.cc pick_range.cc)
optionher_test(hindsight_common_test
  SOURCES k_schedule_test.cc trajectory_filter_test.cc hindsight_wrapper_test.cc
  LINK optionher_core optionher_plugins)
