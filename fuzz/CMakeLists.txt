# Fuzz targets (docs/reliability.md "Fuzzing"): each fuzz_<target>.cpp defines
# LLVMFuzzerTestOneInput. With -DRAINSLIDE_FUZZ=ON (clang, preset "fuzz") each is a libFuzzer
# executable; in every test build each is also a replay of its corpus (corpus/<target>/),
# registered with CTest, so the corpus is a regression suite under the sanitizers too.
set(rainslide_fuzz_targets xyz run_folder scenario)
# What each target reads. The export library also holds the plots (Boost, gnuplot): the
# libFuzzer build compiles only the reader's own files, which keeps the clang build short
# enough for CI; the replays link the libraries of the ordinary build.
set(export_dir "${PROJECT_SOURCE_DIR}/src/export")
set(rainslide_fuzz_sources_xyz "${export_dir}/xyz.cpp")
set(rainslide_fuzz_sources_run_folder "${export_dir}/run_folder.cpp" "${export_dir}/csv_table.cpp")
set(rainslide_fuzz_sources_scenario "")
set(rainslide_fuzz_libs_xyz rainslide_engine)
set(rainslide_fuzz_libs_run_folder rainslide_engine nlohmann_json::nlohmann_json)
set(rainslide_fuzz_libs_scenario rainslide_script)
set(rainslide_replay_libs_xyz rainslide_export)
set(rainslide_replay_libs_run_folder rainslide_export)
set(rainslide_replay_libs_scenario rainslide_script)

function(rainslide_fuzz_target name mode)
  set(exe fuzz_${name})
  if(mode STREQUAL "replay")
    set(exe replay_${name})
    add_executable(${exe} fuzz_${name}.cpp replay_main.cpp)
    target_link_libraries(${exe} PRIVATE ${rainslide_replay_libs_${name}})
  else()
    add_executable(${exe} fuzz_${name}.cpp ${rainslide_fuzz_sources_${name}})
    target_include_directories(${exe} PRIVATE "${PROJECT_SOURCE_DIR}/src")
    target_link_libraries(${exe} PRIVATE ${rainslide_fuzz_libs_${name}})
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  endif()
  target_compile_definitions(${exe} PRIVATE RAINSLIDE_LUA_DIR="${RAINSLIDE_SOURCE_DIR}/lua")
endfunction()

foreach(target IN LISTS rainslide_fuzz_targets)
  if(RAINSLIDE_FUZZ)
    rainslide_fuzz_target(${target} fuzz)
  endif()
  if(RAINSLIDE_BUILD_TESTS)
    rainslide_fuzz_target(${target} replay)
    set(extra_seeds)
    if(target STREQUAL "scenario")
      set(extra_seeds "${RAINSLIDE_SOURCE_DIR}/scenarios")  # the shipped scenarios, not copies
    endif()
    add_test(NAME "fuzz: ${target} corpus replays"
             COMMAND replay_${target} "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}" ${extra_seeds})
  endif()
endforeach()
