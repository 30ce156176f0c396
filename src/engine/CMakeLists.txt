# The physics: depends on Eigen (and the C++ threads) only, includes nothing else of ours.
add_library(rainslide_engine
  params.cpp param_table.cpp particles.cpp workers.cpp surface.cpp cell_list.cpp pair_loop.cpp motion.cpp cell_grid.cpp simulation.cpp
  interventions.cpp simulation_interventions.cpp
  analytic.cpp hydrology.cpp strength.cpp rest_forces.cpp catalog.cpp boundaries.cpp units.cpp)
target_include_directories(rainslide_engine PUBLIC "${PROJECT_SOURCE_DIR}/src")
find_package(Threads REQUIRED)
target_link_libraries(rainslide_engine PUBLIC Eigen3::Eigen Threads::Threads)
# sqrt need not set errno (nothing of ours reads it): lets the per-particle loops vectorise.
# Values are unchanged, so results stay bit-identical.
target_compile_options(rainslide_engine PRIVATE -fno-math-errno)
rainslide_precompile(rainslide_engine)
