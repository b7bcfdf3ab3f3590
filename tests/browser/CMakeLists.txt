# The HTML report in a real browser (docs/report.md): Debian's chromium, driven headless by
# puppeteer-core from the npm registry, pinned with every dependency by version and integrity in
# package-lock.json and installed with `npm ci` into the build folder. puppeteer-core downloads no
# browser; the test points it at the Debian binary and is skipped, saying why, without one.
find_program(SHADECHECK_CHROMIUM NAMES chromium chromium-browser)
find_program(SHADECHECK_NODE node)
find_program(SHADECHECK_NPM npm)
set(SHADECHECK_BROWSER_DIR ${CMAKE_BINARY_DIR}/_deps/browser)
set(browser_lock ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json)
set(browser_why "")
if(NOT SHADECHECK_NODE OR NOT SHADECHECK_NPM)
  set(browser_why "Node.js and npm are not installed (scripts/setup.sh installs them)")
else()
  file(SHA256 ${browser_lock} lock_digest)
  set(stamp ${SHADECHECK_BROWSER_DIR}/installed-${lock_digest})
  if(NOT EXISTS ${stamp})
    file(REMOVE_RECURSE ${SHADECHECK_BROWSER_DIR})
    file(MAKE_DIRECTORY ${SHADECHECK_BROWSER_DIR})
    file(COPY ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${browser_lock}
         DESTINATION ${SHADECHECK_BROWSER_DIR})
    # npm ci installs exactly the lock's versions and refuses a package whose integrity differs.
    execute_process(COMMAND ${SHADECHECK_NPM} ci --ignore-scripts --no-audit --no-fund --silent
                    WORKING_DIRECTORY ${SHADECHECK_BROWSER_DIR} RESULT_VARIABLE rc
                    OUTPUT_QUIET ERROR_VARIABLE npm_error)
    if(rc EQUAL 0)
      file(TOUCH ${stamp})
    else()
      message(WARNING "npm ci for the browser test failed, so it will be skipped: ${npm_error}")
    endif()
  endif()
  if(NOT EXISTS ${stamp})
    set(browser_why "npm ci of puppeteer-core failed at configure time")
  endif()
endif()
configure_file(report_page_test.mjs ${SHADECHECK_BROWSER_DIR}/report_page_test.mjs COPYONLY)

add_test(NAME BrowserReport.InspectorSortingAndFilteringInChromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_browser_test.sh $<TARGET_FILE:shadecheck>
                 ${PROJECT_SOURCE_DIR} ${SHADECHECK_BROWSER_DIR} ${CMAKE_CURRENT_BINARY_DIR}
                 "${SHADECHECK_CHROMIUM}" "${browser_why}")
set_tests_properties(BrowserReport.InspectorSortingAndFilteringInChromium PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 300)
