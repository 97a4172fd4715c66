#!/bin/bash
# icetank render --movie (issue 17, item 7): an MP4 that ffprobe decodes as H.264 in yuv420p with even
# dimensions (the frame width asked for is odd) and one frame per snapshot; without ffmpeg on PATH the
# command says which package to install. Skipped (exit 77) when ffmpeg or ffprobe is absent; tools/test.sh
# installs Debian's ffmpeg (tools/install-deps.sh --tests), so CI runs it.
# usage: render_movie_test.sh ICETANK_BINARY SOURCE_DIR WORK_DIR
set -u
ICETANK=$1
SRC=$2
WORK=$3
rm -rf "$WORK"
mkdir -p "$WORK"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

# The default scenario with a snapshot every 10 steps, 110 steps: 12 snapshots (t = 0 .. 1.1 s).
sed 's|<snapshot_interval_steps>50</snapshot_interval_steps>|<snapshot_interval_steps>10</snapshot_interval_steps>|' \
  "$SRC/scenarios/xml/default.xml" > "$WORK/scenario.xml"
"$ICETANK" run "$WORK/scenario.xml" --steps 110 --out "$WORK/sample" --quiet > "$WORK/run.log" 2>&1 ||
  { echo "FAIL: icetank run:"; cat "$WORK/run.log"; exit 1; }
result="$WORK/sample/result.h5"
snapshots=$(/usr/bin/python3 -c "import h5py,sys; print(len(h5py.File(sys.argv[1])['/snapshots']))" "$result")

# Without ffmpeg: exit 1 and the package to install (runs everywhere).
PATH=/nonexistent "$ICETANK" render "$result" --movie "$WORK/none.mp4" > "$WORK/none.log" 2>&1
rc=$?
if [ $rc -eq 1 ] && grep -q "apt-get install ffmpeg" "$WORK/none.log"; then pass "no ffmpeg: $(cat "$WORK/none.log")"
else fail "no ffmpeg: exit $rc:"; cat "$WORK/none.log"; fi

if ! command -v ffmpeg > /dev/null || ! command -v ffprobe > /dev/null; then
  echo "SKIP: ffmpeg/ffprobe not installed (apt-get install ffmpeg); $failures failure(s) so far"
  [ "$failures" -eq 0 ] && exit 77 || exit 1
fi

if "$ICETANK" render "$result" --movie "$WORK/film.mp4" --width 301 --fps 10 > "$WORK/film.log" 2>&1; then
  pass "$(cat "$WORK/film.log")"
else fail "render --movie:"; cat "$WORK/film.log"; fi
probe=$(ffprobe -v error -count_frames -select_streams v:0 \
        -show_entries stream=codec_name,pix_fmt,width,height,nb_read_frames -of default=nw=1 "$WORK/film.mp4")
echo "$probe"
get() { sed -n "s/^$1=//p" <<< "$probe"; }
[ "$(get codec_name)" = h264 ] && pass "codec h264" || fail "codec '$(get codec_name)'"
[ "$(get pix_fmt)" = yuv420p ] && pass "pix_fmt yuv420p" || fail "pix_fmt '$(get pix_fmt)'"
[ "$(get width)" = 302 ] && pass "width 301 -> 302 (even)" || fail "width '$(get width)', expected 302"
h=$(get height)
[ -n "$h" ] && [ $((h % 2)) -eq 0 ] && pass "height $h even" || fail "height '$h' not even"
[ "$(get nb_read_frames)" = "$snapshots" ] && pass "$snapshots frames, one per snapshot" ||
  fail "frames '$(get nb_read_frames)', expected $snapshots"

# --every 3: ceil(snapshots / 3) frames.
"$ICETANK" render "$result" --movie "$WORK/every3.mp4" --every 3 > /dev/null 2>&1
n3=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$WORK/every3.mp4")
[ "$n3" = $(( (snapshots + 2) / 3 )) ] && pass "--every 3: $n3 frames" || fail "--every 3: '$n3' frames"

echo "$failures failure(s)"
[ "$failures" -eq 0 ]
