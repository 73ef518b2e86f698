add_subdirectory(replay)
add_subdirectory(viz)
add_subdirectory(cli)
