# core/ground: grounding, expression compilation, external functions, the corpus.
add_library(pddl_ext_test SHARED ext_test_lib.c)
target_include_directories(pddl_ext_test PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(pddl_ext_test PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ext)
add_library(pddl_ext_badabi SHARED ext_test_badabi.c)
target_include_directories(pddl_ext_badabi PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(pddl_ext_badabi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ext)
pddl_add_test(core_ground_test SOURCES ground_test.cc ground_compile_test.cc ground_values_test.cc LIBS pddl_core)
pddl_add_test(core_ground_external_test SOURCES ground_external_test.cc LIBS pddl_core)
add_dependencies(core_ground_external_test pddl_ext_test pddl_ext_badabi)
target_compile_definitions(core_ground_external_test PRIVATE
  PDDL_EXT_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/ext")
pddl_add_rover_test(core_ground_corpus_test SOURCES ground_corpus_test.cc LIBS pddl_core)
