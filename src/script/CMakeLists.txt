# The Lua scenario layer: sandboxed Lua 5.4, the scenario API, the schedule of callbacks.
add_library(rainslide_script
  script_error.cpp
  context.cpp
  sandbox.cpp
  pattern_match.cpp
  execution.cpp
  prelude.cpp
  bind_setup.cpp
  bind_schedule.cpp
  bind_state.cpp
  bind_control.cpp
  bind_sweep.cpp
  bind_session.cpp
  bind_intervene.cpp
  scenario.cpp)
target_include_directories(rainslide_script PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(rainslide_script PUBLIC rainslide_engine PkgConfig::LUA)
rainslide_precompile(rainslide_script)
