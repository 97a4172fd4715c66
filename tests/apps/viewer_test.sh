#!/usr/bin/env bash
# Browser test of the playback viewer (issue 8): fetches the viewer's npm packages once (three.js, h5wasm,
# playwright-core), runs the default scenario for a few steps, and lets headless Chromium (Debian's
# package) open `icetank view` on the result: the page must load it, draw floes and advance playback.
set -euo pipefail
bin="$1"; src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
command -v node >/dev/null || { echo "FAILED: node is not installed"; exit 1; }
[ -x /usr/bin/chromium ] || { echo "FAILED: /usr/bin/chromium is missing (tools/install-deps.sh installs it)"; exit 1; }
cd "$src/apps/viewer"
if [ ! -d node_modules/three ] || [ ! -d node_modules/h5wasm ] || [ ! -d node_modules/playwright-core ]; then
  npm ci --no-audit --no-fund --loglevel=error
fi
"$bin" run default --steps 300 --out "$work/run" --quiet >/dev/null   # in the ice from t = 2 s: contacts
# The vessel contacts of the last snapshot, which the page must draw as arrows (docs/output.md).
contacts=$(/usr/bin/python3 -c "import h5py,sys; f=h5py.File(sys.argv[1]); s=sorted(f['/snapshots'], key=int)[-1]; \
print(f['/snapshots/'+s+'/vessel_contacts'].attrs['contacts'])" "$work/run/result.h5")
node test/viewer_test.mjs "$bin" "$work/run/result.h5" "$work/viewer.png" "$contacts"
