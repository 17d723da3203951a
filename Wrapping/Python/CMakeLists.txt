# The Python package `densecorr`: the wrapped VTK modules and a small
# high-level layer, laid out in the build tree as
# lib/python3/site-packages/densecorr/ (and installed the same way).
set(DENSECORR_PYTHON_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/site-packages"
  CACHE STRING "Where the Python package goes, relative to the build tree and the install prefix")
vtk_module_wrap_python(
  MODULES ${densecorr_modules}
  PYTHON_PACKAGE densecorr
  MODULE_DESTINATION "${DENSECORR_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_EXPORT DenseCorrPython
  INSTALL_HEADERS OFF
  BUILD_STATIC OFF
  TARGET DenseCorr::PythonModules)

set(package_dir "${CMAKE_BINARY_DIR}/${DENSECORR_PYTHON_DESTINATION}/densecorr")
set(densecorr_wrapped_python_modules "")
foreach(module IN LISTS densecorr_modules)
  get_property(library TARGET "${module}" PROPERTY OUTPUT_NAME)
  if(NOT library)
    string(REPLACE "DenseCorr::" "DenseCorr" library "${module}")
  endif()
  string(APPEND densecorr_wrapped_python_modules "from .${library} import *  # noqa: F401,F403\n")
endforeach()
# densecorr.batch() loads the app's library (Apps/densecorr) from the lib
# directory, which lies at the same place relative to the package in the
# build tree and in the install tree.
file(RELATIVE_PATH densecorr_app_library "${package_dir}"
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${CMAKE_SHARED_LIBRARY_PREFIX}densecorrApp${CMAKE_SHARED_LIBRARY_SUFFIX}")
set(python_sources __init__.py pipeline.py api.py batch.py)
foreach(source IN LISTS python_sources)
  configure_file("densecorr/${source}.in" "${package_dir}/${source}" @ONLY)
  install(FILES "${package_dir}/${source}" DESTINATION "${DENSECORR_PYTHON_DESTINATION}/densecorr")
endforeach()

# Sets PYTHONPATH and LD_LIBRARY_PATH for using the package from the build tree:
#   . build/densecorr-env.sh && /usr/bin/python3 -c "import densecorr"
configure_file(densecorr-env.sh.in "${CMAKE_BINARY_DIR}/densecorr-env.sh" @ONLY)
