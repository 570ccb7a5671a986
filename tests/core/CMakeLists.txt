# core/ tests, one folder per core/ folder.
add_subdirectory(typecheck)
add_subdirectory(ground)
add_subdirectory(sim)
add_subdirectory(load)
add_subdirectory(policy)
