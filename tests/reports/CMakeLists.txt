# The report formats as files: the HTML page in headless Chromium (and printed
# to PDF, read back by poppler's pdfinfo and pdftotext), the JUnit XML against
# tests/reports/junit.xsd with xmllint. Each skips (GTEST_SKIP, with a message)
# when its tool is absent; .ci/install-deps installs them.
ocpaudit_test_timeout(timeout_240 240)
find_program(OCPAUDIT_CHROMIUM NAMES chromium chromium-browser google-chrome DOC "headless browser of the HTML report test")
find_program(OCPAUDIT_XMLLINT NAMES xmllint DOC "schema validator of the JUnit report test")
find_program(OCPAUDIT_PDFINFO NAMES pdfinfo DOC "page count of the printed HTML report (poppler-utils)")
find_program(OCPAUDIT_PDFTOTEXT NAMES pdftotext DOC "text of the printed HTML report (poppler-utils)")
foreach(tool OCPAUDIT_CHROMIUM OCPAUDIT_XMLLINT OCPAUDIT_PDFINFO OCPAUDIT_PDFTOTEXT)
  if(NOT ${tool})
    set(${tool} "")
  endif()
endforeach()

add_executable(test_report_files test_html_report.cpp test_junit_report.cpp)
target_link_libraries(test_report_files PRIVATE ocpaudit::importers ocpaudit::audit ocpaudit::core nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_compile_definitions(test_report_files PRIVATE OCPAUDIT_EXE="$<TARGET_FILE:ocpaudit>"
  OCPAUDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" OCPAUDIT_REPORT_DIR="${CMAKE_CURRENT_BINARY_DIR}/report_files"
  OCPAUDIT_CHROMIUM="${OCPAUDIT_CHROMIUM}" OCPAUDIT_XMLLINT="${OCPAUDIT_XMLLINT}"
  OCPAUDIT_PDFINFO="${OCPAUDIT_PDFINFO}" OCPAUDIT_PDFTOTEXT="${OCPAUDIT_PDFTOTEXT}")
add_dependencies(test_report_files ocpaudit)
gtest_discover_tests(test_report_files PROPERTIES TIMEOUT ${timeout_240} LABELS reports)

# The documents of many files (reports/mse_table.hpp, reports/convergence_study.hpp)
# as data: the rate fits on synthetic sequences, the table read back.
add_executable(test_study_documents test_convergence_study.cpp test_mse_table.cpp)
target_link_libraries(test_study_documents PRIVATE ocpaudit::reports fmt::fmt nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(test_study_documents PROPERTIES LABELS reports)
