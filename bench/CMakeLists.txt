# The engine benchmark (figures in docs/performance.md): `bench CASE N STEPS [THREADS]`.
add_executable(bench bench.cpp)
target_link_libraries(bench PRIVATE rainslide_engine)
# The live view's frame cost at scale (snapshot + drawing, no terminal) and the live loop's pace:
# `view_bench N W H FRAMES [THREADS [SECONDS]]`.
add_executable(view_bench view.cpp)
target_link_libraries(view_bench PRIVATE rainslide_engine rainslide_tui)
