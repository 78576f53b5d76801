#!/bin/sh
# with_xvfb.sh COMMAND... — runs a viewer test executable with an X display for GLFW: a private
# Xvfb server (Mesa llvmpipe renders), started and stopped by xvfb-run. Set VIPER_TEST_DISPLAY=1
# to use the current $DISPLAY instead (a real GPU).
#
# Under AddressSanitizer, leaks inside Mesa, X11 and GLFW (process-lifetime allocations that are
# not viper's) are suppressed by lsan_suppressions.txt beside this script, for these tests only.
here=$(cd "$(dirname "$0")" && pwd)
LSAN_OPTIONS="suppressions=$here/lsan_suppressions.txt${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export LSAN_OPTIONS
if [ "${VIPER_TEST_DISPLAY:-0}" = 1 ] && [ -n "${DISPLAY:-}" ]; then
  exec "$@"
fi
# Listing the tests (gtest_discover_tests at build time) needs no display.
for argument in "$@"; do
  if [ "$argument" = "--gtest_list_tests" ]; then
    exec "$@"
  fi
done
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "with_xvfb.sh: xvfb-run not found (apt-get install xvfb xauth)" >&2
  exit 1
fi
# Parallel ctest jobs start their search for a free display at different numbers.
exec xvfb-run -a -n $((100 + $$ % 800)) -s "-screen 0 640x480x24 -nolisten tcp" "$@"
