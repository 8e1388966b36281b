optionher_plugin(SOURCES episode.cc)
optionher_test(relabel_episode_test SOURCES episode_test.cc LINK optionher_core optionher_plugins)
