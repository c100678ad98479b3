# The pictures: the geometry and SVG writer on their own, and in a real browser.
quatcalc_unit_test(test_draw SOURCES test_geometry.cpp LIBS quatcalc_draw)

# Browser tests: headless Chromium renders what quatcalc draws, the test reads the PNG's pixels;
# xmllint validates each SVG and the page; pdftotext reads the page's print. scripts/install-deps
# installs them (chromium, libxml2-utils, poppler-utils); without them the tests fail, saying so.
# Label "browser"; a few seconds each of CPU, but Chromium on a loaded machine can take a minute
# for the label check of 207 pictures.
find_package(ZLIB REQUIRED)
find_program(QUATCALC_CHROMIUM_PROGRAM chromium)
find_program(QUATCALC_XMLLINT_PROGRAM xmllint)
find_program(QUATCALC_PDFTOTEXT_PROGRAM pdftotext)
set(chromium "${QUATCALC_CHROMIUM_PROGRAM}")
set(xmllint "${QUATCALC_XMLLINT_PROGRAM}")
if(NOT QUATCALC_CHROMIUM_PROGRAM)
  set(chromium "/usr/bin/chromium")  # missing: the tests fail at it
endif()
if(NOT QUATCALC_XMLLINT_PROGRAM)
  set(xmllint "/usr/bin/xmllint")
endif()
set(pdftotext "${QUATCALC_PDFTOTEXT_PROGRAM}")
if(NOT QUATCALC_PDFTOTEXT_PROGRAM)
  set(pdftotext "/usr/bin/pdftotext")  # poppler-utils; missing: the print test fails at it
endif()
add_executable(test_browser test_browser.cpp png.cpp)
target_link_libraries(test_browser PRIVATE quatcalc_catch_main quatcalc_test_support ZLIB::ZLIB)
target_compile_definitions(test_browser PRIVATE QUATCALC_CHROMIUM="${chromium}" QUATCALC_XMLLINT="${xmllint}"
                           QUATCALC_PDFTOTEXT="${pdftotext}"
                           QUATCALC_BROWSER_DIR="${CMAKE_CURRENT_BINARY_DIR}/browser")
add_dependencies(test_browser quatcalc)
catch_discover_tests(test_browser TEST_PREFIX "browser: " PROPERTIES TIMEOUT 300 LABELS browser)

# examples/pictures: each lesson's expectations, and its SVGs byte for byte as committed.
file(GLOB pictures CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/pictures/*.qc)
foreach(example ${pictures})
  get_filename_component(name ${example} NAME_WE)
  add_test(NAME "pictures: ${name}"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check-pictures.sh $<TARGET_FILE:run_example> ${xmllint}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/pictures ${name})
  set_tests_properties("pictures: ${name}" PROPERTIES TIMEOUT 60)
endforeach()

# draw through the language and the printers; the transcript and :export; JSON and :draw (the binary)
quatcalc_unit_test(test_pictures SOURCES test_pictures.cpp
                   LIBS quatcalc_eval quatcalc_print quatcalc_test_support)
target_compile_definitions(test_pictures PRIVATE QUATCALC_PICTURES_DIR="${CMAKE_CURRENT_BINARY_DIR}/pictures-unit")
add_dependencies(test_pictures quatcalc)

# The files the writers are given (lang/eval/files.hpp): FIFOs, links, read-only files, replacing.
quatcalc_unit_test(test_files SOURCES test_files.cpp LIBS quatcalc_test_support quatcalc_test_terminal)
add_dependencies(test_files quatcalc)
