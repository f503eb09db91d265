#!/usr/bin/env bash
# Remakes the README's pictures with almove's own commands: the tour's plot, and a screenshot of
# the tour's --html page in headless chromium. Run from the project's root: the pictures are of
# this checkout's almove, not of whichever is installed.
set -euo pipefail
out=docs/images
export PYTHONPATH="$PWD${PYTHONPATH:+:$PYTHONPATH}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd programs && python3 -m almove run tour.al --quiet --plot "../$out/tour-plot.png" --html "$tmp/tour.html" >/dev/null)
chromium --headless --no-sandbox --enable-unsafe-swiftshader --use-angle=swiftshader --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$tmp/profile" --window-size=800,600 --virtual-time-budget=4000 \
    --screenshot="$out/tour-viewer.png" "file://$tmp/tour.html" >/dev/null 2>&1
echo "wrote $out/tour-plot.png and $out/tour-viewer.png"
