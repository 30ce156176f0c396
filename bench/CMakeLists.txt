# The engine benchmark (figures in docs/performance.md): `bench CASE N STEPS`.
add_executable(bench bench.cpp)
target_link_libraries(bench PRIVATE rainslide_engine)
