# tests: unit tests (Boost.Test), one executable per model, labelled for ctest -L.
add_executable(test_ehd unit/test_ehd.cpp)
target_link_libraries(test_ehd PRIVATE bouncekit_reduced Boost::unit_test_framework bouncekit_warnings)
add_test(NAME unit.ehd COMMAND test_ehd)
set_tests_properties(unit.ehd PROPERTIES LABELS unit)
