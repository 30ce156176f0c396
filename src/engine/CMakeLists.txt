# The physics: depends on Eigen only, includes nothing else of ours.
add_library(rainslide_engine
  params.cpp param_table.cpp particles.cpp surface.cpp cell_list.cpp cell_grid.cpp simulation.cpp
  analytic.cpp)
target_include_directories(rainslide_engine PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(rainslide_engine PUBLIC Eigen3::Eigen)
