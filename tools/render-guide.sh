#!/bin/sh
# Renders the pictures of the user guide (docs/guide/img/) from its scenes
# (docs/guide/scenes/) with the imaginc of a build folder.
#
#   tools/render-guide.sh [BUILD_DIR] [SCENE_NAME...]
#
# 320x240, 8 samples a pixel, and the options of a scene's line
# "// render-guide: OPTIONS" (motion.img's --clock and --shutter); fonts from the DejaVu directory
# ($GOLDEN_FONT_DIR, default /usr/share/fonts/truetype/dejavu). Each picture
# must stay under 100 KB (checked here). Look at a picture before committing it.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-golden}
[ $# -gt 0 ] && shift
case $build in /*) ;; *) build=$root/$build ;; esac
imaginc=$build/bin/imaginc
[ -x "$imaginc" ] || { echo "render-guide: $imaginc is missing (ninja -C $build imaginc)" >&2; exit 2; }
fonts=${GOLDEN_FONT_DIR:-/usr/share/fonts/truetype/dejavu}
scenes=$root/docs/guide/scenes
img=$root/docs/guide/img
mkdir -p "$img"
if [ $# -eq 0 ]; then
  set -- $(cd "$scenes" && ls *.img | sed 's/\.img$//')
fi
status=0
for name in "$@"; do
  extra=$(sed -n 's|^// render-guide: ||p' "$scenes/$name.img")
  # shellcheck disable=SC2086 # the options are words
  "$imaginc" --jit "$scenes/$name.img" -I "$fonts" -o "$img/$name.png" --size 320x240 --spp 8 $extra --quiet
  size=$(wc -c < "$img/$name.png")
  if [ "$size" -gt 102400 ]; then
    echo "render-guide: $name.png is $size bytes, over 100 KB" >&2
    status=1
  else
    echo "$name.png ($size bytes)"
  fi
done
exit $status
