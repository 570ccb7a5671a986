# The libFuzzer targets; configured only with -DPDDLPLUS_FUZZ=ON and clang
# (see fuzz/run.sh, which also instruments the libraries they call):
#   fuzz_parser       the PDDL+ reader (parse, print, parse again)
#   fuzz_plan_reader  the plan reader, every dialect
#   fuzz_replay       the validator's replay of a plan on a small fixed task
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PDDLPLUS_FUZZ needs clang++ (libFuzzer)")
endif()
function(pddl_add_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()
pddl_add_fuzzer(fuzz_parser pddl_parser)
pddl_add_fuzzer(fuzz_plan_reader pddl_validator)
pddl_add_fuzzer(fuzz_replay pddl_validator)
