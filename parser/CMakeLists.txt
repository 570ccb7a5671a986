# parser/: what a PDDL+ text is. Depends on nothing else in the project.
# The scanner and the grammar are generated at build time into the build dir.
bison_target(pddl_grammar grammar.yy ${CMAKE_CURRENT_BINARY_DIR}/grammar.cc
  DEFINES_FILE ${CMAKE_CURRENT_BINARY_DIR}/grammar.hh
  COMPILE_FLAGS "-Wall -Wcounterexamples")
flex_target(pddl_scanner scanner.ll ${CMAKE_CURRENT_BINARY_DIR}/scanner.cc)
add_flex_bison_dependency(pddl_scanner pddl_grammar)
# Generated code is not ours to keep warning-free.
set_source_files_properties(${BISON_pddl_grammar_OUTPUTS} ${FLEX_pddl_scanner_OUTPUTS}
  PROPERTIES COMPILE_OPTIONS "-Wno-unused-function;-Wno-sign-compare;-Wno-unused-parameter")

add_library(pddl_parser
  diagnostics.cc
  grammar_support.cc
  parse.cc
  printer.cc
  ${BISON_pddl_grammar_OUTPUTS}
  ${FLEX_pddl_scanner_OUTPUTS}
)
target_include_directories(pddl_parser PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR})

# pddl_parse FILE...: parse files, print diagnostics; exit 0, or 3 on bad input.
add_executable(pddl_parse tool/pddl_parse.cc)
target_link_libraries(pddl_parse PRIVATE pddl_parser)

