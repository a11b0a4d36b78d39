# Tests of the report module (docs/report.md "Tests").
kicktrack_test(report_tests
  SOURCES
    unit/report/test_plots.cpp
    unit/report/test_figures.cpp
    unit/report/test_layout.cpp
    unit/report/test_plain_words.cpp)

# The page in a real browser: a hand-built analysis + validation folder ->
# `kicktrack report` -> headless Chromium (tests/browser/report_test.mjs).
# Screenshots land in <build>/tests/report-browser/screenshots.
add_executable(report_fixture browser/report_fixture.cpp)
target_link_libraries(report_fixture PRIVATE kicktrack_test_support kicktrack_options)

set(KT_BROWSER_DIR ${CMAKE_CURRENT_BINARY_DIR}/report-browser)
add_test(NAME report_browser_fixture
  COMMAND report_fixture ${KT_BROWSER_DIR}/analysis ${KT_BROWSER_DIR}/validation)
add_test(NAME report_browser_cli
  COMMAND kicktrack_cli report --in ${KT_BROWSER_DIR}/analysis --validation ${KT_BROWSER_DIR}/validation
          --out ${KT_BROWSER_DIR}/report)
set_tests_properties(report_browser_fixture PROPERTIES FIXTURES_SETUP report_browser_data)
set_tests_properties(report_browser_cli PROPERTIES FIXTURES_REQUIRED report_browser_data FIXTURES_SETUP report_browser_page)

# The bundled example through `analyze --report` (the smoothed method, as a user would run it).
add_test(NAME report_example_analyze
  COMMAND kicktrack_cli analyze ${PROJECT_SOURCE_DIR}/examples/gentle-kick/recording.hex.txt --method smoothed
          --out ${KT_BROWSER_DIR}/example --report)
set_tests_properties(report_example_analyze PROPERTIES FIXTURES_SETUP report_example_page)

# A long session (1 h at 100 Hz: tests/browser/session_fixture.cpp, twelve sessions of twelve sensors in turn), made once per
# test run -> `analyze --report` as a user would -> tests/browser/session_test.mjs.
add_executable(session_fixture browser/session_fixture.cpp)
target_link_libraries(session_fixture PRIVATE kicktrack::kicktrack kicktrack_options)
set(KT_SESSION_DIR ${KT_BROWSER_DIR}/session)
add_test(NAME report_session_fixture COMMAND session_fixture ${KT_SESSION_DIR}/recording.csv 3600 100 12)
add_test(NAME report_session_analyze
  COMMAND kicktrack_cli analyze ${KT_SESSION_DIR}/recording.csv --out ${KT_SESSION_DIR}/analysis --report -q
          --player "Test Player" --foot right --session-date 2026-03-01T10:00:00)
set_tests_properties(report_session_fixture PROPERTIES FIXTURES_SETUP report_session_recording)
set_tests_properties(report_session_analyze PROPERTIES FIXTURES_REQUIRED report_session_recording
                                                       FIXTURES_SETUP report_session_page TIMEOUT 300)

# Sessions side by side: the long session above and a 10-minute one of other sensors (another player, the
# left foot) -> `kicktrack report --in A B` -> tests/browser/sessions_test.mjs.
add_test(NAME report_sessions_fixture COMMAND session_fixture ${KT_BROWSER_DIR}/session-b/recording.csv 600 100 3 40)
add_test(NAME report_sessions_analyze
  COMMAND kicktrack_cli analyze ${KT_BROWSER_DIR}/session-b/recording.csv --out ${KT_BROWSER_DIR}/session-b/analysis
          -q --player "Second Player" --foot left --session-date 2026-03-02T18:30:00)
add_test(NAME report_sessions_cli
  COMMAND kicktrack_cli report --in ${KT_SESSION_DIR}/analysis ${KT_BROWSER_DIR}/session-b/analysis
          --out ${KT_BROWSER_DIR}/sessions -q)
set_tests_properties(report_sessions_fixture PROPERTIES FIXTURES_SETUP report_sessions_recording)
set_tests_properties(report_sessions_analyze PROPERTIES FIXTURES_REQUIRED report_sessions_recording
                                                        FIXTURES_SETUP report_sessions_analysis)
set_tests_properties(report_sessions_cli PROPERTIES FIXTURES_REQUIRED "report_session_page;report_sessions_analysis"
                                                    FIXTURES_SETUP report_sessions_page TIMEOUT 300)

find_program(KICKTRACK_NODE NAMES node nodejs)
find_program(KICKTRACK_CHROMIUM NAMES chromium PATHS /usr/bin NO_DEFAULT_PATH)
if(KICKTRACK_NODE AND KICKTRACK_CHROMIUM)
  add_test(NAME report_browser
    COMMAND ${KICKTRACK_NODE} ${PROJECT_SOURCE_DIR}/tests/browser/report_test.mjs
            ${KT_BROWSER_DIR}/report/report.html ${KT_BROWSER_DIR}/screenshots --expect-video)
  set_tests_properties(report_browser PROPERTIES ENVIRONMENT "KICKTRACK_CHROMIUM=${KICKTRACK_CHROMIUM}")
  add_test(NAME report_browser_example
    COMMAND ${KICKTRACK_NODE} ${PROJECT_SOURCE_DIR}/tests/browser/report_test.mjs
            ${KT_BROWSER_DIR}/example/report/report.html ${KT_BROWSER_DIR}/screenshots-example)
  set_tests_properties(report_browser_example PROPERTIES ENVIRONMENT "KICKTRACK_CHROMIUM=${KICKTRACK_CHROMIUM}")
  add_test(NAME report_browser_session
    COMMAND ${KICKTRACK_NODE} ${PROJECT_SOURCE_DIR}/tests/browser/session_test.mjs
            ${KT_SESSION_DIR}/analysis/report/report.html ${KT_BROWSER_DIR}/screenshots-session --min-kicks 400)
  set_tests_properties(report_browser_session PROPERTIES ENVIRONMENT "KICKTRACK_CHROMIUM=${KICKTRACK_CHROMIUM}")
  add_test(NAME report_browser_sessions
    COMMAND ${KICKTRACK_NODE} ${PROJECT_SOURCE_DIR}/tests/browser/sessions_test.mjs
            ${KT_BROWSER_DIR}/sessions/report.html ${KT_BROWSER_DIR}/screenshots-sessions --sessions 2
            --players "Test Player|Second Player")
  set_tests_properties(report_browser_sessions PROPERTIES ENVIRONMENT "KICKTRACK_CHROMIUM=${KICKTRACK_CHROMIUM}")
else()
  # missing tools must fail the suite, not skip it silently
  add_test(NAME report_browser
    COMMAND sh -c "echo 'report_browser: needs node and /usr/bin/chromium (scripts/install-deps.sh, scripts/install-web.sh): node=${KICKTRACK_NODE} chromium=${KICKTRACK_CHROMIUM}' >&2; exit 1")
  add_test(NAME report_browser_example COMMAND sh -c "echo 'report_browser_example: needs node and chromium' >&2; exit 1")
  add_test(NAME report_browser_session COMMAND sh -c "echo 'report_browser_session: needs node and chromium' >&2; exit 1")
  add_test(NAME report_browser_sessions COMMAND sh -c "echo 'report_browser_sessions: needs node and chromium' >&2; exit 1")
endif()
set_tests_properties(report_browser_session PROPERTIES FIXTURES_REQUIRED report_session_page TIMEOUT 240)
set_tests_properties(report_browser_sessions PROPERTIES FIXTURES_REQUIRED report_sessions_page TIMEOUT 240)
set_tests_properties(report_browser PROPERTIES FIXTURES_REQUIRED report_browser_page TIMEOUT 240)
set_tests_properties(report_browser_example PROPERTIES FIXTURES_REQUIRED report_example_page TIMEOUT 240)
