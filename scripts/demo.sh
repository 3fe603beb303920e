#!/usr/bin/env bash
# The main job on the bundled sample level: set up, build, generate the courtyard level,
# inspect it, plan its bake, bake it once and pack it for every target, verify the cooked
# files, render them headless, and report device capabilities.
# Outputs go to out/ (or $GLIM_OUT).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${GLIM_OUT:-$root/out}"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh"
bin="${GLIM_BUILD_DIR:-$root/build}/bin"
mkdir -p "$out"

step() { printf '\n== %s\n' "$*"; }

step "device capabilities (headless GLES2 and GL3)"
"$bin/glim-info" --api gles2 | tee "$out/device-gles2.txt"
"$bin/glim-info" --api gl3 --json > "$out/device-gl3.json"

step "generate the sample level"
"$bin/glim-make-sample" courtyard -o "$out/courtyard"

step "inspect"
"$bin/glimcook" inspect "$out/courtyard/courtyard.gltf" | tee "$out/courtyard-inspect.txt"
"$bin/glimcook" inspect "$out/courtyard/courtyard-draco.gltf" --json > "$out/courtyard-draco-inspect.json"

# Draft quality keeps the demo to a few minutes on two cores; drop it for the default bake.
quality="${GLIM_QUALITY:-draft}"
step "plan: what the bake will do and why, and what it will cost"
"$bin/glimcook" plan "$out/courtyard/courtyard.gltf" --quality "$quality" | tee "$out/courtyard-plan.txt"
step "bake once, pack for ios, mac and pc (quality $quality, with --dump)"
"$bin/glimcook" bake "$out/courtyard/courtyard.gltf" --target ios,mac,pc -o "$out" --quality "$quality" \
  --dump "$out/courtyard-dump"
for target in ios mac pc; do
  "$bin/glimcook" verify "$out/courtyard-$target.glim"
done

step "render the cooked levels headless (each target on a device of its class)"
mkdir -p "$out/render"
for camera in overview arcade skin; do
  "$bin/glim-view" "$out/courtyard-pc.glim" -o "$out/render/pc-gl3-$camera.png" --api gl3 --camera "$camera" \
    --size 960x540 --device pc-gtx1060
done
"$bin/glim-view" "$out/courtyard-mac.glim" -o "$out/render/mac-gl3-arcade.png" --api gl3 --camera arcade \
  --size 960x540 --device mac-intel-hd4000
for device in ios-sgx535 ios-sgx543; do
  "$bin/glim-view" "$out/courtyard-ios.glim" -o "$out/render/ios-gles2-$device-arcade.png" --api gles2 \
    --camera arcade --size 960x540 --device "$device"
done
# The plaza camera looks at the dynamic figure and props in the sun: the view that tells the tiers apart.
"$bin/glim-tiers" "$out/courtyard-pc.glim" -o "$out/render/tiers-gles2.png" --api gles2 --camera plaza
"$bin/glim-tiers" "$out/courtyard-pc.glim" -o "$out/render/tiers-gl3.png" --api gl3 --camera plaza

step "skin comparisons (spheres LUT vs approximation, head Lambert / approximation / LUT)"
"$bin/glim-skin" -o "$out/skin"

step "outputs"
echo "sample level (glTF):      $out/courtyard/courtyard.gltf"
echo "sample level (Draco glTF): $out/courtyard/courtyard-draco.gltf"
echo "importer report:          $out/courtyard-inspect.txt"
echo "bake plan:                $out/courtyard-plan.txt"
for target in ios mac pc; do
echo "cooked level ($target):      $out/courtyard-$target.glim"
done
echo "bake dump (EXR/PNG):      $out/courtyard-dump/page0/"
echo "device capabilities:      $out/device-gles2.txt, $out/device-gl3.json"
echo "skin comparisons (PNG):   $out/skin/skin_spheres.png, $out/skin/skin_head.png (+ attribution .txt)"
echo "renders (PNG):            $out/render/ (pc/mac on GL3, ios on GLES2 device profiles, tiers side by side)"
