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
# The sanitizer build (Debug) compiles the engine at -O1: the tests spend most of their time in
# it, and -O1 runs them in less than half the time of -O0 with the same sanitizer checks. The
# rest stays at -O0, which compiles in about half the time of -O1.
if(RAINSLIDE_SANITIZE AND CMAKE_BUILD_TYPE STREQUAL "Debug")
  target_compile_options(rainslide_engine PRIVATE -O1)
endif()
