#!/bin/sh
# Vendor the operator console's front-end libraries from npm into src/sarbot/station/web/vendor/.
# The page loads nothing from outside the station (crisis sites have no internet), so the dist files
# are copied into the package, each beside its LICENSE. Run from the repository's root:
#   sh scripts/vendor-web.sh
set -eu
LEAFLET_VERSION=1.9.4
UPLOT_VERSION=1.6.32
root=$(cd "$(dirname "$0")/.." && pwd)
dest="$root/src/sarbot/station/web/vendor"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && npm install --no-audit --no-fund --silent --no-save "leaflet@$LEAFLET_VERSION" "uplot@$UPLOT_VERSION")
rm -rf "$dest/leaflet"
mkdir -p "$dest/leaflet/images"
src="$tmp/node_modules/leaflet"
cp "$src/dist/leaflet.js" "$src/dist/leaflet.css" "$src/LICENSE" "$dest/leaflet/"
cp "$src/dist/images/"*.png "$dest/leaflet/images/"
echo "leaflet $LEAFLET_VERSION (npm)" > "$dest/leaflet/VERSION"
echo "vendored leaflet $LEAFLET_VERSION into $dest/leaflet"
# uPlot: the behaviour weights over time (the IIFE build defines window.uPlot; the page has no bundler)
rm -rf "$dest/uplot"
mkdir -p "$dest/uplot"
src="$tmp/node_modules/uplot"
cp "$src/dist/uPlot.iife.min.js" "$src/dist/uPlot.min.css" "$src/LICENSE" "$dest/uplot/"
echo "uplot $UPLOT_VERSION (npm)" > "$dest/uplot/VERSION"
echo "vendored uplot $UPLOT_VERSION into $dest/uplot"
