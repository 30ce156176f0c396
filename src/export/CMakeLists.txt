# Writing what the engine and stats produce: run folders read back, gnuplot .dat/.gp/.png plots
# (and the lead's CSV run writer / extended XYZ). Namespace rainslide::exporter.
add_library(rainslide_export
  # --- plotting side (reading run folders, .dat/.gp writing, gnuplot rendering) ---
  csv_table.cpp
  run_folder.cpp
  dat_file.cpp
  gnuplot_script.cpp
  gnuplot_process.cpp
  plot_support.cpp
  plots_timeseries.cpp
  plots_water.cpp
  plots_distributions.cpp
  plots_positions.cpp
  plots_aftershocks.cpp
  plots.cpp
  sweep_summary.cpp
  animate.cpp
  # --- run writer side ---
  run_writer.cpp
  folder_lock.cpp
  xyz.cpp
  vtk.cpp
)
target_include_directories(rainslide_export PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(rainslide_export
  PUBLIC rainslide_engine rainslide_stats Boost::iostreams Boost::filesystem
         nlohmann_json::nlohmann_json)
