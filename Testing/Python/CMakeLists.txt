# Python tests: the `toporoot` package under Debian's system python3 (which
# sees ParaView's VTK), the CLI driven from Python, and the plugin in pvpython.
# Tests needing ../shared/data exit with 77 and show as skipped without it.
set(_pythonpath "${CMAKE_BINARY_DIR}/${TOPOROOT_PYTHON_DESTINATION}:${CMAKE_CURRENT_SOURCE_DIR}")
set(_environment
  "PYTHONPATH=${_pythonpath}"
  "TOPOROOT_DATA_DIR=${TOPOROOT_DATA_DIR}"
  "TOPOROOT_CLI=$<TARGET_FILE:toporoot>")

foreach(_name accuracy analysis architecture betti_oracle filters hostile nested reader real_data resolution cli simplify_oracle skeleton progress examples units docs slurm whorls edits)
  add_test(NAME python.${_name}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_${_name}.py")
  set_tests_properties(python.${_name} PROPERTIES
    ENVIRONMENT "${_environment}"
    SKIP_RETURN_CODE 77
    TIMEOUT 900)
endforeach()

if(TOPOROOT_USE_PARAVIEW)
  # --dr: the tester's own ParaView settings (a saved colour map, say) stay out.
  find_program(TOPOROOT_PVPYTHON pvpython REQUIRED)
  add_test(NAME pvpython.plugin
    COMMAND "${TOPOROOT_PVPYTHON}" --dr --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin.py" "${TOPOROOT_PLUGIN_FILE}")
  add_test(NAME pvpython.plugin_real_data
    COMMAND "${TOPOROOT_PVPYTHON}" --dr --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin.py" "${TOPOROOT_PLUGIN_FILE}" --real-data)
  add_test(NAME pvpython.edits
    COMMAND "${TOPOROOT_PVPYTHON}" --dr --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin_edits.py" "${TOPOROOT_PLUGIN_FILE}")
  find_program(TOPOROOT_PVSERVER pvserver REQUIRED)
  add_test(NAME pvpython.client_server
    COMMAND "${TOPOROOT_PVPYTHON}" --dr --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/test_client_server.py" "${TOPOROOT_PLUGIN_FILE}" "${TOPOROOT_PVSERVER}")
  find_program(TOPOROOT_XVFB_RUN xvfb-run REQUIRED)
  add_test(NAME pvpython.rendering
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run_with_xvfb.sh" "${TOPOROOT_XVFB_RUN}" "${TOPOROOT_PVPYTHON}" --dr
      "${CMAKE_CURRENT_SOURCE_DIR}/test_rendering.py" "${TOPOROOT_PLUGIN_FILE}"
      "${CMAKE_SOURCE_DIR}/Examples/ParaView/phantom_hierarchy.py" "${CMAKE_CURRENT_BINARY_DIR}/rendering")
  add_test(NAME pvpython.rendering_whorls
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run_with_xvfb.sh" "${TOPOROOT_XVFB_RUN}" "${TOPOROOT_PVPYTHON}" --dr
      "${CMAKE_CURRENT_SOURCE_DIR}/test_rendering_whorls.py" "${TOPOROOT_PLUGIN_FILE}"
      "${CMAKE_SOURCE_DIR}/Examples/ParaView/phantom_whorls.py" "${CMAKE_CURRENT_BINARY_DIR}/rendering")
  set_tests_properties(pvpython.plugin pvpython.plugin_real_data pvpython.edits pvpython.client_server
    pvpython.rendering pvpython.rendering_whorls PROPERTIES
    ENVIRONMENT "${_environment}"
    SKIP_RETURN_CODE 77
    TIMEOUT 600)
endif()
