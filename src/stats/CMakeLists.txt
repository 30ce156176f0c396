# Pure functions over arrays: histograms, fits, event statistics. No I/O. Depends on Eigen only.
add_library(rainslide_stats
  insufficient_data.cpp
  validation.cpp
  descriptive.cpp
  normal.cpp
  student_t.cpp
  least_squares.cpp
  optimize.cpp
  histogram.cpp
  fit_exponential.cpp
  fit_lognormal.cpp
  fit_power_law.cpp
  hurwitz_zeta.cpp
  fit_power_law_discrete.cpp
  autocorrelation.cpp
  event_statistics.cpp)
target_include_directories(rainslide_stats PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(rainslide_stats PUBLIC rainslide_engine Eigen3::Eigen)
rainslide_precompile(rainslide_stats)
