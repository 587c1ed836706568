# Stage 5: the paper's tables and figures, regenerated from the public meshes (paper/README.md).
add_executable(osvp_paper paper_main.cpp paper_runs.cpp paper_tables.cpp)
target_link_libraries(osvp_paper PRIVATE osvp_analysis CLI11::CLI11)
target_compile_definitions(osvp_paper PRIVATE OSVP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
