add_executable(overcoat main.cpp info_command.cpp field_command.cpp points_file.cpp)
target_link_libraries(overcoat PRIVATE overcoat_field CLI11::CLI11 nlohmann_json::nlohmann_json)
