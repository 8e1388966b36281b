# Reading results trees back: `optionher report` (tables, statistics, plots). LibTorch-free.
add_subdirectory(report)
