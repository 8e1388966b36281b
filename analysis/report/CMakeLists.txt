# `optionher report`: tables, statistics and plots from a results tree. LibTorch-free.

# The binary finds the plot script through a path CMake writes into a generated source, so no
# tracked file names a machine path (`--plot-script` overrides it).
set(OPTIONHER_PLOT_SCRIPT ${PROJECT_SOURCE_DIR}/analysis/plot_curves.py)
set(OPTIONHER_PAPER_TABLE ${PROJECT_SOURCE_DIR}/analysis/report/paper_results.json)
configure_file(plot_script_location.cc.in ${CMAKE_CURRENT_BINARY_DIR}/plot_script_location.cc @ONLY)

optionher_object_library(optionher_report
  SOURCES
    statistics.cc
    smoothing.cc
    labels.cc
    results_tree.cc
    run_selection.cc
    unrecorded_value.cc
    report_model.cc
    format_common.cc
    format_markdown.cc
    format_csv.cc
    format_latex.cc
    format_json.cc
    formats.cc
    curves.cc
    diagnostics.cc
    reproduction.cc
    env_step_table.cc
    early_fork_table.cc
    process.cc
    plotting.cc
    ${CMAKE_CURRENT_BINARY_DIR}/plot_script_location.cc
    cmd_report.cc
  LINK optionher_core)

optionher_test(report_tests
  SOURCES
    testing/synthetic_tree.cc
    statistics_test.cc
    labels_test.cc
    run_selection_test.cc
    golden_test.cc
    plots_test.cc
    cli_report_test.cc
    env_step_table_test.cc
    early_fork_table_test.cc
  LINK optionher_core optionher_report)
add_dependencies(report_tests optionher)  # cli_report_test runs the binary
