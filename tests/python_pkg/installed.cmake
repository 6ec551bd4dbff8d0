# cmake --install into WORK_DIR/prefix, then import the installed package from there (not from
# the build tree) and solve a scene: the installed _paths.py must find the installed library
# and CLI.  cmake -P script; arguments BUILD_DIR CONFIG WORK_DIR PYTHON SITEDIR SCENE.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --config ${CONFIG}
                        --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
set(code "import hyperbubble as hb, json, os, subprocess, sys
p = os.path.realpath
pre = p(sys.argv[1])
assert p(hb.__file__).startswith(pre), hb.__file__
assert p(hb._paths.LIBRARY).startswith(pre) and os.path.exists(hb._paths.LIBRARY), hb._paths.LIBRARY
assert p(hb._paths.CLI).startswith(pre) and os.path.exists(hb._paths.CLI), hb._paths.CLI
assert os.path.isdir(os.path.join(hb._paths.DERIVE_ROOT, 'derive')), hb._paths.DERIVE_ROOT
r = hb.run(hb.Scene.load(sys.argv[2]))
cli = json.loads(subprocess.run([hb._paths.CLI, 'run', sys.argv[2]], capture_output=True, check=True).stdout)
assert r.ok and r.summary == cli, (r.summary, cli)
print('installed package ok:', hb.__file__)
")
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONPATH
                        PYTHONPATH=${WORK_DIR}/prefix/${SITEDIR} PYTHONDONTWRITEBYTECODE=1
                        ${PYTHON} -c "${code}" ${WORK_DIR}/prefix ${SCENE}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed package failed: ${rc}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
