# Spec files -> verified, generated C (derive/).  See docs/design.md, "Derivation".
#
#  * generated/ (committed) holds the shipped models; the library compiles it.  The build never
#    writes there: it regenerates the shipped models into ${HB_DERIVED}/shipped whenever a spec or
#    a generator file changes, and the test derive.fresh diffs that against generated/.
#    `cmake --build build --target regenerate` is the one command that rewrites generated/.
#  * Models from HB_MODEL_DIRS are generated into ${HB_DERIVED}/user and compiled from there.

set(HB_DERIVED ${CMAKE_BINARY_DIR}/derived)
file(GLOB HB_GENERATOR_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/derive/*.py)
list(FILTER HB_GENERATOR_FILES EXCLUDE REGEX "/scene_[^/]*\\.py$")  # specialised-solver and sensitivity emitters (tests/c/fit.cmake checks hb_km_sens.h), not model inputs
list(FILTER HB_GENERATOR_FILES EXCLUDE REGEX "/tableaux\\.py$")  # Runge–Kutta tableaux (tests/c/rk.cmake checks them)
file(GLOB HB_SHIPPED_SPECS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/derive/models/*.toml)
list(SORT HB_SHIPPED_SPECS)

set(HB_USER_SPECS "")
foreach(_dir IN LISTS HB_MODEL_DIRS)
  if(NOT IS_DIRECTORY "${_dir}")
    message(FATAL_ERROR "HB_MODEL_DIRS: '${_dir}' is not a directory (expected a folder of *.toml model specs)")
  endif()
  file(GLOB _specs CONFIGURE_DEPENDS "${_dir}/*.toml")
  list(APPEND HB_USER_SPECS ${_specs})
endforeach()
list(SORT HB_USER_SPECS)

execute_process(COMMAND ${HB_PYTHON} -m derive list ${HB_SHIPPED_SPECS}
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE _names RESULT_VARIABLE _rc ERROR_VARIABLE _err OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "derive: cannot read the shipped specs:\n${_err}")
endif()
string(REPLACE "\n" ";" HB_SHIPPED_MODELS "${_names}")
set(_reserve "")
foreach(_n IN LISTS HB_SHIPPED_MODELS)
  list(APPEND _reserve --reserve ${_n})
endforeach()

set(_derive ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR} PYTHONDONTWRITEBYTECODE=1 ${HB_PYTHON} -m derive)

# Shipped models, regenerated into the build tree (input of the freshness test).
add_custom_command(
  OUTPUT ${HB_DERIVED}/shipped/stamp
  COMMAND ${_derive} generate --root ${PROJECT_SOURCE_DIR} --out ${HB_DERIVED}/shipped
          --table hb_registry_shipped --registry ${HB_DERIVED}/shipped/hb_registry_shipped.c
          --reference ${HB_DERIVED}/shipped/reference --manifest ${HB_DERIVED}/shipped/MANIFEST
          --docs ${HB_DERIVED}/shipped/models.md --stamp ${HB_DERIVED}/shipped/stamp ${HB_SHIPPED_SPECS}
  DEPENDS ${HB_SHIPPED_SPECS} ${HB_GENERATOR_FILES}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "derive: deriving and verifying the shipped models"
  VERBATIM)
add_custom_target(hb_derive_shipped ALL DEPENDS ${HB_DERIVED}/shipped/stamp)

# User models: generated into the build tree at build time (an empty registry when there are none).
# The stamp is the rule's output (the registry and headers are rewritten only when their text
# changes, so they cannot serve as outputs), and derive keeps each verified derivation in
# user-cache/ keyed by the spec's content: a build with no spec changed runs nothing, a touched
# spec is a hash check, an edited spec is the only one derived again.
set(HB_USER_REGISTRY ${HB_DERIVED}/user/hb_registry_user.c)
set(HB_USER_STAMP ${HB_DERIVED}/user-cache/stamp)
add_custom_command(
  OUTPUT ${HB_USER_STAMP}
  BYPRODUCTS ${HB_USER_REGISTRY}
  COMMAND ${_derive} generate --out ${HB_DERIVED}/user --table hb_registry_user
          --registry ${HB_USER_REGISTRY} --cache ${HB_DERIVED}/user-cache --stamp ${HB_USER_STAMP}
          ${_reserve} ${HB_USER_SPECS}
  DEPENDS ${HB_USER_SPECS} ${HB_GENERATOR_FILES}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "derive: user models from HB_MODEL_DIRS (only specs that changed are derived again)"
  VERBATIM)
add_custom_target(hb_derive_user DEPENDS ${HB_USER_STAMP})

# The one command that rewrites generated/ and docs/models.md.
add_custom_target(regenerate
  COMMAND ${_derive} generate --root ${PROJECT_SOURCE_DIR} --out ${PROJECT_SOURCE_DIR}/generated
          --table hb_registry_shipped --registry ${PROJECT_SOURCE_DIR}/generated/hb_registry_shipped.c
          --reference ${PROJECT_SOURCE_DIR}/generated/reference --manifest ${PROJECT_SOURCE_DIR}/generated/MANIFEST
          --docs ${PROJECT_SOURCE_DIR}/docs/models.md ${HB_SHIPPED_SPECS}
  COMMAND ${HB_PYTHON} ${PROJECT_SOURCE_DIR}/derive/tableaux.py
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR} PYTHONDONTWRITEBYTECODE=1 ${HB_PYTHON} -m derive.scene_sens
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR} PYTHONDONTWRITEBYTECODE=1 ${HB_PYTHON} -m derive.scene_thermal_jac
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "derive: rewriting generated/ and docs/models.md from derive/models/ (and generated/hb_rk_tableaux.h, generated/hb_km_sens.h, generated/hb_thermal_jac_pt.h)"
  VERBATIM)

add_library(hb_models STATIC
  ${PROJECT_SOURCE_DIR}/src/lib/hb_registry.c
  ${PROJECT_SOURCE_DIR}/generated/hb_registry_shipped.c
  ${HB_USER_REGISTRY})
target_include_directories(hb_models PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src/lib>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/generated>
  $<BUILD_INTERFACE:${HB_DERIVED}/user>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hyperbubble>)
target_compile_options(hb_models PRIVATE ${HB_WARNINGS})
set_target_properties(hb_models PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_dependencies(hb_models hb_derive_user)
target_link_libraries(hb_models PUBLIC m)
