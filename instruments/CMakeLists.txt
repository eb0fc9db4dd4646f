# The built-in instrument definitions (format: core/include/egoreach/core/instruments/
# instrument_reader.h, docs/instruments.md), copied where the executables find them:
# <build>/share/egoreach/instruments next to <build>/bin, and the same under an installed
# prefix.
set(EGOREACH_INSTRUMENT_FILES
  aeq.instrument
  arat.instrument
  box_and_block.instrument
  characterisation.instrument
  detection.instrument
  fugl_meyer_ue.instrument
  imi.instrument
  sus.instrument
  veq.instrument
)
foreach(file ${EGOREACH_INSTRUMENT_FILES})
  configure_file(${file} ${PROJECT_BINARY_DIR}/share/egoreach/instruments/${file} COPYONLY)
endforeach()
install(FILES ${EGOREACH_INSTRUMENT_FILES} DESTINATION share/egoreach/instruments)
