#!/bin/bash
# `cmake --install` puts the viewer page beside the binary and the installed `icetank view` finds it there
# (issue 17, item 8), with no source tree to fall back on: the installed binary is run with the source
# tree's viewer out of reach (ICETANK_VIEWER_DIR unset) and must name PREFIX/share/icetank/viewer, either
# serving from it or, when three.js and h5wasm were not fetched (no `npm ci`), asking for them there.
# usage: install_viewer_test.sh BUILD_DIR WORK_DIR
set -u
BUILD=$1
WORK=$2
rm -rf "$WORK"
mkdir -p "$WORK"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

cmake --install "$BUILD" --prefix "$WORK/prefix" > "$WORK/install.log" 2>&1 || { cat "$WORK/install.log"; exit 1; }
page="$WORK/prefix/share/icetank/viewer"
[ -f "$page/index.html" ] && [ -f "$page/viewer.js" ] && pass "installed $page" || fail "no page in $page"
"$WORK/prefix/bin/icetank" run default --steps 5 --out "$WORK/sample" --quiet > /dev/null 2>&1
unset ICETANK_VIEWER_DIR
"$WORK/prefix/bin/icetank" view "$WORK/sample/result.h5" --port 0 --max-seconds 1 > "$WORK/view.log" 2>&1
rc=$?
cat "$WORK/view.log"
if [ -d "$page/node_modules/three" ]; then
  [ $rc -eq 0 ] && grep -q "serving" "$WORK/view.log" && pass "serves from the installed page" || fail "view exit $rc"
else
  [ $rc -eq 1 ] && grep -qF "npm ci\` in '$page'" "$WORK/view.log" && pass "finds the installed page (no node_modules)" ||
    fail "view exit $rc, not pointing at $page"
fi
echo "$failures failure(s)"
[ "$failures" -eq 0 ]
