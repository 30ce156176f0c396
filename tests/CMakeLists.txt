# One Catch2 executable per layer, so each layer's tests build and run on their own.
function(rainslide_layer_tests layer)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/test_*.cpp")
  if(NOT sources)
    return()
  endif()
  add_executable(test_${layer} ${sources})
  target_link_libraries(test_${layer} PRIVATE ${ARGN} Catch2::Catch2WithMain)
  target_include_directories(test_${layer} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(test_${layer} PRIVATE
    RAINSLIDE_SOURCE_DIR="${RAINSLIDE_SOURCE_DIR}"
    RAINSLIDE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  catch_discover_tests(test_${layer} TEST_PREFIX "${layer}: " WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
endfunction()

rainslide_layer_tests(engine rainslide_engine)
rainslide_layer_tests(stats rainslide_stats)
rainslide_layer_tests(script rainslide_script)
rainslide_layer_tests(export rainslide_export)
rainslide_layer_tests(tui rainslide_tui)
rainslide_layer_tests(app rainslide_app_core)
