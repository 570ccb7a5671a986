# planner/ tests.
pddl_add_test(planner_optimality_test SOURCES optimality_test.cc LIBS pddl_planner)
pddl_add_test(planner_model_test SOURCES model_test.cc LIBS pddl_planner)
add_dependencies(planner_model_test rover_power)
target_compile_definitions(planner_model_test PRIVATE
  ROVER_LIBRARY_DIR="$<TARGET_FILE_DIR:rover_power>")
pddl_add_test(planner_rover_test SOURCES rover_test.cc LIBS pddl_planner)
add_dependencies(planner_rover_test rover_power)
target_compile_definitions(planner_rover_test PRIVATE
  ROVER_LIBRARY_DIR="$<TARGET_FILE_DIR:rover_power>")
pddl_add_test(planner_dwell_landmark_test SOURCES dwell_landmark_test.cc LIBS pddl_planner)
add_dependencies(planner_dwell_landmark_test rover_power)
target_compile_definitions(planner_dwell_landmark_test PRIVATE
  ROVER_LIBRARY_DIR="$<TARGET_FILE_DIR:rover_power>")
pddl_add_test(planner_kinematic_bound_test SOURCES kinematic_bound_test.cc LIBS pddl_planner)
add_dependencies(planner_kinematic_bound_test rover_power)
target_compile_definitions(planner_kinematic_bound_test PRIVATE
  ROVER_LIBRARY_DIR="$<TARGET_FILE_DIR:rover_power>")
pddl_add_test(planner_stretch_schedule_test SOURCES stretch_schedule_test.cc LIBS pddl_planner)
add_dependencies(planner_stretch_schedule_test rover_power)
target_compile_definitions(planner_stretch_schedule_test PRIVATE
  ROVER_LIBRARY_DIR="$<TARGET_FILE_DIR:rover_power>")
