# The Python module's tests (tests/python/*.py, pytest) and the notebook
# examples/notebook.ipynb executed end to end (jupyter nbconvert --execute).
# They need the module (python/) and the command-line program, which they compare with.
if(KICKTRACK_PYTHON)
  set(kt_python_env
    "PYTHONPATH=$<TARGET_FILE_DIR:kicktrack_python>"
    "KICKTRACK_PYTHON_DIR=$<TARGET_FILE_DIR:kicktrack_python>"
    "KICKTRACK_CLI=$<TARGET_FILE:kicktrack_cli>"
    "KICKTRACK_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "PYTHONDONTWRITEBYTECODE=1")  # no __pycache__ in the source tree
  foreach(part api cli_equivalence bad_arrays calibrate_validate threads)
    add_test(NAME python_${part}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${part}.py)
    set_tests_properties(python_${part} PROPERTIES ENVIRONMENT "${kt_python_env}" TIMEOUT 300)
  endforeach()
  # two analyses in two threads are timed against one after the other: nothing else of the suite beside them
  set_tests_properties(python_threads PROPERTIES RUN_SERIAL TRUE)
  add_test(NAME python_notebook
    COMMAND ${Python3_EXECUTABLE} -m jupyter nbconvert --to notebook --execute --ExecutePreprocessor.timeout=120
            --output-dir ${CMAKE_CURRENT_BINARY_DIR}/notebook ${PROJECT_SOURCE_DIR}/examples/notebook.ipynb
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/examples)
  set_tests_properties(python_notebook PROPERTIES ENVIRONMENT "${kt_python_env}" TIMEOUT 300)
endif()
