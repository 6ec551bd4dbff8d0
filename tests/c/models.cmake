# Generated models (issue #2): compiled C against mpmath tables, the paper and Table 1;
# a user model directory picked up with no other edit; generated/ fresh.
set(_hb_mt ${CMAKE_CURRENT_LIST_DIR})
add_executable(test_models ${_hb_mt}/test_models.c)
target_link_libraries(test_models PRIVATE hb_models ${CMOCKA_LIBRARIES} m)
target_include_directories(test_models PRIVATE ${CMOCKA_INCLUDE_DIR})
target_compile_options(test_models PRIVATE ${HB_WARNINGS})
target_compile_definitions(test_models PRIVATE HB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME models.test_models COMMAND test_models)
set_tests_properties(models.test_models PROPERTIES LABELS models TIMEOUT 300)

# generated/ must match derive/: the build regenerated the shipped models into the build tree.
# With the sympy generated/MANIFEST records, bytes; with another, numerical equivalence.
add_test(NAME derive.fresh
         COMMAND ${HB_PYTHON} ${_hb_mt}/../check_fresh.py ${HB_DERIVED}/shipped ${PROJECT_SOURCE_DIR}
                 --cc ${CMAKE_C_COMPILER})
set_tests_properties(derive.fresh PROPERTIES LABELS derive TIMEOUT 300)
# The other path: derive with an interpreter whose sympy differs (cmake/python.cmake found one),
# then the equivalence check.  A full derivation: minutes.
if(HB_OTHER_PYTHON)
  add_test(NAME derive.fresh_other_sympy
           COMMAND ${HB_OTHER_PYTHON} ${_hb_mt}/../check_fresh.py ${CMAKE_BINARY_DIR}/derived/other_sympy
                   ${PROJECT_SOURCE_DIR} --cc ${CMAKE_C_COMPILER} --regenerate)
  set_tests_properties(derive.fresh_other_sympy PROPERTIES LABELS "derive;extended" TIMEOUT 1200)
endif()

# A spec in a user directory becomes a model after a rebuild, with no other edit; rebuilds
# derive only the specs whose content changed.
add_test(NAME models.user_dir
         COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_BINARY_DIR}/user_dir_test
                 -DPYTHON=${HB_PYTHON} -P ${_hb_mt}/user_dir_test.cmake)
set_tests_properties(models.user_dir PROPERTIES LABELS "models;extended" TIMEOUT 900)

# The paper's errata, each proved symbolically (docs/errata.md).
add_test(NAME derive.errata COMMAND ${HB_PYTHON} -m unittest -v tests.python.test_errata
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(derive.errata PROPERTIES LABELS derive
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR};HB_CLI=$<TARGET_FILE:hyperbubble>")

# The CLI's model commands: numbers fixed by the closed forms.
if(TARGET hyperbubble)
  # neo-Hookean at L = 0.5: E = eta/2 (5 - 8 - 16) = -9.5e5 Pa, dE/dL = 2 eta (4 + 32) = 7.2e6 Pa
  add_test(NAME models.cli_elastic
           COMMAND hyperbubble elastic neo_hookean --set shear_modulus=1e5 --stretch 0.5)
  set_tests_properties(models.cli_elastic PROPERTIES LABELS models
    PASS_REGULAR_EXPRESSION "\"E\": -950000, \"dE_dL\": 7200000, ")
  add_test(NAME models.cli_elastic_bad_param COMMAND hyperbubble elastic neo_hookean --set nope=1 --stretch 2)
  set_tests_properties(models.cli_elastic_bad_param PROPERTIES LABELS models
    PASS_REGULAR_EXPRESSION "model 'neo_hookean' has no parameter 'nope'; expected shear_modulus")
  add_test(NAME models.cli_elastic_outside COMMAND hyperbubble elastic gent --stretch 3)
  set_tests_properties(models.cli_elastic_outside PROPERTIES LABELS models
    PASS_REGULAR_EXPRESSION "outside the valid interval \\(0.5325")
  add_test(NAME models.cli_models COMMAND hyperbubble models)
  set_tests_properties(models.cli_models PROPERTIES LABELS models
    PASS_REGULAR_EXPRESSION "arruda_boyce.*fung.*gent.*linear_elastic.*mooney_rivlin.*neo_hookean.*newtonian.*ogden.*quadratic_kv.*yang_church.*yeoh")
  add_test(NAME models.cli_models_json COMMAND hyperbubble models --json)
  set_tests_properties(models.cli_models_json PROPERTIES LABELS models
    PASS_REGULAR_EXPRESSION "\"name\": \"gent\".*\"parameters\": \\[\\{\"name\": \"shear_modulus\", \"unit\": \"Pa\", \"default\": 100000")
  add_test(NAME models.cli_verify COMMAND hyperbubble verify derive/models/mooney_rivlin.toml
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(models.cli_verify PROPERTIES LABELS models
    ENVIRONMENT "HB_PYTHON=${HB_PYTHON}"
    PASS_REGULAR_EXPRESSION "PASS  oracle.*OK: [0-9]+/[0-9]+ checks passed")
endif()
