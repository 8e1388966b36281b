optionher_plugin(SOURCES final.cc)
optionher_test(relabel_final_test SOURCES final_test.cc LINK optionher_core optionher_plugins)
