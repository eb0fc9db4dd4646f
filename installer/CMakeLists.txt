# Installation and the Debian package (`cpack -G DEB` in the build folder): the three
# executables, the simulated OpenXR runtime with its manifest, the instrument definitions
# (instruments/CMakeLists.txt), the desktop entry, the icon, the AppStream metainfo, the
# man pages and the Debian changelog and copyright. Translations are compiled into the
# dashboard (app/CMakeLists.txt), so there are no translation files to install.
include(GNUInstallDirs)

set(EGOREACH_HOMEPAGE_URL "https://egoreach.org" CACHE STRING
  "The product's home page (package metadata and AppStream)")
set(EGOREACH_SCREENSHOT_URL "${EGOREACH_HOMEPAGE_URL}/screenshots" CACHE STRING
  "Where the AppStream screenshots (docs/screenshots) are published")
set(EGOREACH_PACKAGE_MAINTAINER "EgoReach developers <maintainers@egoreach.org>" CACHE STRING
  "The Debian package's maintainer")
set(app_id org.egoreach.EgoReach)
set(out ${CMAKE_CURRENT_BINARY_DIR})

install(TARGETS egoreach egoreach-cli egoreach-play RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Symbols resolved at load time, so the relocations become read-only (lintian's bindnow).
foreach(target egoreach egoreach-cli egoreach-play egoreach_simxr)
  target_link_options(${target} PRIVATE -Wl,-z,relro,-z,now)
endforeach()

# The simulated runtime is a plug-in of the OpenXR loader, not a library to link: a private
# folder (one level below lib/egoreach, so that the package does not run ldconfig for it). Its manifest goes to the data folder and names the library relative to itself, so
# XR_RUNTIME_JSON=<prefix>/share/egoreach/egoreach-simxr.json works under any prefix. It is
# never made the system's active runtime: a clinic's headset stays the default.
set(simxr_lib_dir ${CMAKE_INSTALL_LIBDIR}/egoreach/openxr)
set(simxr_manifest_dir ${CMAKE_INSTALL_DATADIR}/egoreach)
install(TARGETS egoreach_simxr LIBRARY DESTINATION ${simxr_lib_dir})
file(RELATIVE_PATH simxr_library_path /prefix/${simxr_manifest_dir}
  /prefix/${simxr_lib_dir}/${CMAKE_SHARED_MODULE_PREFIX}egoreach_simxr${CMAKE_SHARED_MODULE_SUFFIX})
file(GENERATE OUTPUT ${out}/egoreach-simxr.json CONTENT
"{
    \"file_format_version\": \"1.0.0\",
    \"runtime\": {
        \"name\": \"EgoReach simulated runtime\",
        \"library_path\": \"${simxr_library_path}\"
    }
}
")
install(FILES ${out}/egoreach-simxr.json DESTINATION ${simxr_manifest_dir})

# Desktop integration (freedesktop.org: desktop entry, hicolor icon theme, AppStream).
install(FILES ${app_id}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
configure_file(${app_id}.metainfo.xml.in ${out}/${app_id}.metainfo.xml @ONLY)
install(FILES ${out}/${app_id}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${app_id}.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
find_program(EGOREACH_RSVG_CONVERT rsvg-convert REQUIRED)
set(icon_pngs)
foreach(size 16 32 48 64 128 256)
  set(png ${out}/icons/${size}x${size}/${app_id}.png)
  add_custom_command(OUTPUT ${png}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out}/icons/${size}x${size}
    COMMAND ${EGOREACH_RSVG_CONVERT} -w ${size} -h ${size}
      -o ${png} ${CMAKE_CURRENT_SOURCE_DIR}/${app_id}.svg
    DEPENDS ${app_id}.svg VERBATIM)
  list(APPEND icon_pngs ${png})
  install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()

# Man pages and the Debian changelog, compressed as Debian policy asks (gzip -9n: no name,
# no time stamp, so the package is reproducible).
find_program(EGOREACH_GZIP gzip REQUIRED)
set(compressed)
function(egoreach_gzip source output)
  add_custom_command(OUTPUT ${output}
    COMMAND ${EGOREACH_GZIP} -9n -c ${source} > ${output}
    DEPENDS ${source} VERBATIM)
  list(APPEND compressed ${output})
  set(compressed ${compressed} PARENT_SCOPE)
endfunction()
foreach(page egoreach egoreach-cli egoreach-play)
  configure_file(man/${page}.1 ${out}/man/${page}.1 @ONLY)
  egoreach_gzip(${out}/man/${page}.1 ${out}/man/${page}.1.gz)
  install(FILES ${out}/man/${page}.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endforeach()
egoreach_gzip(${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog ${out}/changelog.gz)
set(doc_dir ${CMAKE_INSTALL_DATADIR}/doc/egoreach)
install(FILES ${out}/changelog.gz debian/copyright DESTINATION ${doc_dir})
add_custom_target(egoreach_installer_files ALL DEPENDS ${icon_pngs} ${compressed})

# The package. dpkg-shlibdeps finds the linked libraries (the OpenXR loader among them); Qt's
# SQLite driver and platform plug-ins are loaded by name at run time, so they are named.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME egoreach)
set(CPACK_PACKAGE_VENDOR "EgoReach")
set(CPACK_PACKAGE_CONTACT "${EGOREACH_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "upper-limb stroke rehabilitation in virtual reality")
set(CPACK_PACKAGE_DESCRIPTION
"EgoReach is a clinical suite for upper-limb stroke rehabilitation in virtual
reality. Patients play reaching games in a headset while the software amplifies
their visible arm movement in egocentric coordinates, relative to their own
body, so that a weak arm achieves more while touching one's own body stays a
touch. A therapist calibrates each patient's detection threshold of the
distortion, prescribes programs and follows sessions and progress.
.
This package contains the therapist dashboard (egoreach), the game runner
(egoreach-play, for any OpenXR headset, a desktop window or headless), the
command-line tool (egoreach-cli) and a simulated OpenXR runtime to try the
games without a headset.")
set(CPACK_PACKAGE_FILE_NAME "egoreach_${PROJECT_VERSION}_${CMAKE_SYSTEM_PROCESSOR}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${EGOREACH_HOMEPAGE_URL}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6sql6-sqlite, qt6-qpa-plugins")
# PostgreSQL is for a multi-workstation clinic; Mesa lets the desktop view and the simulated
# runtime render without a vendor driver.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libqt6sql6-psql, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "xvfb")
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)
include(CPack)
