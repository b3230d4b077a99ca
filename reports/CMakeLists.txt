# Renderers of the audit document (audit/audit_document.hpp), one file per
# format and one line each in src/renderer_registry.cpp; the input's SHA-256;
# the JSON report read back; the documents of many files (the MSE table of
# `ocpaudit report`, the convergence study of `ocpaudit converge`) and their
# renderers, registered the same way (table_renderer_registry.cpp,
# convergence_renderer_registry.cpp).
#
# NOTE: the HTML report inlines Vega, vega-interpreter, Vega-Lite and vega-embed, pinned by
# html/package-lock.json and installed into html/node_modules by `npm ci`
# (.ci/install-deps runs it). Without them configure stops here, rather than
# build an ocpaudit whose html format is missing or fetches from a network.
set(ocpaudit_html_modules ${CMAKE_CURRENT_SOURCE_DIR}/html/node_modules)
set(ocpaudit_html_inputs)
foreach(script vega/build/vega.min.js vega-interpreter/build/vega-interpreter.min.js vega-lite/build/vega-lite.min.js
               vega-embed/build/vega-embed.min.js)
  if(NOT EXISTS ${ocpaudit_html_modules}/${script})
    message(FATAL_ERROR "reports/html/node_modules/${script} is missing: the HTML report inlines the charting "
                        "libraries reports/html/package-lock.json pins. Run `bash .ci/install-deps` (or "
                        "`npm ci --prefix reports/html`), then configure again.")
  endif()
  list(APPEND ocpaudit_html_inputs ${ocpaudit_html_modules}/${script})
endforeach()
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/html_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/html_assets.cpp -DMODULES=${ocpaudit_html_modules}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/html/embed_scripts.cmake
  DEPENDS ${ocpaudit_html_inputs} ${CMAKE_CURRENT_SOURCE_DIR}/html/embed_scripts.cmake
          ${CMAKE_CURRENT_SOURCE_DIR}/html/package-lock.json
  COMMENT "Embedding the HTML report's charting libraries")

add_library(ocpaudit_reports src/renderer_registry.cpp src/text_renderer.cpp src/json_renderer.cpp
  src/html_renderer.cpp src/junit_renderer.cpp ${CMAKE_CURRENT_BINARY_DIR}/html_assets.cpp src/sha256.cpp
  src/html_page.cpp src/report_reader.cpp src/mse_table.cpp src/table_renderer_registry.cpp src/table_csv_renderer.cpp
  src/table_markdown_renderer.cpp src/table_html_renderer.cpp src/convergence_study.cpp
  src/convergence_renderer_registry.cpp src/convergence_text_renderer.cpp src/convergence_json_renderer.cpp
  src/convergence_html_renderer.cpp src/html_orbit_view.cpp)
add_library(ocpaudit::reports ALIAS ocpaudit_reports)
target_include_directories(ocpaudit_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ocpaudit_reports PUBLIC ocpaudit::audit
  PRIVATE ocpaudit::core Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json OpenSSL::Crypto)
