# Headless-Chromium test of `tiltlab replay` (label `browser`). Skips only when node or
# /usr/bin/chromium is missing; needs `npm ci` in tests/browser (playwright-core).
if(TARGET tiltlab)
  add_test(NAME browser_replay
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_browser_test.sh $<TARGET_FILE:tiltlab> ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(browser_replay PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
