# The `osvp` command line.
add_executable(osvp main.cpp instance_commands.cpp formulation_flags.cpp visibility_commands.cpp
  plan_command.cpp capture_commands.cpp evaluate_command.cpp study_commands.cpp common_options.cpp)
target_link_libraries(osvp PRIVATE osvp_analysis CLI11::CLI11)
