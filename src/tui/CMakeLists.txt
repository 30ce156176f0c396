# The terminal UI: draws snapshots into an off-screen cell buffer; a thin curses backend shows it.
add_library(rainslide_tui
  cell_buffer.cpp glyphs.cpp snapshot.cpp viewport.cpp views.cpp map.cpp layout.cpp history.cpp
  keys.cpp ui_state.cpp panels.cpp screen.cpp lanes.cpp theme.cpp terminal.cpp inspect.cpp)
target_include_directories(rainslide_tui PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_include_directories(rainslide_tui PRIVATE ${CURSES_INCLUDE_DIRS})
target_link_libraries(rainslide_tui PUBLIC rainslide_engine PRIVATE ${CURSES_LIBRARIES})
rainslide_precompile(rainslide_tui)
