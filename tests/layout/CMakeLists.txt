# The layout rules (check_layout.py): includes follow the layers, and no
# folder, file or function outgrows its limit.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME layout_includes COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.py
         ${PROJECT_SOURCE_DIR} includes)
add_test(NAME layout_sizes COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.py
         ${PROJECT_SOURCE_DIR} sizes)
