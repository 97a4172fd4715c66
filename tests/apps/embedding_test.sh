#!/usr/bin/env bash
# Installs icetank into a temporary prefix, builds the embedding example (apps/examples/embed_dp) against it
# with find_package(icetank), and runs it with its user-written controller for a few steps.
set -euo pipefail
build_dir="$1"; source_dir="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$source_dir/apps/examples/embed_dp" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" -j 2 >/dev/null
cat > "$work/scenario.xml" <<'XML'
<?xml version="1.0"?>
<scenario>
  <simulation><time_step_s>0.05</time_step_s><steps>40</steps></simulation>
  <scene>
    <vessel>
      <builtin_hull type="box" length_m="60" beam_m="12" draft_m="5" depth_m="9"/>
      <initial_position_m x="200" y="0" z="-0.5"/>
    </vessel>
    <tank><length_m>400</length_m><width_m>100</width_m><depth_m>30</depth_m></tank>
    <fluid><current_mps x="0.2" y="0.1" z="0"/></fluid>
  </scene>
</scenario>
XML
"$work/build/embed_dp" "$work/scenario.xml" 40
