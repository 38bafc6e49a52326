#!/bin/sh
# The demo's switches and dragging in a real X window: under Xvfb (ctest runs this with xvfb-run),
# xdotool presses the keys and drags the mouse as a user would, and `drape demo --report-fps` says
# at the end what the world does. C turns the pile's self-collision off, T stops the tearing scene's
# tearing, A takes the flag's air away (each against the same scene left alone), and a left press on
# a hanging cloth grabs a particle. Run from the source directory; usage: demo_window_input_test.sh DRAPE
set -eu
drape="$1"
command -v xdotool >/dev/null || {
  echo "demo_window_input_test: xdotool not found: install the xdotool package (scripts/setup.sh does)" >&2
  exit 1
}
out="$(mktemp)"
trap 'rm -f "$out"' EXIT
failures=0

# demo SCENE [XDOTOOL-COMMAND...]: opens the demo on SCENE, waits for its window, runs each command
# (one xdotool call each, a moment apart, so that the window sees every event), closes it with Esc and
# prints the report's world line.
demo() {
  scene="$1"
  shift
  timeout 120 "$drape" demo "$scene" --report-fps >"$out" 2>&1 &
  pid=$!
  window=$(timeout 60 xdotool search --sync --onlyvisible --name "drape demo" | head -n 1)
  xdotool windowfocus --sync "$window"
  sleep 1
  for command in "$@"; do
    # shellcheck disable=SC2086 # each command is words for xdotool
    xdotool $command
    sleep 0.3
  done
  xdotool key --window "$window" Escape
  wait "$pid" || { echo "demo_window_input_test: drape demo $scene failed:" >&2; cat "$out" >&2; exit 1; }
  grep '^demo: cloths=' "$out"
}

# expect WHAT LINE PATTERN: fails the test unless the report's world line matches the pattern.
expect() {
  if printf '%s\n' "$2" | grep -q -- "$3"; then
    echo "ok: $1 ($2)"
  else
    echo "FAILED: $1: expected '$3' in '$2'" >&2
    failures=$((failures + 1))
  fi
}

expect "pile.json starts with self-collision on" "$(demo scenes/pile.json)" "self_collision=1 "
expect "C turns it off" "$(demo scenes/pile.json 'key c')" "self_collision=0 "
expect "tearing.json starts tearing" "$(demo scenes/tearing.json)" "tearing=1 "
expect "T stops the tearing" "$(demo scenes/tearing.json 'key t')" "tearing=0 "
expect "flag.json starts with air" "$(demo scenes/flag.json)" "air=yes"
expect "A takes the air away" "$(demo scenes/flag.json 'key a')" "air=no"
# hanging.json's left cloth spans pixels 480 to 620 across and 230 to 370 down at 1280 x 720.
expect "a left press on a cloth grabs a particle" \
  "$(demo scenes/hanging.json 'mousemove 550 300' 'mousedown 1' 'mousemove_relative 30 20' 'mousemove_relative 30 20' 'mouseup 1')" \
  "grabs=1$"
[ "$failures" -eq 0 ]
