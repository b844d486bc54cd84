#!/bin/sh
# Runs a command under xvfb-run, again (up to three times) only when the
# X server was not ready: under load xvfb-run can hand over a display that
# refuses connections ("bad X server connection"), which says nothing about
# the code under test. Any other failure is reported at once.
# usage: run_with_xvfb.sh <xvfb-run> <command> [arguments]
xvfb=$1
shift
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for attempt in 1 2 3; do
  "$xvfb" -a -s "-screen 0 1280x1024x24" "$@" >"$log" 2>&1
  status=$?
  cat "$log"
  if [ $status -eq 0 ] || ! grep -q "bad X server connection" "$log"; then
    exit $status
  fi
  echo "run_with_xvfb: the X server refused the connection (attempt $attempt); starting a new one" >&2
  sleep 2
done
exit $status
