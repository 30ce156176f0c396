# The app: the runner loop (shared by the view and headless runs), the CLI and main.
add_library(rainslide_app_core runner.cpp snapshot.cpp session.cpp snapshot_file.cpp headless.cpp cli.cpp
  live.cpp sweep.cpp terminal_text.cpp animate.cpp)
target_include_directories(rainslide_app_core PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(rainslide_app_core
  PUBLIC rainslide_engine rainslide_script rainslide_export rainslide_tui
  PRIVATE CLI11::CLI11)
target_compile_definitions(rainslide_app_core PRIVATE
  RAINSLIDE_VERSION="${PROJECT_VERSION}" RAINSLIDE_SOURCE_DIR="${RAINSLIDE_SOURCE_DIR}")

add_executable(rainslide main.cpp)
target_link_libraries(rainslide PRIVATE rainslide_app_core)
install(TARGETS rainslide)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/lua/" DESTINATION share/rainslide/lua)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/scenarios/" DESTINATION share/rainslide/scenarios)
rainslide_precompile(rainslide_app_core)
