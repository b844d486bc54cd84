# Pure-Python parts of the `toporoot` package, next to the wrapped modules.
set(_package_dir "${CMAKE_BINARY_DIR}/${TOPOROOT_PYTHON_DESTINATION}/toporoot")
configure_file(toporoot/__init__.py "${_package_dir}/__init__.py" @ONLY)
configure_file(toporoot/_helpers.py "${_package_dir}/_helpers.py" COPYONLY)
configure_file(toporoot/edits.py "${_package_dir}/edits.py" COPYONLY)
install(FILES "${_package_dir}/__init__.py" "${_package_dir}/_helpers.py" "${_package_dir}/edits.py"
  DESTINATION "${TOPOROOT_PYTHON_DESTINATION}/toporoot")
