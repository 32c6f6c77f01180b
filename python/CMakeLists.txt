# The `tiltlab` Python package: the pybind11 module `_tiltlab` (python/src, a thin layer
# over the library's calls, no policy of its own) plus the pure-Python front
# (python/tiltlab). Both land in build/python/tiltlab, so `PYTHONPATH=build/python`
# works without installing; `cmake --install build --component python` (scripts/build.sh)
# copies the package into the interpreter's site-packages (docs/python.md).
set(TILT_PYTHON_LIBS tilt_core tilt_io tilt_checkers tilt_analysis tilt_geometry tilt_plan tilt_smt tilt_generate
  tilt_render tilt_reductions tilt_bound_checkers tilt_reduction_checkers)
# The static libraries go into a shared object: position-independent code. Without
# semantic interposition GCC keeps inlining global functions as it does for the program.
set_target_properties(${TILT_PYTHON_LIBS} PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(lib ${TILT_PYTHON_LIBS})
  set_property(TARGET ${lib} APPEND PROPERTY COMPILE_OPTIONS -fno-semantic-interposition)
endforeach()

set(TILT_PY_OUT ${PROJECT_BINARY_DIR}/python/tiltlab)
# NO_EXTRAS: no link-time optimisation (the libraries are not LTO objects; it only slows the link).
pybind11_add_module(_tiltlab MODULE NO_EXTRAS src/module.cpp src/world.cpp src/questions.cpp)
target_include_directories(_tiltlab PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(_tiltlab PRIVATE ${TILT_PYTHON_LIBS} nlohmann_json::nlohmann_json Threads::Threads)
set_target_properties(_tiltlab PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TILT_PY_OUT})

# The pure-Python files are copied next to the module (listed, not globbed).
set(TILT_PY_FILES __init__.py __init__.pyi py.typed)
set(TILT_PY_COPIES)
foreach(f ${TILT_PY_FILES})
  add_custom_command(OUTPUT ${TILT_PY_OUT}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/tiltlab/${f} ${TILT_PY_OUT}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tiltlab/${f})
  list(APPEND TILT_PY_COPIES ${TILT_PY_OUT}/${f})
endforeach()
add_custom_target(tiltlab_python ALL DEPENDS ${TILT_PY_COPIES} _tiltlab)

# Install into the interpreter's own site folder for local packages: on Debian
# /usr/local/lib/python3.X/dist-packages (the posix_local scheme), elsewhere platlib.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
    "import sysconfig as s; n = 'posix_local' if 'posix_local' in s.get_scheme_names() else None; print(s.get_path('platlib', n) if n else s.get_path('platlib'))"
  OUTPUT_VARIABLE TILT_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(TILT_PYTHON_INSTALL_DIR "${TILT_PYTHON_SITE}" CACHE PATH "Where the python install component puts the tiltlab package")
install(DIRECTORY ${TILT_PY_OUT} DESTINATION ${TILT_PYTHON_INSTALL_DIR} COMPONENT python
  PATTERN "__pycache__" EXCLUDE)

# pytest suites (Debian's python3-pytest), one CTest test per file, run with the same
# interpreter on the build tree's package.
if(TILT_BUILD_TESTS)
  set(TILT_PY_TESTS world simulate questions paper_maps errors render interrupt examples)
  foreach(t ${TILT_PY_TESTS})
    add_test(NAME python_${t}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${t}.py)
    set_tests_properties(python_${t} PROPERTIES LABELS python TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;TILTLAB_EXE=$<TARGET_FILE:tiltlab>;TILT_SHARED_DIR=${TILT_SHARED_DIR};TILT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
