# report.html as a person sees it: headless Chromium renders the page that
# plot_figures wrote to a screenshot, which must be a PNG of the window's
# size and not blank (a page without its figures renders to a few KB).
#   -DCHROMIUM=... -DPAGE=report.html -DSHOT=shot.png
file(REMOVE ${SHOT})
execute_process(COMMAND ${CHROMIUM} --headless --no-sandbox --disable-gpu --hide-scrollbars
    --window-size=1200,2400 --screenshot=${SHOT} file://${PAGE}
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0 OR NOT EXISTS ${SHOT})
  message(FATAL_ERROR "chromium could not render ${PAGE} (${rc}):\n${err}")
endif()
file(READ ${SHOT} head LIMIT 24 HEX)
if(NOT head MATCHES "^89504e470d0a1a0a0000000d49484452000004b000000960$")
  message(FATAL_ERROR "the screenshot is not a 1200×2400 PNG: ${head}")
endif()
file(SIZE ${SHOT} bytes)
if(bytes LESS 100000)
  message(FATAL_ERROR "the screenshot of ${PAGE} is nearly blank (${bytes} bytes)")
endif()
