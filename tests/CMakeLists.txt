# One Catch2 executable per layer, so each layer's tests build and run on their own.
function(rainslide_layer_tests layer)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/test_*.cpp")
  if(NOT sources)
    return()
  endif()
  add_executable(test_${layer} ${sources})
  target_link_libraries(test_${layer} PRIVATE ${ARGN} Catch2::Catch2WithMain)
  rainslide_precompile(test_${layer} <catch2/catch.hpp>)
  target_include_directories(test_${layer} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(test_${layer} PRIVATE
    RAINSLIDE_SOURCE_DIR="${RAINSLIDE_SOURCE_DIR}"
    RAINSLIDE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(RAINSLIDE_SANITIZE)
    # Tests that run full-size slopes to long horizons cut them short under the sanitizers
    # (each says how); the Release build asserts their outcomes.
    target_compile_definitions(test_${layer} PRIVATE RAINSLIDE_SANITIZE_BUILD=1)
  endif()
  catch_discover_tests(test_${layer} TEST_PREFIX "${layer}: " WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
endfunction()

rainslide_layer_tests(engine rainslide_engine)
rainslide_layer_tests(stats rainslide_stats)
rainslide_layer_tests(script rainslide_script)
rainslide_layer_tests(export rainslide_export)
rainslide_layer_tests(tui rainslide_tui)
rainslide_layer_tests(app rainslide_app_core)

# Shell tests that drive the real binary.
add_test(NAME "app: command line" COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/app/cli.sh" $<TARGET_FILE:rainslide>)
add_test(NAME "app: sweeps (local, resume, GNU Parallel, Slurm, collect)"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/app/sweep.sh" $<TARGET_FILE:rainslide>)
add_test(NAME "app: signals, say() floods and the budget (issue 13)"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/app/reliability.sh" $<TARGET_FILE:rainslide>)
if(RAINSLIDE_SANITIZE)
  set(rainslide_threads_args --short)
endif()
add_test(NAME "app: 1-4 threads give the same bytes; Sim 1's golden hash"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/app/threads.sh" $<TARGET_FILE:rainslide>
                 ${rainslide_threads_args})
add_test(NAME "bench: docs/performance.md's log, snapshot and band cases"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/app/bench_docs.sh" $<TARGET_FILE:bench>)
add_test(NAME "app: sessions and snapshot files" COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/app/resume.sh" $<TARGET_FILE:rainslide>)
add_test(NAME "app: animate and --vtk (GIF blocks, VTK via Python's xml.etree)"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/app/animate.sh" $<TARGET_FILE:rainslide>)
# 77: python3 or gnuplot missing (tools/install-deps.sh installs both).
set_tests_properties("app: animate and --vtk (GIF blocks, VTK via Python's xml.etree)"
  PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME "app: live view end-to-end (tmux)"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/app/tui_e2e.sh" $<TARGET_FILE:rainslide>
                 "${RAINSLIDE_SOURCE_DIR}/scenarios/sim1.lua")
# 77: tmux missing (tools/install-deps.sh installs it); the UI test drives real key presses.
set_tests_properties("app: live view end-to-end (tmux)" PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 180 RUN_SERIAL TRUE)
# The reading x claim table of docs/reproduction.md, at the paper's horizons; skipped (77) in
# the sanitizer build, where those runs would take many minutes.
if(RAINSLIDE_SANITIZE)
  set(reproduction_mode sanitize)
else()
  set(reproduction_mode full)
endif()
add_test(NAME "app: paper reproduction (reading x claim table)"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/app/reproduction.sh" $<TARGET_FILE:rainslide>
                 "${CMAKE_CURRENT_BINARY_DIR}/reproduction" ${reproduction_mode}
         WORKING_DIRECTORY "${RAINSLIDE_SOURCE_DIR}")
set_tests_properties("app: paper reproduction (reading x claim table)" PROPERTIES
  TIMEOUT 900 SKIP_RETURN_CODE 77)
add_test(NAME "app: docs/sweeps.md examples"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/app/sweep_docs.sh" $<TARGET_FILE:rainslide>
                 "${RAINSLIDE_SOURCE_DIR}" ${reproduction_mode})
set_tests_properties("app: docs/sweeps.md examples" PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
