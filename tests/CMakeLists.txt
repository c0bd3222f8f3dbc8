# tests: Boost.Test unit tests (label unit). Minimal on this branch (issue 5,
# added mass and history force); the lead merges it with the main suite.
foreach(name test_added_mass_exact test_history)
  add_executable(${name} unit/${name}.cpp)
  target_link_libraries(${name} PRIVATE bouncekit_reduced Boost::unit_test_framework bouncekit_warnings)
  # GCC 12's -Wrestrict false positive (GCC PR 105329) fires inside the
  # std::string code that Boost.Test's data-driven cases instantiate.
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS unit)
endforeach()
