# The hands shipped for the urdf_hand robot plugin (README.md here): the committed URDFs and meshes are what
# make_hands.py writes, byte for byte, and they are valid (a tree, joint limits, closed outward-facing STL meshes).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME hands.generated_and_valid COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_hands.py)
set_tests_properties(hands.generated_and_valid PROPERTIES LABELS unit)
